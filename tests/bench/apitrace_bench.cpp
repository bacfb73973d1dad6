// Read speed of the apitrace importer: each committed recording
// (traces/recorded/*.trace) and a synthetic 2M-call immediate-mode trace in
// apitrace's format (several 1 MiB snappy chunks). Reports MB/s of .trace
// file (bytes_per_second), MB/s of the uncompressed stream, gfxsim calls/s,
// and the process's peak RSS, to show that memory stays flat. Compare with
// `apitrace dump` on the same files: scripts/bench_apitrace.sh.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "../apitrace/trace_builder.h"
#include "apitrace/apitrace_reader.h"

namespace {

namespace fs = std::filesystem;
using gfx::trace::ApitraceReader;
using gfx::trace::Call;
namespace t = gfx::trace::testing;

std::string recorded(const std::string& name) {
  return std::string(GFXSIM_SOURCE_DIR) + "/traces/recorded/" + name + ".trace";
}

// 2M glVertex3f calls in glBegin/glEnd batches, a swap every 10,000. Written
// by a child process, so that the peak RSS reported is the reader's alone.
void write_synthetic(const std::string& p) {
    t::TraceBuilder b;
    b.call("glXMakeCurrent", {t::Ptr(1), t::I(2), t::Ptr(3)});
    b.call("glViewport", {t::I(0), t::I(0), t::I(640), t::I(480)}, true);
    for (int k = 0; k < 2'000'000; ++k) {
      if (k % 1000 == 0) b.call("glBegin", {t::E(4)});
      b.call("glVertex3f", {t::F(static_cast<float>(k % 640)), t::F(static_cast<float>(k % 480)), t::F(0.5f)});
      if (k % 1000 == 999) b.call("glEnd", {});
      if (k % 10000 == 9999) b.call("glXSwapBuffers", {t::Ptr(1), t::I(2)});
    }
    t::write_file(p, b.file_bytes());
}

const std::string& synthetic_trace() {
  static const std::string path = [] {
    const std::string p = (fs::temp_directory_path() / "gfxsim-apitrace-bench.trace").string();
    const pid_t child = fork();
    if (child == 0) {
      write_synthetic(p);
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    return p;
  }();
  return path;
}

void read_trace(benchmark::State& state, const std::string& path) {
  uint64_t calls = 0, file_bytes = 0, stream_bytes = 0, apitrace_calls = 0;
  for (auto _ : state) {
    ApitraceReader r(path);
    Call c;
    while (r.next(c)) ++calls;
    file_bytes += r.file_size();
    stream_bytes += r.stream_bytes_consumed();
    apitrace_calls = r.apitrace_calls();
    benchmark::DoNotOptimize(c);
  }
  state.SetBytesProcessed(static_cast<int64_t>(file_bytes));
  state.counters["stream_MB/s"] = benchmark::Counter(static_cast<double>(stream_bytes) / 1e6, benchmark::Counter::kIsRate);
  state.counters["calls/s"] = benchmark::Counter(static_cast<double>(calls), benchmark::Counter::kIsRate);
  state.counters["apitrace_calls"] = static_cast<double>(apitrace_calls);
  state.counters["file_KB"] = static_cast<double>(fs::file_size(path)) / 1024.0;
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  state.counters["peak_RSS_MB"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
}

void BM_Recorded(benchmark::State& state, const char* name) { read_trace(state, recorded(name)); }
void BM_Synthetic2M(benchmark::State& state) { read_trace(state, synthetic_trace()); }

BENCHMARK_CAPTURE(BM_Recorded, gears, "gears")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Recorded, demo, "demo")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Recorded, bunny, "bunny")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Recorded, piglit_tri, "piglit_tri")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Synthetic2M)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
