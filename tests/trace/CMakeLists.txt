# Trace format tests: round trips, every error case, robustness against
# arbitrary bytes, trace statistics, and the `gfxsim trace` command line.
add_library(gfx_trace_test_util STATIC trace_test_util.cpp)
target_link_libraries(gfx_trace_test_util PUBLIC gfx_trace GTest::gtest)

gfx_unit_test(trace_io_test
  SOURCES roundtrip_test.cpp text_errors_test.cpp binary_errors_test.cpp open_trace_test.cpp
          robustness_test.cpp format_doc_test.cpp
  LIBS gfx_trace_test_util)
gfx_unit_test(trace_stats_test SOURCES trace_stats_test.cpp LIBS gfx_trace_test_util)
gfx_unit_test(trace_cli_test SOURCES trace_cli_test.cpp LIBS gfx_trace_test_util nlohmann_json::nlohmann_json)
add_dependencies(trace_cli_test gfxsim)

# FORMAT.md's call table is generated from calls.def; fail when it is stale.
add_test(NAME trace_format_doc_is_current
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/gen_format_calls.py --check)
set_tests_properties(trace_format_doc_is_current PROPERTIES LABELS unit)
