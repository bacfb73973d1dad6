// The system bus: one arbiter in front of one memory, every master named.
//
// Fidelity note: masters issue requests stamped with their local time
// (never earlier than SystemC's time, see common/timing.h), so when
// SystemC's time reaches t every request stamped up to t has been issued;
// the arbiter grants in time order, and among requests waiting at the same
// time by the configured policy (round robin, fixed priority, weighted
// round robin). A grant moves one chunk (bus.chunk_bytes at approx
// fidelity, one burst at detailed: bursts are not interleaved on the bus),
// taking max(bus cycles, memory time)
// including row misses; a long request is re-arbitrated between chunks. At
// approx fidelity the rows the other waiting masters' bursts would have
// opened between the chunk's bursts are opened too (Memory::transfer), so
// contention costs the row misses it costs at detailed fidelity.
// A read's data arrives after its last chunk plus the memory latency; the
// master waits for it at once (read) or later (read_async); writes are
// posted into a per-master write buffer and block only when it is full. Requests issued in the same SystemC time step
// after the arbiter decided are served next: at most one chunk of
// ordering error.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "common/timing.h"
#include "memory.h"
#include "common/params.h"

namespace gfx {

struct BusMasterStats {
  std::string name;
  uint64_t bytes = 0, requests = 0, chunks = 0;
  sc_time wait;  // time its requests waited for the bus (arbitration and others' transfers)
  sc_time busy;  // time the bus spent on its chunks
};

class SystemBus : public sc_core::sc_module, public BusPort {
 public:
  SC_HAS_PROCESS(SystemBus);
  SystemBus(sc_core::sc_module_name name, const BusParams& p, bool detailed, Memory& memory);

  int master(const std::string& name) override;
  using BusPort::read;
  using BusPort::write;
  std::shared_ptr<PendingRead> read_async(int master, const std::vector<MemAccess>& a, sc_time at) override;
  sc_time write(int master, const std::vector<MemAccess>& a, sc_time at) override;
  sc_time drain(int master, sc_time at) override;

  const std::vector<BusMasterStats>& masters() const { return stats_; }
  sc_time busy_time() const { return busy_; }
  const Clock& clock() const { return clock_; }
  Memory& memory() { return memory_; }
  void set_timeline(Timeline* t) { timeline_ = t; }

 private:
  struct Request {
    std::vector<MemAccess> accesses;
    bool write = false;
    sc_time stamp;        // when the next chunk may start
    size_t current = 0;   // access being moved
    uint64_t offset = 0;  // bytes of it moved so far
    std::shared_ptr<PendingRead> read;  // reads: told when the data is there
  };
  struct MasterQueue {
    std::deque<Request> requests;
    int posted = 0;  // outstanding posted writes
    sc_core::sc_event credit;
    bool waiting_for_credit = false;
    sc_core::sc_event drained;
    bool waiting_for_drain = false;
    sc_time last_write_done;
    int64_t priority = 0, weight = 1, grants_left = 0;
  };

  void arbiter();
  int choose(const sc_time& now);
  std::vector<uint64_t> interleaved_;  // grant(): the other waiting masters' next addresses
  void grant(int m, const sc_time& now);

  BusParams p_;
  Clock clock_;
  uint64_t chunk_bytes_;
  Memory& memory_;
  std::deque<MasterQueue> queues_;  // deque: sc_event cannot move
  std::vector<BusMasterStats> stats_;
  sc_core::sc_event request_;
  sc_time bus_free_;
  sc_time busy_;
  int last_granted_ = -1;
  Timeline* timeline_ = nullptr;
};

}  // namespace gfx
