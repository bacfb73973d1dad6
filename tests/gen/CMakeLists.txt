gfx_unit_test(gfx_gen_test
  SOURCES structure_test.cpp flat_scenes_test.cpp lit_scenes_test.cpp
  LIBS gfx_gen)
