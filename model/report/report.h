// The report of a run: DIR/report.json (versioned, for machines) and
// DIR/report.txt (aligned tables, for people). Both are functions of the
// trace and the configuration only: no times, dates or host names, so the
// same input gives the same bytes.
//
// report.json, version 1:
//   gfxsim_report   1
//   trace           {path, format, bytes, width, height}
//   config          every configuration key and its value
//   frames[i]       {index, file, stats: {"group.name": value}}
//   total           {"group.name": {value, unit, description}}
//   dropped_primitives {reason: count}
//   front_end       calls, draws, vertices, display-list calls, data bytes
//   diagnostics     {gl_errors: {what: {count, first_at}}, unmodelled: {...}}
//   error           present only when a trace error stopped the run
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "config.h"
#include "diagnostics.h"
#include "run.h"

namespace gfx {

inline constexpr int kReportVersion = 1;

nlohmann::json build_report(const RunResult& r, Config& config, const Diagnostics& diag);
std::string report_text(const nlohmann::json& report);
// Writes report.json and report.txt into `dir`; throws std::runtime_error.
void write_report(const std::string& dir, const nlohmann::json& report);

}  // namespace gfx
