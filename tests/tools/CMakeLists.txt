# Tests of the tools around the model: gfxsim compare and the shipped configs.
# They run the gfxsim binary as a user would (tests/model/test_util.h).
gfx_unit_test(gfx_compare_test SOURCES compare_test.cpp LIBS nlohmann_json::nlohmann_json)
target_include_directories(gfx_compare_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
add_dependencies(gfx_compare_test gfxsim)

gfx_unit_test(gfx_configs_test SOURCES configs_test.cpp LIBS nlohmann_json::nlohmann_json PkgConfig::TomlPP)
target_include_directories(gfx_configs_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/model)
add_dependencies(gfx_configs_test gfxsim)
