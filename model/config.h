// The configuration of a run: every unit's Params, loaded from one TOML file
// plus `--set unit.key=value` overrides. An unknown key, a value of the
// wrong type or out of range is a ConfigError naming the file and line (or
// the --set argument) and what was expected.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "params.h"

namespace gfx {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Config {
  ClipParams clip;
  RasterParams raster;

  // Calls visit(unit_name, params) for every unit.
  template <class F>
  void for_each_unit(F&& f) {
    f(ClipParams::kUnit, clip);
    f(RasterParams::kUnit, raster);
  }

  // Defaults, then the file (if not empty), then each "unit.key=value".
  static Config load(const std::string& toml_path, const std::vector<std::string>& overrides);

  // Every key with its value, for reports: {"unit": {"key": value}}.
  nlohmann::json to_json();
  // Every key with default, range or choices, unit and description.
  static std::string describe();
};

}  // namespace gfx
