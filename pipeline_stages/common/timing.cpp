#include "timing.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

namespace gfx {

Clock::Clock(double hz) : hz_(hz), period_ps_(static_cast<uint64_t>(std::llround(1e12 / hz))) {
  if (period_ps_ == 0) period_ps_ = 1;
}

sc_time Clock::cycles(double n) const {
  const double v = n * static_cast<double>(period_ps_);
  return ps(v > 0 ? static_cast<uint64_t>(v + 0.5) : 0);
}

double Clock::to_cycles(const sc_time& t) const { return static_cast<double>(to_ps(t)) / static_cast<double>(period_ps_); }

TimedUnit::TimedUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum)
    : sc_module(name), clock_(clock), quantum_(quantum) {}

void TimedUnit::work(double cycles) {
  if (cycles <= 0) return;
  const sc_time start = local_;
  const sc_time d = clock_.cycles(cycles);
  local_ += d;
  times_.busy += d;
  if (timeline_) timeline_->busy(name(), start, local_);
}

void TimedUnit::stall_until(const sc_time& t) {
  if (t > local_) {
    times_.stall += t - local_;
    local_ = t;
  }
}

void TimedUnit::blocked_until(const sc_time& t) {
  if (t > local_) {
    times_.blocked += t - local_;
    local_ = t;
  }
}

void TimedUnit::idle_until(const sc_time& t) {
  if (t > local_) local_ = t;
}

void TimedUnit::resume_after_wait() { idle_until(sc_core::sc_time_stamp()); }

void TimedUnit::sync_if_needed() {
  const sc_time now = sc_core::sc_time_stamp();
  if (local_ > now + quantum_) sc_core::wait(local_ - now);
}

void Timeline::busy(const std::string& unit, const sc_time& start, const sc_time& end) {
  const uint64_t s = to_ps(start), e = to_ps(end);
  // Merge with the unit's previous span when they touch: keeps files small.
  if (!spans_.empty()) {
    for (auto it = spans_.rbegin(); it != spans_.rend() && it - spans_.rbegin() < 8; ++it) {
      if (it->track == unit && it->name == "busy") {
        if (it->end_ps == s) {
          it->end_ps = e;
          return;
        }
        break;
      }
    }
  }
  spans_.push_back({unit, "busy", s, e});
}

void Timeline::counter(const std::string& name, const sc_time& at, int64_t value) {
  samples_.push_back({name, to_ps(at), value});
}

void Timeline::grant(const std::string& bus, const std::string& master, const sc_time& start, const sc_time& end) {
  spans_.push_back({bus, master, to_ps(start), to_ps(end)});
}

void Timeline::instant(const std::string& name, const sc_time& at) { instants_.emplace_back(name, to_ps(at)); }

void Timeline::write(const std::string& path) const {
  nlohmann::json events = nlohmann::json::array();
  std::map<std::string, int> tids;
  const auto tid = [&](const std::string& track) {
    auto it = tids.find(track);
    if (it != tids.end()) return it->second;
    const int id = static_cast<int>(tids.size()) + 1;
    tids[track] = id;
    events.push_back({{"ph", "M"}, {"name", "thread_name"}, {"pid", 1}, {"tid", id}, {"args", {{"name", track}}}});
    return id;
  };
  const auto us = [](uint64_t p) { return static_cast<double>(p) / 1e6; };
  for (const Span& s : spans_)
    events.push_back({{"ph", "X"}, {"name", s.name}, {"pid", 1}, {"tid", tid(s.track)}, {"ts", us(s.start_ps)},
                      {"dur", us(s.end_ps - s.start_ps)}});
  for (const Sample& s : samples_)
    events.push_back({{"ph", "C"}, {"name", s.name}, {"pid", 1}, {"ts", us(s.at_ps)}, {"args", {{"items", s.value}}}});
  for (const auto& [name, at] : instants_)
    events.push_back({{"ph", "i"}, {"name", name}, {"pid", 1}, {"tid", tid("frames")}, {"ts", us(at)}, {"s", "g"}});
  std::ofstream f(path, std::ios::binary);
  f << nlohmann::json{{"traceEvents", events}, {"displayTimeUnit", "ns"}}.dump() << "\n";
  if (!f.good()) throw std::runtime_error(path + ": cannot write the timeline");
}

}  // namespace gfx
