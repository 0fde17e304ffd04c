# libFuzzer harnesses (configure with -DROBOTOUR_FUZZ=ON and clang; scripts/fuzz.sh does it).
# Each fuzz_<name> links libFuzzer's main; its seeds and dictionary are corpus/<name>/ and
# <name>.dict here. Every harness also runs its committed corpus as a ctest case (fuzz_<name>_corpus),
# so each past finding stays a regression case.
set(FUZZ_HARNESSES job_file points_csv tsplib urdf cache stl)
foreach(name ${FUZZ_HARNESSES})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE robotour_io)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE
    ROBOTOUR_FUZZ_ROBOT_URDF="${PROJECT_SOURCE_DIR}/jobs/robots/elbow3.urdf")
  add_test(NAME fuzz_${name}_corpus
           COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
endforeach()
add_executable(make_cache_seeds make_cache_seeds.cpp)
target_link_libraries(make_cache_seeds PRIVATE robotour_io)
