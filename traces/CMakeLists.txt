add_library(gfx_trace STATIC
  call.cpp
)
target_include_directories(gfx_trace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gfx_trace PUBLIC fmt::fmt)
target_compile_options(gfx_trace PRIVATE ${GFXSIM_WARNINGS})
