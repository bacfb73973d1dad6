// A one-line progress display on stderr for runs longer than a second, only
// when stderr is a terminal and --quiet is not given.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace gfx {

class Progress {
 public:
  explicit Progress(bool enabled);
  ~Progress();
  // Cheap to call often: redraws at most five times a second.
  void update(uint64_t frames, uint64_t bytes_done, uint64_t bytes_total);
  void finish();

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace gfx
