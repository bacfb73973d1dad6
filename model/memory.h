// A memory: real bytes, and the time it takes to move them.
//
// Fidelity note: banks with one open row each, addresses interleaved across
// banks row by row (bank = addr / row_bytes mod banks). A transfer moves
// `bytes_per_cycle` per memory cycle; each burst that finds its bank on
// another row pays `row_miss_cycles` (precharge and activate), serialised
// with the data: bank parallelism that a real controller would use to hide
// a miss behind another bank's data is not modelled, so row misses are an
// upper bound on their cost. Reads add `cas_cycles` of latency to their
// completion but not to the time the memory is busy (pipelined). Refresh is
// not modelled.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/timing.h"
#include "common/params.h"

namespace gfx {

struct MemoryStats {
  uint64_t bytes_read = 0, bytes_written = 0;
  uint64_t bursts = 0, row_hits = 0, row_misses = 0;
};

class Memory {
 public:
  Memory(std::string name, const MemoryParams& p, uint32_t burst_bytes);

  const std::string& name() const { return name_; }
  // Address space: regions at fixed addresses, each with its own storage so
  // that re-sizing one (a new window) leaves pointers into the others valid.
  // `region` returns the base address; re-mapping a name replaces it.
  uint64_t map_region(const std::string& region, uint64_t bytes);
  // The bytes at `addr`, for the functional cores and the video controller.
  uint8_t* data(uint64_t addr);
  uint64_t region_base(const std::string& region) const;

  // Time the memory is busy moving `bytes` of the access starting at
  // `offset` bytes into it (a chunk of it), updating the open rows. After
  // each burst, the rows of `interleaved` addresses are opened (no bytes, no
  // counts): the bursts other masters would have slipped in between had
  // the bus arbitrated every burst (approx fidelity's stand-in for it).
  sc_time transfer(const MemAccess& a, uint64_t offset, uint64_t bytes, bool write,
                   const std::vector<uint64_t>& interleaved = {});
  sc_time read_latency() const { return clock_.cycles(static_cast<double>(p_.cas_cycles)); }

  const MemoryStats& stats() const { return stats_; }
  const Clock& clock() const { return clock_; }

 private:
  // The bank of `addr` and its row in that bank: shifts when row_bytes and
  // banks are powers of two (the common case), divisions otherwise.
  std::pair<uint64_t, int64_t> bank_row(uint64_t addr) const {
    if (row_shift_ >= 0 && bank_bits_ >= 0) {
      const uint64_t index = addr >> row_shift_;
      return {index & ((uint64_t{1} << bank_bits_) - 1), static_cast<int64_t>(index >> bank_bits_)};
    }
    const uint64_t index = addr / static_cast<uint64_t>(p_.row_bytes);
    const uint64_t banks = static_cast<uint64_t>(p_.banks);
    return {index % banks, static_cast<int64_t>(index / banks)};
  }
  void open_row(uint64_t addr);
  std::string name_;
  MemoryParams p_;
  uint32_t burst_bytes_;
  Clock clock_;
  // calloc'd: the OS hands out zero pages on first touch, so a large region
  // the run barely uses (the 16 MiB vertex heap) costs no memset.
  struct FreeBytes {
    void operator()(uint8_t* p) const { std::free(p); }
  };
  struct Region {
    std::string name;
    uint64_t base;
    uint64_t size;
    std::unique_ptr<uint8_t, FreeBytes> bytes;
  };
  std::vector<Region> regions_;
  uint64_t next_base_ = 0;
  std::vector<int64_t> open_row_;
  // log2 of row_bytes, banks and burst_bytes when they are powers of two
  // (the common case, and the fast path), else -1 (each on its own).
  int row_shift_, bank_bits_, burst_shift_;
  MemoryStats stats_;
};

}  // namespace gfx
