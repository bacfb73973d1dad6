# One folder per stage, each with its functional core (plain C++, no SystemC)
# and its SystemC unit; common/ holds what several stages share. Sources are
# globbed so that each stage adds files without editing this list.
file(GLOB_RECURSE GFX_PIPELINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gfx_pipeline STATIC ${GFX_PIPELINE_SOURCES})
target_include_directories(gfx_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gfx_pipeline PUBLIC gfx_trace fmt::fmt PkgConfig::SystemC nlohmann_json::nlohmann_json)
target_compile_options(gfx_pipeline PRIVATE ${GFXSIM_WARNINGS})
