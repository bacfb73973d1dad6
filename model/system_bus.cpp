#include "system_bus.h"

#include <algorithm>
#include <cmath>

namespace gfx {

SystemBus::SystemBus(sc_core::sc_module_name name, const BusParams& p, bool detailed, Memory& memory)
    : sc_module(name), p_(p), clock_(p.clock_mhz * 1e6),
      chunk_bytes_(static_cast<uint64_t>(detailed ? p.burst_bytes : std::max(p.chunk_bytes, p.burst_bytes))),
      memory_(memory) {
  SC_THREAD(arbiter);
}

int SystemBus::master(const std::string& name) {
  for (size_t i = 0; i < stats_.size(); ++i)
    if (stats_[i].name == name) return static_cast<int>(i);
  queues_.emplace_back();
  queues_.back().priority = p_.priority_of(name);
  queues_.back().weight = p_.weight_of(name);
  stats_.push_back(BusMasterStats{name, 0, 0, 0, {}, {}});
  return static_cast<int>(stats_.size() - 1);
}

namespace {

uint64_t total_bytes(const std::vector<MemAccess>& a) {
  uint64_t n = 0;
  for (const MemAccess& x : a) n += x.bytes();
  return n;
}

}  // namespace

std::shared_ptr<BusPort::PendingRead> SystemBus::read_async(int m, const std::vector<MemAccess>& a, sc_time at) {
  auto r = std::make_shared<PendingRead>();
  if (total_bytes(a) == 0) {
    r->finish = at;
    r->granted = true;
    return r;
  }
  queues_[m].requests.push_back(Request{a, false, at, 0, 0, r});
  ++stats_[m].requests;
  request_.notify(sc_core::SC_ZERO_TIME);
  return r;
}

sc_time SystemBus::write(int m, const std::vector<MemAccess>& a, sc_time at) {
  if (total_bytes(a) == 0) return at;
  MasterQueue& q = queues_[m];
  sc_time accepted = at;
  if (q.posted >= p_.write_buffer) {
    while (q.posted >= p_.write_buffer) {
      q.waiting_for_credit = true;
      sc_core::wait(q.credit);
    }
    accepted = std::max(at, sc_core::sc_time_stamp());
  }
  q.requests.push_back(Request{a, true, accepted, 0, 0, nullptr});
  ++q.posted;
  ++stats_[m].requests;
  request_.notify(sc_core::SC_ZERO_TIME);
  return accepted;
}

sc_time SystemBus::drain(int m, sc_time at) {
  MasterQueue& q = queues_[m];
  while (q.posted > 0) {
    q.waiting_for_drain = true;
    sc_core::wait(q.drained);
  }
  return std::max(at, q.last_write_done);
}

void SystemBus::arbiter() {
  sc_time settled = sc_core::sc_max_time();
  while (true) {
    bool any = false;
    sc_time earliest = sc_core::sc_max_time();
    for (const MasterQueue& q : queues_) {
      if (q.requests.empty()) continue;
      any = true;
      earliest = std::min(earliest, q.requests.front().stamp);
    }
    if (!any) {
      sc_core::wait(request_);
      continue;
    }
    const sc_time now = sc_core::sc_time_stamp();
    const sc_time start = std::max(earliest, bus_free_);
    if (start > now) {
      sc_core::wait(start - now, request_);
      continue;
    }
    if (settled != now) {
      // Let the requests issued at this same time arrive before deciding.
      settled = now;
      sc_core::wait(sc_core::SC_ZERO_TIME);
      continue;
    }
    grant(choose(now), now);
  }
}

int SystemBus::choose(const sc_time& now) {
  const int n = static_cast<int>(queues_.size());
  const auto waiting = [&](int m) { return !queues_[m].requests.empty() && queues_[m].requests.front().stamp <= now; };
  if (p_.arbitration == "fixed_priority") {
    int best = -1;
    for (int m = 0; m < n; ++m)
      if (waiting(m) && (best < 0 || queues_[m].priority < queues_[best].priority)) best = m;
    return best;
  }
  if (p_.arbitration == "weighted" && last_granted_ >= 0 && waiting(last_granted_) &&
      queues_[last_granted_].grants_left > 0) {
    --queues_[last_granted_].grants_left;
    return last_granted_;
  }
  for (int k = 1; k <= n; ++k) {
    const int m = (last_granted_ + k + n) % n;
    if (waiting(m)) {
      queues_[m].grants_left = queues_[m].weight - 1;
      return m;
    }
  }
  return -1;
}

void SystemBus::grant(int m, const sc_time& now) {
  MasterQueue& q = queues_[m];
  Request& r = q.requests.front();
  // One chunk, across as many of the request's accesses as it reaches.
  // At approx fidelity the other masters waiting now would each have had a
  // burst between this chunk's bursts at detailed fidelity, closing rows:
  // the memory opens their rows between bursts so row misses come out alike.
  interleaved_.clear();
  if (chunk_bytes_ > static_cast<uint64_t>(p_.burst_bytes)) {
    // Masters whose requests arrive while the chunk moves count too.
    const sc_time horizon = now + clock_.cycles(static_cast<double>(chunk_bytes_) / static_cast<double>(p_.width_bytes));
    for (size_t o = 0; o < queues_.size(); ++o) {
      if (static_cast<int>(o) == m || queues_[o].requests.empty()) continue;
      const Request& w = queues_[o].requests.front();
      if (w.stamp > horizon || w.current >= w.accesses.size()) continue;
      const MemAccess& x = w.accesses[w.current];
      interleaved_.push_back(x.addr + (w.offset / x.row_bytes) * x.pitch + w.offset % x.row_bytes);
    }
  }
  uint64_t bytes = 0;
  sc_time mem;
  while (bytes < chunk_bytes_ && r.current < r.accesses.size()) {
    const MemAccess& a = r.accesses[r.current];
    const uint64_t n = std::min(chunk_bytes_ - bytes, a.bytes() - r.offset);
    if (n > 0) mem += memory_.transfer(a, r.offset, n, r.write, interleaved_);
    bytes += n;
    r.offset += n;
    if (r.offset >= a.bytes()) {
      ++r.current;
      r.offset = 0;
    }
  }
  const double bus_cycles = std::ceil(static_cast<double>(bytes) / static_cast<double>(p_.width_bytes));
  sc_time d = std::max(mem, clock_.cycles(bus_cycles));
  if (d == sc_core::SC_ZERO_TIME) d = ps(1);
  BusMasterStats& s = stats_[m];
  s.wait += now - r.stamp;
  s.busy += d;
  s.bytes += bytes;
  ++s.chunks;
  busy_ += d;
  if (timeline_) timeline_->grant(name(), s.name, now, now + d);
  bus_free_ = now + d;
  last_granted_ = m;
  if (r.current < r.accesses.size()) {
    r.stamp = bus_free_;  // the rest may follow at once, if it wins again
    return;
  }
  if (r.write) {
    --q.posted;
    q.last_write_done = bus_free_;
    if (q.waiting_for_credit) {
      q.waiting_for_credit = false;
      q.credit.notify(d);
    }
    if (q.posted == 0 && q.waiting_for_drain) {
      q.waiting_for_drain = false;
      q.drained.notify(d);
    }
  } else {
    r.read->finish = bus_free_ + memory_.read_latency();
    r.read->granted = true;
    r.read->arrived.notify(r.read->finish - now);
  }
  q.requests.pop_front();
}

}  // namespace gfx
