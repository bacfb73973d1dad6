# Golden tests: gfxsim's functional path against Mesa llvmpipe (OSMesa, in
# process), frame by frame. gfx_golden holds the comparison and the list of
# compared traces; gfx_golden_table prints their figures as the README's
# accuracy table (scripts/accuracy_table.sh).
add_library(gfx_golden STATIC golden_compare.cpp golden_cases.cpp primitive_scene.cpp)
target_include_directories(gfx_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gfx_golden PUBLIC gfx_reference gfx_model gfx_gen fmt::fmt)
target_compile_options(gfx_golden PRIVATE ${GFXSIM_WARNINGS})

# gfx_model listed before GoogleTest on the link line: else gtest's weak
# std::string instances are taken from the first model object defining one,
# which may drag in SystemC units (and libsystemc's main wants sc_main).
gfx_unit_test(gfx_golden_test SOURCES golden_flat_test.cpp golden_lit_test.cpp golden_harness_test.cpp
              LIBS gfx_golden gfx_reference gfx_model gfx_pipeline LABELS golden)

add_executable(gfx_golden_table golden_table.cpp $<TARGET_OBJECTS:gfx_unit_sc_stub>)
target_link_libraries(gfx_golden_table PRIVATE gfx_golden)
target_compile_options(gfx_golden_table PRIVATE ${GFXSIM_WARNINGS})
set_target_properties(gfx_golden_table PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
