# One Google Benchmark executable per bench/bench_*.cpp. Results go to bench/RESULTS.md.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE robotour_engine benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE ROBOTOUR_TSPLIB_DIR="${PROJECT_SOURCE_DIR}/tests/data/tsplib")
endforeach()
