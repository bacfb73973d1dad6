# Tests of the rasterizer algorithms (issue 7): the cores on hand-computed
# and random primitives, then whole runs of build/gfxsim (frames identical
# across algorithms, the small table's counters in the report).
# One label (gtest_discover_tests takes one value): ctest -L takes a regular
# expression, so "raster_alg_unit" is selected by -L raster_alg and by the
# sanitizer pass's -L "unit|sanitize".
gfx_unit_test(gfx_raster_alg_core_test SOURCES algorithms_test.cpp dda_test.cpp LIBS gfx_pipeline
              LABELS raster_alg_unit)

gfx_unit_test(gfx_raster_alg_frames_test SOURCES frames_test.cpp LIBS nlohmann_json::nlohmann_json
              LABELS raster_alg)
add_dependencies(gfx_raster_alg_frames_test gfxsim)
