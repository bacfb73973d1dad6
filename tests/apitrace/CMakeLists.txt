# The apitrace importer: format layer on exact bytes, GL mapping, the committed
# recordings against apitrace's own counts, and damaged files.
gfx_unit_test(apitrace_test
  SOURCES apitrace_format_test.cpp apitrace_mapping_test.cpp apitrace_recorded_test.cpp
          apitrace_robustness_test.cpp
  LIBS gfx_trace nlohmann_json::nlohmann_json PkgConfig::Snappy)
