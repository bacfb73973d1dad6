// Parse speed of the trace readers on a 1M-triangle trace in two shapes
// (immediate mode: glBegin/glColor3ub/glVertex3f; client arrays: data blocks
// and one glDrawElements), each in text and binary. Reports MB/s
// (bytes_per_second), calls/s, data block values/s, and the process's peak RSS after parsing, to
// show that memory stays flat: the traces are generated in a child process,
// so the peak is the readers' alone.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "trace_io.h"

namespace {

namespace fs = std::filesystem;
using gfx::trace::Call;
using gfx::trace::CallId;
using gfx::trace::ElemType;
using gfx::trace::make_call;

constexpr int kTriangles = 1'000'000;
constexpr int kBatch = 1000;  // triangles per glBegin/glEnd
constexpr double kGlTriangles = 4;  // GL_TRIANGLES
constexpr double kFloat = 0x1406, kUnsignedByte = 0x1401, kUnsignedInt = 0x1405;
constexpr double kVertexArray = 0x8074, kColorArray = 0x8076;

void write_immediate(gfx::trace::TraceWriter& w) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> pos(-1.0f, 1.0f);
  w.write(make_call(CallId::window, {1024, 768}));
  w.write(make_call(CallId::glClear, {0x4100}));
  for (int b = 0; b < kTriangles / kBatch; ++b) {
    w.write(make_call(CallId::glBegin, {kGlTriangles}));
    for (int v = 0; v < 3 * kBatch; ++v) {
      w.write(make_call(CallId::glColor3ub, {double(rng() & 255), double(rng() & 255), double(rng() & 255)}));
      w.write(make_call(CallId::glVertex3f, {pos(rng), pos(rng), pos(rng)}));
    }
    w.write(make_call(CallId::glEnd));
  }
  w.write(make_call(CallId::present));
}

// A grid of 1000 x 500 quads, two triangles each.
void write_arrays(gfx::trace::TraceWriter& w) {
  constexpr int kW = 1000, kH = kTriangles / kW / 2;
  std::mt19937 rng(43);
  std::uniform_real_distribution<float> bump(-0.001f, 0.001f);
  std::vector<float> xyz;
  std::vector<uint8_t> rgb;
  for (int y = 0; y <= kH; ++y)
    for (int x = 0; x <= kW; ++x) {
      xyz.insert(xyz.end(), {2.0f * x / kW - 1 + bump(rng), 2.0f * y / kH - 1 + bump(rng), bump(rng)});
      rgb.insert(rgb.end(), {uint8_t(rng()), uint8_t(rng()), uint8_t(rng())});
    }
  std::vector<uint32_t> idx;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const uint32_t a = y * (kW + 1) + x, b = a + 1, c = a + kW + 1, d = c + 1;
      idx.insert(idx.end(), {a, b, c, c, b, d});
    }
  w.write(make_call(CallId::window, {1024, 768}));
  w.write(gfx::trace::make_data(1, ElemType::F32, xyz.data(), xyz.size() * sizeof(float)));
  w.write(gfx::trace::make_data(2, ElemType::U8, rgb.data(), rgb.size()));
  w.write(gfx::trace::make_data(3, ElemType::U32, idx.data(), idx.size() * sizeof(uint32_t)));
  w.write(make_call(CallId::glEnableClientState, {kVertexArray}));
  w.write(make_call(CallId::glEnableClientState, {kColorArray}));
  w.write(make_call(CallId::glVertexPointer, {3, kFloat, 0, 1}));
  w.write(make_call(CallId::glColorPointer, {3, kUnsignedByte, 0, 2}));
  w.write(make_call(CallId::glDrawElements, {kGlTriangles, double(idx.size()), kUnsignedInt, 3}));
  w.write(make_call(CallId::present));
}

// The four traces, written once in a child process into a temp folder that
// goes away at exit.
struct Traces {
  fs::path dir;
  Traces() {
    std::string pattern = (fs::temp_directory_path() / "gfxsim-bench-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    dir = pattern;
    const pid_t pid = ::fork();
    if (pid == 0) {
      for (const char* name : {"immediate.gtr", "immediate.gtrb", "arrays.gtr", "arrays.gtrb"}) {
        auto w = gfx::trace::create_trace_writer((dir / name).string());
        if (std::string(name).rfind("immediate", 0) == 0) write_immediate(*w);
        else write_arrays(*w);
        w->finish();
      }
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) std::abort();
  }
  ~Traces() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string path(const char* name) const { return (dir / name).string(); }
};

const Traces& traces() {
  static const Traces t;
  return t;
}

double peak_rss_mib() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
}

void BM_Parse(benchmark::State& state, const char* name) {
  const std::string path = traces().path(name);
  const auto size = fs::file_size(path);
  Call call;
  uint64_t calls = 0, values = 0;
  for (auto _ : state) {
    auto reader = gfx::trace::open_trace(path);
    while (reader->next(call)) {
      ++calls;
      if (call.id == CallId::data) values += call.data_count();
    }
    benchmark::DoNotOptimize(call);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * size));
  state.counters["calls/s"] = benchmark::Counter(static_cast<double>(calls), benchmark::Counter::kIsRate);
  state.counters["data_values/s"] = benchmark::Counter(static_cast<double>(values), benchmark::Counter::kIsRate);
  state.counters["file_MiB"] = static_cast<double>(size) / (1 << 20);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

// Immediate mode first: its peak RSS is the readers' flat footprint; the
// array traces then add their largest data block (12 MB of indices).
BENCHMARK_CAPTURE(BM_Parse, immediate_text, "immediate.gtr")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Parse, immediate_binary, "immediate.gtrb")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Parse, arrays_text, "arrays.gtr")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Parse, arrays_binary, "arrays.gtrb")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
