// The configuration of a run: every unit's Params, loaded from one TOML file
// plus `--set unit.key=value` overrides. An unknown key, a value of the
// wrong type or out of range is a ConfigError naming the file and line (or
// the --set argument) and what was expected.
#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "common/params.h"

namespace gfx {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Config {
  SimParams sim;
  CpuParams cpu;
  BusParams bus;
  MemoryParams memory;
  DisplayParams display;
  DpParams dp;
  VertexParams vertex;
  ClipParams clip;
  SetupParams setup;
  RasterParams raster;
  DepthParams depth;
  FragmentParams fragment;
  RopParams rop;
  FifoParams fifo;

  // Calls f(unit_name, params) for every unit.
  template <class F>
  void for_each_unit(F&& f) {
    f(SimParams::kUnit, sim);
    f(CpuParams::kUnit, cpu);
    f(BusParams::kUnit, bus);
    f(MemoryParams::kUnit, memory);
    f(DisplayParams::kUnit, display);
    f(DpParams::kUnit, dp);
    f(VertexParams::kUnit, vertex);
    f(ClipParams::kUnit, clip);
    f(SetupParams::kUnit, setup);
    f(RasterParams::kUnit, raster);
    f(DepthParams::kUnit, depth);
    f(FragmentParams::kUnit, fragment);
    f(RopParams::kUnit, rop);
    f(FifoParams::kUnit, fifo);
  }

  // Defaults, then the file (if not empty), then each "unit.key=value".
  static Config load(const std::string& toml_path, const std::vector<std::string>& overrides);

  // Every key with its value, for reports: {"unit": {"key": value}}.
  nlohmann::json to_json();
  // Every key with default, range or choices, unit and description.
  static std::string describe();
};

}  // namespace gfx
