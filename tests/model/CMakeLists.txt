gfx_unit_test(gfx_config_test SOURCES config_test.cpp LIBS gfx_model)
gfx_unit_test(gfx_run_cli_test SOURCES run_cli_test.cpp LIBS gfx_model)
add_dependencies(gfx_run_cli_test gfxsim)
