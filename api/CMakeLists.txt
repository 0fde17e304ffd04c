# The library API (include/robotour/robotour.hpp) as the shared librobotour: the one library of the
# installed package (target robotour::robotour) and what the Python module is built on. The
# engine, io and solvers are linked in privately and their symbols stay hidden (--exclude-libs),
# so a consumer sees the robotour::api functions and needs Eigen alone.
#
# The API's objects are compiled once and linked into both that library and the robotour
# executable, whose run, matrix, sequence and validate (api/pipeline.cpp, run_job) are a layer over
# the API's planning entry: each binary then holds one copy of the engine (the executable links it
# statically, the library its own, hidden), so signal flags and loggers are never split in two.
file(GLOB API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(robotour_api_objects OBJECT ${API_SOURCES})
target_include_directories(robotour_api_objects PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(robotour_api_objects PUBLIC Eigen3::Eigen robotour_engine)
add_library(robotour_api SHARED $<TARGET_OBJECTS:robotour_api_objects>)
add_library(robotour::robotour ALIAS robotour_api)
set_target_properties(robotour_api PROPERTIES
  OUTPUT_NAME robotour
  EXPORT_NAME robotour
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(robotour_api PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(robotour_api PUBLIC Eigen3::Eigen PRIVATE robotour_engine)
target_link_options(robotour_api PRIVATE -Wl,--exclude-libs,ALL)
