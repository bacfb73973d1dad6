// Parameters of the units: one struct per unit, with defaults in the
// member initialisers and, in visit(), each key's range, unit and a
// one-line description, all in one place. The same visit() drives loading
// (TOML file and --set), validation, `gfxsim config dump` and the copy of
// the configuration in every report.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>

namespace gfx {

class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual void field(const char* key, bool& value, const char* unit, const char* description) = 0;
  virtual void field(const char* key, int64_t& value, int64_t min, int64_t max, const char* unit,
                     const char* description) = 0;
  virtual void field(const char* key, double& value, double min, double max, const char* unit,
                     const char* description) = 0;
  // A string from a fixed set of choices.
  virtual void field(const char* key, std::string& value, std::initializer_list<const char*> choices,
                     const char* description) = 0;
};

// The clip stage.
struct ClipParams {
  static constexpr const char* kUnit = "clip";
  double guard_band = 1.0;
  void visit(ParamVisitor& v) {
    v.field("guard_band", guard_band, 1.0, 1.0e6, "viewports",
            "x/y clip planes at this multiple of the viewport (1 = exact clipping, as Mesa)");
  }
};

// The rasterizer.
struct RasterParams {
  static constexpr const char* kUnit = "raster";
  std::string fill_convention = "bottom_left";
  void visit(ParamVisitor& v) {
    v.field("fill_convention", fill_convention, {"bottom_left", "top_left"},
            "horizontal edge that owns samples exactly on it, in GL's y-up terms (bottom_left: llvmpipe)");
  }
};

}  // namespace gfx
