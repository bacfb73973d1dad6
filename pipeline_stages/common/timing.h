// Time for the SystemC units: clocks, a unit base with its own local time,
// and bounded FIFOs that carry time stamps.
//
// Fidelity note: time is annotated per work item, never ticked per clock
// (DESIGN.md rule 2). Each unit runs ahead of SystemC's time on a local
// clock (temporal decoupling, as TLM-2.0's loosely-timed quantum keeper)
// and synchronises only when it is more than a quantum ahead. A FIFO item
// carries the time it was ready; the consumer starts it at max(its own
// time, ready). Back-pressure is exact: the k-th push into a FIFO of depth
// D cannot happen before the (k-D)-th pop, so a producer that finds the
// FIFO full stalls until that pop's time. The scheduling of SystemC
// threads only orders the work; the time stamps decide the cycles, so the
// result does not depend on the quantum beyond bus arbitration order.
// Invariant: a unit's local time is never behind SystemC's time.
#pragma once

#include <systemc>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

namespace gfx {

using sc_core::sc_time;

// A clock in integral picoseconds, so cycle arithmetic is exact.
class Clock {
 public:
  Clock() : Clock(500e6) {}
  explicit Clock(double hz);
  double hz() const { return hz_; }
  uint64_t period_ps() const { return period_ps_; }
  sc_time cycles(double n) const;            // n cycles as a duration (rounded to ps)
  double to_cycles(const sc_time& t) const;  // a duration in cycles of this clock

 private:
  double hz_;
  uint64_t period_ps_;
};

inline sc_time ps(uint64_t v) { return sc_time::from_value(v); }  // the time resolution is 1 ps
inline uint64_t to_ps(const sc_time& t) { return t.value(); }  // resolution is 1 ps

class Timeline;

// Where one unit's time went. Busy: working on an item. Stall: waiting
// for memory (a bus transaction) or the display (a swap). Blocked: its
// output FIFO was full (a unit further down is the limit). Idle: waiting
// for input; the rest of the time, computed at the end.
struct UnitTimes {
  sc_time busy, stall, blocked;
  uint64_t items = 0;
};

class TimedUnit : public sc_core::sc_module {
 public:
  TimedUnit(sc_core::sc_module_name name, const Clock& clock, sc_time quantum);

  const Clock& clock() const { return clock_; }
  sc_time local_time() const { return local_; }
  const UnitTimes& times() const { return times_; }
  bool enabled() const { return enabled_; }

  // `cycles` of work on the current item.
  void work(double cycles);
  // Waiting for memory or the display until `t`.
  void stall_until(const sc_time& t);
  // Output FIFO full until `t`.
  void blocked_until(const sc_time& t);
  // Waiting for input until `t`.
  void idle_until(const sc_time& t);
  // After a blocking SystemC wait: catch up with SystemC's time.
  void resume_after_wait();
  // Gives SystemC's kernel a turn when the unit is a quantum ahead.
  void sync_if_needed();
  void count_item() { ++times_.items; }
  void set_timeline(Timeline* t) { timeline_ = t; }
  void set_enabled(bool on) { enabled_ = on; }

 protected:
  Timeline* timeline() const { return timeline_; }

 private:
  Clock clock_;
  sc_time quantum_;
  sc_time local_;
  UnitTimes times_;
  Timeline* timeline_ = nullptr;
  bool enabled_ = true;
};

struct FifoStats {
  uint64_t items = 0;
  uint64_t full_stalls = 0;   // pushes whose slot was freed after the producer was ready (time stamps, not scheduling)
  sc_time residence;          // sum over items of (pop - push) time: Little's law gives the mean occupancy
};

// A bounded FIFO between two units, items in order, each with its ready time.
template <class T>
class TimedFifo {
 public:
  TimedFifo(std::string name, size_t depth);

  // The producer's item enters at max(producer time, time of the pop that
  // freed its slot); the producer stalls until then.
  void put(TimedUnit& producer, T item);
  // Blocks (idle) until an item is there; the consumer starts it at
  // max(consumer time, item ready).
  T get(TimedUnit& consumer);
  // The next item if one is already in the FIFO (a unit reading ahead into
  // its own queue), else nullptr; take it with get().
  const T* peek() const { return q_.empty() ? nullptr : &q_.front().item; }

  const std::string& name() const { return name_; }
  size_t depth() const { return depth_; }
  const FifoStats& stats() const { return stats_; }
  void set_timeline(Timeline* t) { timeline_ = t; }

 private:
  struct Entry {
    T item;
    sc_time ready;
  };
  std::string name_;
  size_t depth_;
  std::deque<Entry> q_;
  std::vector<sc_time> pop_time_;  // pop time of item j at j % depth
  uint64_t pushed_ = 0, popped_ = 0;
  sc_core::sc_event not_empty_, not_full_;
  bool consumer_waiting_ = false, producer_waiting_ = false;
  FifoStats stats_;
  Timeline* timeline_ = nullptr;
};

// Records intervals for --timeline (Chrome trace-event JSON).
class Timeline {
 public:
  void busy(const std::string& unit, const sc_time& start, const sc_time& end);
  void counter(const std::string& name, const sc_time& at, int64_t value);
  void grant(const std::string& bus, const std::string& master, const sc_time& start, const sc_time& end);
  void instant(const std::string& name, const sc_time& at);
  // Writes {"traceEvents": [...]}: times in microseconds.
  void write(const std::string& path) const;

