# Tests of the rasterizer algorithms (issue 7): the cores on hand-computed
# and random primitives, then whole runs of build/gfxsim (frames identical
# across algorithms, the small table's counters in the report).
gfx_unit_test(gfx_raster_alg_core_test SOURCES algorithms_test.cpp dda_test.cpp LIBS gfx_pipeline
              LABELS unit raster_alg)  # unit: also in the sanitizer pass

gfx_unit_test(gfx_raster_alg_frames_test SOURCES frames_test.cpp LIBS nlohmann_json::nlohmann_json
              LABELS raster_alg)
add_dependencies(gfx_raster_alg_frames_test gfxsim)
