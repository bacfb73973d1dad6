#include "memory.h"

#include <algorithm>

namespace gfx {

Memory::Memory(std::string name, const MemoryParams& p, uint32_t burst_bytes)
    : name_(std::move(name)), p_(p), burst_bytes_(burst_bytes), clock_(p.clock_mhz * 1e6),
      open_row_(static_cast<size_t>(p.banks), -1) {}

uint64_t Memory::map_region(const std::string& region, uint64_t bytes) {
  // Regions are aligned to rows, so a region starts on a fresh row.
  const uint64_t align = static_cast<uint64_t>(p_.row_bytes * p_.banks);
  for (Region& r : regions_) {
    if (r.name != region) continue;
    if (bytes <= r.bytes.size()) {
      r.bytes.assign(r.bytes.size(), 0);
      return r.base;
    }
    r.bytes.clear();
    r.bytes.shrink_to_fit();
    r.name += " (unmapped)";
    break;
  }
  Region r{region, next_base_, std::vector<uint8_t>(bytes)};
  next_base_ = (next_base_ + bytes + align - 1) / align * align;
  regions_.push_back(std::move(r));
  return regions_.back().base;
}

uint8_t* Memory::data(uint64_t addr) {
  for (Region& r : regions_)
    if (addr >= r.base && addr < r.base + r.bytes.size()) return r.bytes.data() + (addr - r.base);
  throw std::out_of_range(name_ + ": no memory mapped at this address");
}

uint64_t Memory::region_base(const std::string& region) const {
  for (const Region& r : regions_)
    if (r.name == region) return r.base;
  throw std::out_of_range(name_ + ": no region " + region);
}

sc_time Memory::transfer(const MemAccess& a, uint64_t offset, uint64_t bytes, bool write) {
  (write ? stats_.bytes_written : stats_.bytes_read) += bytes;
  double cycles = 0;
  const uint64_t row_bytes = static_cast<uint64_t>(p_.row_bytes);
  const uint64_t banks = static_cast<uint64_t>(p_.banks);
  uint64_t done = 0;
  while (done < bytes) {
    // Where this piece of the (possibly strided) access lies.
    const uint64_t pos = offset + done;
    const uint64_t seg = pos / a.row_bytes, in_seg = pos % a.row_bytes;
    const uint64_t addr = a.addr + seg * a.pitch + in_seg;
    const uint64_t burst_end = (addr / burst_bytes_ + 1) * burst_bytes_;
    const uint64_t n = std::min({bytes - done, a.row_bytes - in_seg, burst_end - addr});
    const uint64_t bank = (addr / row_bytes) % banks;
    const int64_t row = static_cast<int64_t>(addr / (row_bytes * banks));
    ++stats_.bursts;
    if (open_row_[bank] == row) {
      ++stats_.row_hits;
    } else {
      ++stats_.row_misses;
      open_row_[bank] = row;
      cycles += static_cast<double>(p_.row_miss_cycles);
    }
    cycles += static_cast<double>(n) / static_cast<double>(p_.bytes_per_cycle);
    done += n;
  }
  return clock_.cycles(cycles);
}

}  // namespace gfx
