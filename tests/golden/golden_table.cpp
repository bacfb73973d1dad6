// Prints the golden comparisons (golden_cases.h) as a markdown table: per
// group, the traces, frames and pixels compared, how many pixels differ
// from Mesa llvmpipe, the largest channel difference and the lowest PSNR of
// any frame. `gfx_golden_table [GROUP...]` limits it to the named groups.
// Exit status: 0 ok, 1 a comparison failed to run, 2 an unknown group.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/cpu.h"
#include "golden_cases.h"
#include "golden_compare.h"

namespace {

using namespace gfx::golden;

// The claim the golden tests make for the group (golden_*_test.cpp).
std::string claim(Tolerance t) {
  switch (t) {
    case Tolerance::Exact: return "0 differing";
    case Tolerance::Lit: return "max 2, >= 45 dB";
  }
  return "";
}

std::string psnr_text(double db) { return std::isinf(db) ? "inf" : fmt::format("{:.1f}", db); }

void print_row(const GoldenGroup& g) {
  gfx::ref::ReferenceRenderer renderer;  // one per group: its traces share their set-up
  SceneDiff total;
  const auto start = std::chrono::steady_clock::now();
  for (const GoldenTrace& t : g.traces) {
    const auto calls = t.make();
    SceneResult r = compare_scene(renderer, calls, t.label);
    for (const auto& d : r.diagnostics) std::fprintf(stderr, "%s: %s\n", t.label.c_str(), d.c_str());
    if (r.diff.differing_pixels) std::fprintf(stderr, "%s: %s\n", t.label.c_str(), r.diff.describe().c_str());
    total.add(r.diff);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("| %s | %s | %s | %zu | %llu | %llu | %llu (%.4f%%) | %d | %s | %.1f |\n", g.name.c_str(), g.what.c_str(),
              (claim(g.tolerance) + (g.pending.empty() ? "" : " (DISABLED: " + g.pending + ")")).c_str(),
              g.traces.size(), static_cast<unsigned long long>(total.frames),
              static_cast<unsigned long long>(total.pixels), static_cast<unsigned long long>(total.differing_pixels),
              100 * total.differing_fraction(), total.max_abs_diff, psnr_text(total.min_psnr_db).c_str(), s);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<GoldenGroup> groups;
  try {
    if (argc == 1) groups = golden_groups();
    for (int i = 1; i < argc; ++i) groups.push_back(golden_group(argv[i]));
  } catch (const std::out_of_range& e) {
    std::fprintf(stderr, "gfx_golden_table: error: %s\n", e.what());
    return 2;
  }
  try {
    gfx::ref::ReferenceRenderer probe;
    probe.execute(gfx::trace::make_call(gfx::trace::CallId::window, {1, 1}));
    std::printf("gfxsim functional path vs %s; CPU FMA: %s\n\n", probe.gl_renderer().c_str(),
                gfx::cpu_has_fma() ? "yes" : "no (llvmpipe rounds differently: expect differences)");
    std::printf("| group | what | claim | traces | frames | pixels | differing pixels | max diff | min PSNR dB | time s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (const auto& g : groups) print_row(g);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gfx_golden_table: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
