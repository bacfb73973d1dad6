# Tests of the antialiasing modes (issue 6). They run build/gfxsim as a
# subprocess on small hand-written or generated 2D scenes and read the PNG
# frames and report.json: coverage of known shapes, convergence toward
# `analytic`, `none` equal to the non-antialiased pipeline, config errors,
# and the AA unit's cost in the timed report.
gfx_unit_test(gfx_aa_test SOURCES coverage_test.cpp convergence_test.cpp modes_test.cpp
              LIBS gfx_image nlohmann_json::nlohmann_json fmt::fmt LABELS aa)
add_dependencies(gfx_aa_test gfxsim)
