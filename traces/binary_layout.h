// Byte layout of .gtrb records (FORMAT.md): the size each signature letter
// takes, shared by the binary reader and writer so that they cannot disagree.
// All numbers little-endian.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "call.h"

namespace gfx::trace::binary {

// Bytes of one argument of `letter`; for a list (F/I) the u8 count only,
// its values follow at 4 bytes each.
constexpr size_t bytes_of_letter(char letter) {
  switch (letter) {
    case 'z': case 'c': case 'C': case 'F': case 'I': return 1;
    case 's': case 'S': return 2;
    case 'd': case 'r': return 8;
    case 'M': return 64;
    case 'N': return 128;
    default: return 4;  // p k e b i u f
  }
}

// Bytes after the u16 call id up to (and including) a list's count byte.
struct Layout {
  size_t fixed_bytes = 0;
  char list_letter = 0;  // 'F', 'I' or 0
};

inline const Layout& layout_of(CallId id) {
  static const auto table = [] {
    std::array<Layout, kCallCount> t{};
    for (size_t k = 0; k < kCallCount; ++k) {
      for (char letter : call_info(static_cast<CallId>(k)).signature) {
        t[k].fixed_bytes += bytes_of_letter(letter);
        if (letter == 'F' || letter == 'I') t[k].list_letter = letter;
      }
    }
    return t;
  }();
  return table[static_cast<size_t>(id)];
}

// `data` record after the call id: u32 block id, u8 element type, u64 count.
inline constexpr size_t kDataHeaderBytes = 4 + 1 + 8;

template <typename T>
inline T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace gfx::trace::binary
