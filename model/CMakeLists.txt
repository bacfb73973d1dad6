add_library(gfx_model STATIC
  cli_run.cpp
  cli_trace.cpp
  cli_gen.cpp
)
target_include_directories(gfx_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gfx_model PUBLIC gfx_trace gfx_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json
                      PkgConfig::TomlPP PkgConfig::SystemC PNG::PNG fmt::fmt)
target_compile_options(gfx_model PRIVATE ${GFXSIM_WARNINGS})

add_executable(gfxsim main.cpp)
target_link_libraries(gfxsim PRIVATE gfx_model)
set_target_properties(gfxsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
