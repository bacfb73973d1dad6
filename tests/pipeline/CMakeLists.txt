# Unit tests of the functional pipeline's cores (no model library needed),
# then the GL front end and the whole-pipeline stress tests of issue 3
# (watertightness, hostile geometry), then determinism of `gfxsim run`.
gfx_unit_test(gfx_pipeline_core_test
  SOURCES setup_test.cpp clip_test.cpp raster_test.cpp vertex_test.cpp assembly_test.cpp
          unorm_depth_rop_test.cpp watertight_core_test.cpp
  LIBS gfx_pipeline)

gfx_unit_test(gfx_pipeline_frontend_test
  SOURCES frontend_test.cpp watertight_pipeline_test.cpp hostile_test.cpp
  LIBS gfx_model)

# Runs build/gfxsim gen and run as subprocesses, so it needs the binary built first.
gfx_unit_test(gfx_pipeline_determinism_test SOURCES determinism_test.cpp)
add_dependencies(gfx_pipeline_determinism_test gfxsim)
