# The independent reference: traces replayed through Mesa (OSMesa, pinned to
# llvmpipe). gfx_reference is the reusable replayer, gfx_osmesa_replay its
# command line (frames to PNG, --bench timing).
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

add_library(gfx_reference STATIC client_memory.cpp gl_dispatch.cpp list_graph.cpp reference_renderer.cpp
            reference_arrays.cpp reference_lists.cpp reference_client_calls.cpp replay_timing.cpp)
target_include_directories(gfx_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Only libOSMesa: it carries its own GL entry points, and mixing in libGL
# (glvnd) would route calls to another dispatch.
target_link_libraries(gfx_reference PUBLIC gfx_image gfx_trace fmt::fmt PRIVATE PkgConfig::OSMesa)
target_compile_options(gfx_reference PRIVATE ${GFXSIM_WARNINGS})

add_executable(gfx_osmesa_replay osmesa_replay.cpp)
target_link_libraries(gfx_osmesa_replay PRIVATE gfx_reference CLI11::CLI11)
target_compile_options(gfx_osmesa_replay PRIVATE ${GFXSIM_WARNINGS})
set_target_properties(gfx_osmesa_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

gfx_unit_test(gfx_image_test SOURCES image_test.cpp LIBS gfx_image)
gfx_unit_test(gfx_client_memory_test SOURCES client_memory_test.cpp LIBS gfx_reference)
gfx_unit_test(gfx_reference_renderer_test SOURCES reference_renderer_test.cpp LIBS gfx_reference)
gfx_unit_test(gfx_osmesa_replay_test SOURCES osmesa_replay_test.cpp LIBS gfx_reference)
add_dependencies(gfx_osmesa_replay_test gfx_osmesa_replay)
gfx_unit_test(gfx_reference_fuzz_test SOURCES reference_fuzz_test.cpp LIBS gfx_reference)
gfx_unit_test(gfx_list_graph_test SOURCES list_graph_test.cpp LIBS gfx_reference)
