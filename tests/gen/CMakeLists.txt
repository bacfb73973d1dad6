gfx_unit_test(gfx_gen_test
  SOURCES structure_test.cpp flat_scenes_test.cpp lit_scenes_test.cpp rng_math_test.cpp
  LIBS gfx_gen)

# Runs build/gfxsim gen as a subprocess, so it needs the binary built first.
gfx_unit_test(gfx_gen_cli_test SOURCES cli_test.cpp LIBS gfx_gen)
add_dependencies(gfx_gen_cli_test gfxsim)
