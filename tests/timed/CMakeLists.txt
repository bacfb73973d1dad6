# Tests of the timed model (issue 4). Whole-model tests run build/gfxsim as a
# subprocess (SystemC elaborates one simulation per process) and read
# report.json; the formula tests elaborate one module or a bus alone, one
# test per process (gfx_systemc_test).
set(GFX_TIMED_SUBPROCESS_LIBS nlohmann_json::nlohmann_json fmt::fmt)

gfx_unit_test(gfx_timed_invariants_test SOURCES invariants_test.cpp LIBS ${GFX_TIMED_SUBPROCESS_LIBS} LABELS timed)
add_dependencies(gfx_timed_invariants_test gfxsim)

gfx_systemc_test(gfx_timed_formulas_test SOURCES formulas_test.cpp LIBS gfx_model LABELS timed)

gfx_unit_test(gfx_timed_what_if_test SOURCES what_if_test.cpp write_accounting_test.cpp
              LIBS ${GFX_TIMED_SUBPROCESS_LIBS} LABELS timed)
add_dependencies(gfx_timed_what_if_test gfxsim)

# gfx_model first on the link line (read_png), as tests/golden explains.
gfx_unit_test(gfx_timed_scanout_test SOURCES scanout_test.cpp LIBS gfx_model ${GFX_TIMED_SUBPROCESS_LIBS} LABELS timed)
add_dependencies(gfx_timed_scanout_test gfxsim)
