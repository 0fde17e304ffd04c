# One Google Benchmark executable per bench/bench_*.cpp. Results go to bench/RESULTS.md.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
# The library API's benchmark links the installed library's target alone (as a consumer would).
list(REMOVE_ITEM BENCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bench_api.cpp)
add_executable(bench_api bench_api.cpp)
target_link_libraries(bench_api PRIVATE robotour::robotour benchmark::benchmark)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  # A job file becomes a plan through the library API's job pipeline (api/pipeline.hpp): its objects first.
  target_link_libraries(${name} PRIVATE robotour_api_objects robotour_engine benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE ROBOTOUR_TSPLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/tsplib"
                                             ROBOTOUR_TSPLIB_LARGE_DIR="${PROJECT_SOURCE_DIR}/bench/data/tsplib_large")
endforeach()
