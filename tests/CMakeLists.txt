# One GoogleTest executable per tests/{unit,end_to_end,api}/test_*.cpp, named after its file (the
# executables share build/tests/); ctest discovers the cases.
include(GoogleTest)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/end_to_end/test_*.cpp)
# tests/api/test_api_*.cpp use the library API as a consumer does: librobotour and its one header only.
file(GLOB API_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/test_*.cpp)
foreach(src ${API_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE robotour_api GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE ROBOTOUR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # As the robotour executable: the command line, the library API's objects (a job file becomes a
  # plan through its job pipeline, api/pipeline.hpp) and the engine.
  target_link_libraries(${name} PRIVATE robotour_cli robotour_api_objects robotour_engine GTest::gtest_main orocos-kdl)
  target_compile_definitions(${name} PRIVATE
    ROBOTOUR_TSPLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/tsplib"
    ROBOTOUR_BINARY="$<TARGET_FILE:robotour>")
  add_dependencies(${name} robotour)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()
# Scripted end-to-end tests (shell) registered here as plain ctest cases.
file(GLOB SCRIPT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/script_*.sh)
if(NOT ROBOTOUR_MPI)  # cluster runs under mpirun need the MPI build
  list(REMOVE_ITEM SCRIPT_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/script_mpi.sh)
endif()
foreach(script ${SCRIPT_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${script} $<TARGET_FILE:robotour> ${PROJECT_SOURCE_DIR})
  # Exit 77: the machine lacks what the script needs (e.g. tmpfs mounts); ctest reports it skipped.
  set_tests_properties(${name} PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
endforeach()
# The Python module's tests (tests/python, pytest) against the CLI: one ctest case. pytest's exit
# code 5 (no tests collected) fails it like any other, so a broken collection cannot pass.
if(ROBOTOUR_PYTHON)
  add_test(NAME python_api
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_api PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROBOTOUR_BINARY=$<TARGET_FILE:robotour>;ROBOTOUR_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endif()
