# Each stage's folder holds its functional core (plain C++) and its SystemC unit.
add_library(gfx_pipeline STATIC pipeline_placeholder.cpp)
target_include_directories(gfx_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gfx_pipeline PUBLIC gfx_trace fmt::fmt)
target_compile_options(gfx_pipeline PRIVATE ${GFXSIM_WARNINGS})
