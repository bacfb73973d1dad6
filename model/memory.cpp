#include "memory.h"

#include <algorithm>
#include <cstring>
#include <new>

namespace gfx {

namespace {

int log2_exact(uint64_t v) {
  if (v == 0 || (v & (v - 1)) != 0) return -1;
  return __builtin_ctzll(v);
}

}  // namespace

Memory::Memory(std::string name, const MemoryParams& p, uint32_t burst_bytes)
    : name_(std::move(name)), p_(p), burst_bytes_(burst_bytes), clock_(p.clock_mhz * 1e6),
      open_row_(static_cast<size_t>(p.banks), -1), row_shift_(log2_exact(static_cast<uint64_t>(p.row_bytes))),
      bank_bits_(log2_exact(static_cast<uint64_t>(p.banks))), burst_shift_(log2_exact(burst_bytes)) {}

uint64_t Memory::map_region(const std::string& region, uint64_t bytes) {
  // Regions are aligned to rows, so a region starts on a fresh row.
  const uint64_t align = static_cast<uint64_t>(p_.row_bytes * p_.banks);
  for (Region& r : regions_) {
    if (r.name != region) continue;
    if (bytes <= r.size) {
      std::memset(r.bytes.get(), 0, r.size);
      return r.base;
    }
    r.bytes.reset();
    r.size = 0;
    r.name += " (unmapped)";
    break;
  }
  std::unique_ptr<uint8_t, FreeBytes> mem(static_cast<uint8_t*>(std::calloc(bytes ? bytes : 1, 1)));
  if (!mem) throw std::bad_alloc();
  regions_.push_back(Region{region, next_base_, bytes, std::move(mem)});
  next_base_ = (next_base_ + bytes + align - 1) / align * align;
  return regions_.back().base;
}

uint8_t* Memory::data(uint64_t addr) {
  for (Region& r : regions_)
    if (addr >= r.base && addr < r.base + r.size) return r.bytes.get() + (addr - r.base);
  throw std::out_of_range(name_ + ": no memory mapped at this address");
}

uint64_t Memory::region_base(const std::string& region) const {
  for (const Region& r : regions_)
    if (r.name == region) return r.base;
  throw std::out_of_range(name_ + ": no region " + region);
}

sc_time Memory::transfer(const MemAccess& a, uint64_t offset, uint64_t bytes, bool write,
                         const std::vector<uint64_t>& interleaved) {
  (write ? stats_.bytes_written : stats_.bytes_read) += bytes;
  uint64_t misses = 0, bursts = 0;
  // Walk the (possibly strided) access segment by segment, burst by burst.
  uint64_t seg = offset / a.row_bytes, in_seg = offset % a.row_bytes;
  uint64_t left = bytes;
  while (left > 0) {
    uint64_t addr = a.addr + seg * a.pitch + in_seg;
    uint64_t seg_left = std::min<uint64_t>(a.row_bytes - in_seg, left);
    left -= seg_left;
    in_seg += seg_left;
    while (seg_left > 0) {
      const uint64_t burst_end =
          burst_shift_ >= 0 ? ((addr >> burst_shift_) + 1) << burst_shift_ : (addr / burst_bytes_ + 1) * burst_bytes_;
      const uint64_t n = std::min(seg_left, burst_end - addr);
      const auto [bank, row] = bank_row(addr);
      ++bursts;
      if (open_row_[bank] != row) {
        ++misses;
        open_row_[bank] = row;
      }
      for (uint64_t other : interleaved) open_row(other);
      addr += n;
      seg_left -= n;
    }
    if (in_seg == a.row_bytes) {
      ++seg;
      in_seg = 0;
    }
  }
  stats_.bursts += bursts;
  stats_.row_misses += misses;
  stats_.row_hits += bursts - misses;
  const double cycles = static_cast<double>(misses * static_cast<uint64_t>(p_.row_miss_cycles)) +
                        static_cast<double>(bytes) / static_cast<double>(p_.bytes_per_cycle);
  return clock_.cycles(cycles);
}

void Memory::open_row(uint64_t addr) {
  const auto [bank, row] = bank_row(addr);
  open_row_[bank] = row;
}

}  // namespace gfx
