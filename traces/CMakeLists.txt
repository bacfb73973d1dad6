# The trace format: call table, readers and writers (this folder), scene
# generators (gen/), the apitrace importer (apitrace/). Sources are globbed so
# that each area adds files without editing this list.
file(GLOB GFX_TRACE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/apitrace/*.cpp)
add_library(gfx_trace STATIC ${GFX_TRACE_SOURCES})
target_include_directories(gfx_trace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gfx_trace PUBLIC fmt::fmt PRIVATE PkgConfig::Snappy)
target_compile_options(gfx_trace PRIVATE ${GFXSIM_WARNINGS})

file(GLOB GFX_GEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen/*.cpp)
if(GFX_GEN_SOURCES)
  add_library(gfx_gen STATIC ${GFX_GEN_SOURCES})
  target_include_directories(gfx_gen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gen)
  target_link_libraries(gfx_gen PUBLIC gfx_trace PRIVATE PkgConfig::Assimp)
  target_compile_options(gfx_gen PRIVATE ${GFXSIM_WARNINGS})
endif()
