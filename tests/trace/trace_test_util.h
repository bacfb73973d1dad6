// Helpers for the trace format tests: temporary folders, files as byte
// strings, whole traces in memory, and a trace that uses every call of
// calls.def with edge values (NaN payloads, -0, inf, denormals, extremes).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "call.h"

namespace gfx::trace::test {

// A fresh folder under the system temp dir, removed with its contents.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

void write_file(const std::string& path, const std::string& bytes);
std::string read_file(const std::string& path);

// All calls of the trace at `path` (throws TraceError like the reader).
std::vector<Call> read_all(const std::string& path);
// The trace in the text or binary form, as bytes.
std::string to_text(const std::vector<Call>& calls);
std::string to_binary(const std::vector<Call>& calls);

// Reads `path` to the end and returns the TraceError message; fails the
// current test (and returns "") if the reader does not throw.
std::string read_error(const std::string& path);

// Every call of calls.def, each several times with edge values for its
// argument types, plus data blocks of every element type.
std::vector<Call> every_call_trace();

}  // namespace gfx::trace::test
