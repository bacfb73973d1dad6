# Unit tests of the functional pipeline's cores, the GL front end, and the
# stress tests (watertightness, hostile geometry) of issue 3.
gfx_unit_test(gfx_pipeline_test
  SOURCES setup_test.cpp clip_test.cpp raster_test.cpp vertex_test.cpp assembly_test.cpp unorm_depth_rop_test.cpp
  LIBS gfx_model)
