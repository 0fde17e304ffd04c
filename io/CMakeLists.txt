# File formats: job files (YAML), URDF, CSV point sets, TSPLIB, the HDF5 cache and results, JSON.
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(robotour_io STATIC ${IO_SOURCES})
target_include_directories(robotour_io PUBLIC ${PROJECT_SOURCE_DIR} ${urdfdom_INCLUDE_DIRS})
target_include_directories(robotour_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(robotour_io PUBLIC robotour_solvers spdlog::spdlog yaml-cpp nlohmann_json::nlohmann_json xxhash
                      ${urdfdom_LIBRARIES} ${HDF5_C_LIBRARIES})
# TinyXML, the XML parser urdfdom is built on (liburdfdom-dev depends on libtinyxml-dev): the URDF
# loader reads the joint graph with it before urdfdom builds its tree (io/urdf_loader.cpp).
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
target_link_libraries(robotour_io PUBLIC ${TINYXML_LIBRARY})
