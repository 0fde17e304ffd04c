# The library API (include/robotour/robotour.hpp) as the shared librobotour: the one library of the
# installed package (target robotour::robotour) and what the Python module is built on. The
# engine, io and solvers are linked in privately and their symbols stay hidden (--exclude-libs),
# so a consumer sees the robotour::api functions and needs Eigen alone.
file(GLOB API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(robotour_api SHARED ${API_SOURCES})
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
