// "Did you mean" suggestions for unknown call, enum and bitfield names. Runs
// only on the error path, so a plain edit-distance scan of the tables is fine.
#include <algorithm>
#include <string_view>
#include <vector>

#include "trace_readers.h"

namespace gfx::trace {
namespace {

constexpr std::string_view kCallNames[] = {
#define GFX_CALL(name, sig) #name,
#include "calls.def"
#undef GFX_CALL
};
constexpr std::string_view kEnumNames[] = {
#define GFX_ENUM(name, value) #name,
#include "gl_enums.def"
#undef GFX_ENUM
};
constexpr std::string_view kBitNames[] = {
#define GFX_BIT(name, value) #name,
#include "gl_bits.def"
#undef GFX_BIT
};

// Case-insensitive Levenshtein distance, so that glvertex3f finds glVertex3f.
size_t edit_distance(std::string_view a, std::string_view b) {
  const auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c + 32) : c; };
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      const size_t subst = diag + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({up + 1, row[j - 1] + 1, subst});
      diag = up;
    }
  }
  return row[b.size()];
}

template <size_t N>
std::string_view nearest_in(std::string_view word, const std::string_view (&names)[N]) {
  // Beyond a third of the word, a "suggestion" is noise.
  const size_t limit = std::max<size_t>(1, word.size() / 3);
  std::string_view best;
  size_t best_d = limit + 1;
  for (const auto& n : names) {
    if (n.size() > word.size() + limit || word.size() > n.size() + limit) continue;
    const size_t d = edit_distance(word, n);
    if (d < best_d) {
      best_d = d;
      best = n;
    }
  }
  return best;
}

}  // namespace

std::string_view nearest_name(std::string_view word, NameKind kind) {
  if (word.size() > 64) return {};
  switch (kind) {
    case NameKind::Call: return nearest_in(word, kCallNames);
    case NameKind::Enum: return nearest_in(word, kEnumNames);
    case NameKind::Bit: return nearest_in(word, kBitNames);
  }
  return {};
}

}  // namespace gfx::trace