 private:
  struct Span {
    std::string track, name;
    uint64_t start_ps, end_ps;
  };
  struct Sample {
    std::string name;
    uint64_t at_ps;
    int64_t value;
  };
  std::vector<Span> spans_;
  std::vector<Sample> samples_;
  std::vector<std::pair<std::string, uint64_t>> instants_;
};

// ---- TimedFifo ----

template <class T>
TimedFifo<T>::TimedFifo(std::string name, size_t depth)
    : name_(std::move(name)), depth_(depth < 1 ? 1 : depth), pop_time_(depth_) {}

template <class T>
void TimedFifo<T>::put(TimedUnit& producer, T item) {
  bool waited = false;
  if (q_.size() >= depth_) {
    while (q_.size() >= depth_) {
      producer_waiting_ = true;
      sc_core::wait(not_full_);
    }
    waited = true;
  }
  // The wait for room is blocked time up to the (time-stamped) pop that
  // freed the slot, whatever SystemC's scheduling: so it does not depend on
  // the quantum. Only then catch up with the kernel's time, if behind.
  sc_time entry = producer.local_time();
  if (pushed_ >= depth_) entry = std::max(entry, pop_time_[pushed_ % depth_]);
  if (entry > producer.local_time()) ++stats_.full_stalls;
  producer.blocked_until(entry);
  if (waited) {
    producer.resume_after_wait();
    entry = std::max(entry, producer.local_time());
  }
  q_.push_back(Entry{std::move(item), entry});
  ++pushed_;
  if (timeline_) timeline_->counter(name_, entry, static_cast<int64_t>(q_.size()));
  if (consumer_waiting_) {
    consumer_waiting_ = false;
    not_empty_.notify(sc_core::SC_ZERO_TIME);
  }
}

template <class T>
T TimedFifo<T>::get(TimedUnit& consumer) {
  if (q_.empty()) {
    while (q_.empty()) {
      consumer_waiting_ = true;
      sc_core::wait(not_empty_);
    }
    consumer.resume_after_wait();
  }
  Entry e = std::move(q_.front());
  q_.pop_front();
  const sc_time start = std::max(consumer.local_time(), e.ready);
  consumer.idle_until(start);
  pop_time_[popped_ % depth_] = start;
  ++popped_;
  ++stats_.items;
  stats_.residence += start - e.ready;
  if (timeline_) timeline_->counter(name_, start, static_cast<int64_t>(q_.size()));
  if (producer_waiting_) {
    producer_waiting_ = false;
    not_full_.notify(sc_core::SC_ZERO_TIME);
  }
  return std::move(e.item);
}

// ---- memory access through a bus ----

// A memory access: `rows` segments of `row_bytes`, `pitch` bytes apart (a
// rectangle of a linear surface), or one segment when rows == 1.
struct MemAccess {
  uint64_t addr = 0;
  uint32_t row_bytes = 0;
  uint32_t rows = 1;
  uint64_t pitch = 0;
  uint64_t bytes() const { return static_cast<uint64_t>(row_bytes) * rows; }
};

// What a unit sees of the bus it is a master of.
class BusPort {
 public:
  virtual ~BusPort() = default;
  // The id of a named master ("depth", "color", ...), registered on first use.
  virtual int master(const std::string& name) = 0;
  // A read in flight: its data arrives at `finish` once `granted`.
  struct PendingRead {
    sc_core::sc_event arrived;
    sc_time finish;
    bool granted = false;
  };
  // Non-blocking read issued at `at` (>= SystemC's time): a unit fetches its
  // next batch while it works on this one, then complete()s it.
  virtual std::shared_ptr<PendingRead> read_async(int master, const std::vector<MemAccess>& a, sc_time at) = 0;
  // Blocks until the read's data has arrived; returns that time.
  static sc_time complete(PendingRead& r) {
    if (!r.granted || r.finish > sc_core::sc_time_stamp()) sc_core::wait(r.arrived);
    return r.finish;
  }
  // Blocks until all of `reads` have arrived; returns the last arrival, or
  // `at` when that is later.
  static sc_time complete(const std::vector<std::shared_ptr<PendingRead>>& reads, sc_time at) {
    for (const auto& r : reads) at = std::max(at, complete(*r));
    return at;
  }
  // Blocking read issued at `at` (>= SystemC's time): returns when the data
  // has arrived, with that time. Several accesses make one request.
  sc_time read(int master, const std::vector<MemAccess>& a, sc_time at) { return complete(*read_async(master, a, at)); }
  // Posted write issued at `at`: returns the time it was accepted (later
  // than `at` only when the master's write buffer was full).
  virtual sc_time write(int master, const std::vector<MemAccess>& a, sc_time at) = 0;
  // Blocks until every write the master has posted has moved to memory;
  // returns that time (at least `at`). A unit calls it before it reports
  // work done that others will read (a frame before its swap).
  virtual sc_time drain(int master, sc_time at) = 0;
  sc_time read(int master, const MemAccess& a, sc_time at) { return read(master, std::vector<MemAccess>{a}, at); }
  sc_time write(int master, const MemAccess& a, sc_time at) { return write(master, std::vector<MemAccess>{a}, at); }
};

}  // namespace gfx
