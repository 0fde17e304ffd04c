# The TSan build's probe of the TBB boundary (tsan_tbb_probe.cpp): only in a ThreadSanitizer build.
add_executable(tsan_tbb_probe tsan_tbb_probe.cpp)
target_link_libraries(tsan_tbb_probe PRIVATE TBB::tbb)
# The ordered case must pass with no report (scripts/sanitize.sh fails on any report file).
add_test(NAME tsan_tbb_join_is_seen COMMAND tsan_tbb_probe join)
# The racy case must be reported: its report goes to the test's own output, not to the report
# folder scripts/sanitize.sh checks (this report is expected), and the test passes only on it.
add_test(NAME tsan_sees_a_race_in_a_parallel_for COMMAND tsan_tbb_probe race)
set_tests_properties(tsan_sees_a_race_in_a_parallel_for PROPERTIES
  ENVIRONMENT "TSAN_OPTIONS=halt_on_error=1:exitcode=66:log_path=stderr"
  PASS_REGULAR_EXPRESSION "WARNING: ThreadSanitizer: data race"
  TIMEOUT 120)
set_tests_properties(tsan_tbb_join_is_seen PROPERTIES TIMEOUT 120)
