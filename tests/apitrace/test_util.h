// Helpers shared by the apitrace tests: temporary files and reading a whole
// trace into a list of calls.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "apitrace/apitrace_reader.h"
#include "trace_builder.h"

namespace gfx::trace::testing {

// A file path unique to the running test (ctest runs tests in parallel).
inline std::string temp_path(const std::string& suffix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::path(GFXSIM_BINARY_DIR) / "apitrace-test-tmp";
  std::filesystem::create_directories(dir);
  std::string name = std::string(info->test_suite_name()) + "." + info->name() + suffix;
  for (char& c : name)
    if (c == '/') c = '_';  // parameterised tests are named Suite/Test/N
  return (dir / name).string();
}

inline std::string write_temp(const std::string& bytes, const std::string& suffix = ".trace") {
  const std::string path = temp_path(suffix);
  write_file(path, bytes);
  return path;
}

struct ReadResult {
  std::vector<Call> calls;
  std::string error;  // empty when the trace ended cleanly
};

// Reads every call; a TraceError ends the list and is kept.
inline ReadResult read_all(ApitraceReader& r) {
  ReadResult out;
  Call c;
  try {
    while (r.next(c)) out.calls.push_back(c);
  } catch (const TraceError& e) {
    out.error = e.what();
  }
  return out;
}

inline ReadResult read_all(const std::string& path) {
  ApitraceReader r(path);
  return read_all(r);
}

inline size_t count_id(const std::vector<Call>& calls, CallId id) {
  size_t n = 0;
  for (const auto& c : calls) n += c.id == id;
  return n;
}

}  // namespace gfx::trace::testing
