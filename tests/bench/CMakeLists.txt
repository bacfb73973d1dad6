# Benchmarks (Google Benchmark). Not run by ctest: scripts/bench.sh builds
# Release and runs every binary here. Add one gfx_benchmark line per file.
if(NOT GFXSIM_BUILD_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)

function(gfx_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES} $<TARGET_OBJECTS:gfx_unit_sc_stub>)
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
  target_compile_options(${name} PRIVATE ${GFXSIM_WARNINGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

gfx_benchmark(trace_parse_bench SOURCES trace_parse_bench.cpp LIBS gfx_trace)
gfx_benchmark(apitrace_bench SOURCES apitrace_bench.cpp LIBS gfx_trace PkgConfig::Snappy)
target_compile_definitions(apitrace_bench PRIVATE GFXSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A plain table, not Google Benchmark output: gfxsim's functional path and llvmpipe side by side.
gfx_benchmark(functional_bench SOURCES functional_bench.cpp LIBS gfx_golden)
