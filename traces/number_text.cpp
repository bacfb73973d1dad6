#include "number_text.h"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>

namespace gfx::trace::text {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// Strips one leading sign; returns true for '-'.
bool take_sign(std::string_view& s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    const bool neg = s[0] == '-';
    s.remove_prefix(1);
    return neg;
  }
  return false;
}

bool take_hex_prefix(std::string_view& s) {
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    s.remove_prefix(2);
    return true;
  }
  return false;
}

// True if the out-of-range decimal `s` (no sign) is too large rather than too small.
bool too_large(std::string_view s) {
  long double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (r.ec == std::errc{}) return std::fabs(v) >= 1;
  const auto e = s.find_first_of("eE");
  return e == std::string_view::npos || e + 1 >= s.size() || s[e + 1] != '-';
}

template <typename T>
struct FloatTraits;
template <>
struct FloatTraits<float> {
  using Bits = uint32_t;
  static constexpr Bits kQuietNan = 0x7FC00000u;
  static constexpr Bits kSign = 0x80000000u;
  static constexpr Bits kExponent = 0x7F800000u;
  static constexpr int kHexDigits = 8;
};
template <>
struct FloatTraits<double> {
  using Bits = uint64_t;
  static constexpr Bits kQuietNan = 0x7FF8000000000000ull;
  static constexpr Bits kSign = 0x8000000000000000ull;
  static constexpr Bits kExponent = 0x7FF0000000000000ull;
  static constexpr int kHexDigits = 16;
};

template <typename T>
bool is_nan_bits(typename FloatTraits<T>::Bits b) {
  using F = FloatTraits<T>;
  return (b & F::kExponent) == F::kExponent && (b & ~(F::kExponent | F::kSign)) != 0;
}

template <typename T>
bool parse_nan_bits(std::string_view hex, std::string_view tok, std::string_view type, T& out,
                    std::string& error) {
  using Bits = typename FloatTraits<T>::Bits;
  uint64_t bits = 0;
  const auto r = std::from_chars(hex.data(), hex.data() + hex.size(), bits, 16);
  if (hex.empty() || r.ec != std::errc{} || r.ptr != hex.data() + hex.size() ||
      bits > std::numeric_limits<Bits>::max()) {
    error = fmt::format("expected nan:0xBITS with at most {} hex digits for {}, got {}",
                        FloatTraits<T>::kHexDigits, type, quote(tok));
    return false;
  }
  if (!is_nan_bits<T>(static_cast<Bits>(bits))) {
    error = fmt::format("{} is not a NaN bit pattern of {}", quote(tok), type);
    return false;
  }
  out = std::bit_cast<T>(static_cast<Bits>(bits));
  return true;
}

template <typename T>
bool parse_real(std::string_view tok, std::string_view type, T& out, std::string& error) {
  using F = FloatTraits<T>;
  const auto bad = [&] {
    error = fmt::format("expected a {} (a decimal number, inf, nan or nan:0xBITS), got {}", type,
                        quote(tok));
    return false;
  };
  std::string_view s = tok;
  const bool signed_ = !s.empty() && (s[0] == '+' || s[0] == '-');
  const bool neg = take_sign(s);
  if (s.empty()) return bad();
  if (is_alpha(s[0])) {
    if (s == "inf") {
      out = neg ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
      return true;
    }
    if (s == "nan") {
      out = std::bit_cast<T>(neg ? F::kQuietNan | F::kSign : F::kQuietNan);
      return true;
    }
    if (s.substr(0, 6) == "nan:0x" && !signed_)
      return parse_nan_bits<T>(s.substr(6), tok, type, out, error);
    return bad();
  }
  if (!is_digit(s[0]) && s[0] != '.') return bad();
  T v{};
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range && r.ptr == s.data() + s.size()) {
    if (too_large(s))
      error = fmt::format("value {} does not fit in {}", tok, type);
    else
      error = fmt::format("value {} is too small for {} (it would round to 0)", tok, type);
    return false;
  }
  if (r.ec != std::errc{} || r.ptr != s.data() + s.size()) return bad();
  out = neg ? -v : v;
  return true;
}

template <typename T>
void append_real(std::string& out, T v) {
  using F = FloatTraits<T>;
  char buf[48];
  if (std::isnan(v)) {
    const auto bits = std::bit_cast<typename F::Bits>(v);
    if (bits == F::kQuietNan) {
      out += "nan";
    } else if (bits == (F::kQuietNan | F::kSign)) {
      out += "-nan";
    } else {
      const auto end = fmt::format_to(buf, "nan:0x{:0{}X}", bits, F::kHexDigits);
      out.append(buf, end);
    }
    return;
  }
  const auto end = fmt::format_to(buf, "{}", v);
  out.append(buf, end);
}

}  // namespace

bool parse_integer(std::string_view tok, int64_t lo, int64_t hi, std::string_view type,
                   int64_t& out, std::string& error) {
  std::string_view s = tok;
  const bool neg = take_sign(s);
  const int base = take_hex_prefix(s) ? 16 : 10;
  uint64_t mag = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), mag, base);
  const bool whole = !s.empty() && r.ptr == s.data() + s.size();
  if (!whole || (r.ec != std::errc{} && r.ec != std::errc::result_out_of_range)) {
    error = fmt::format("expected a {} (a decimal or 0x hex integer), got {}", type, quote(tok));
    return false;
  }
  const uint64_t kMaxMag = uint64_t{1} << 63;
  bool fits = r.ec == std::errc{} && (neg ? mag <= kMaxMag : mag < kMaxMag);
  int64_t v = 0;
  if (fits) {
    v = neg ? static_cast<int64_t>(0 - mag) : static_cast<int64_t>(mag);
    fits = v >= lo && v <= hi;
  }
  if (!fits) {
    error = fmt::format("value {} does not fit in {}", tok, type);  // tok is all digits here
    return false;
  }
  out = v;
  return true;
}

bool parse_float(std::string_view tok, std::string_view type, float& out, std::string& error) {
  return parse_real<float>(tok, type, out, error);
}

bool parse_double(std::string_view tok, std::string_view type, double& out, std::string& error) {
  return parse_real<double>(tok, type, out, error);
}

bool looks_numeric(std::string_view tok) {
  take_sign(tok);
  if (tok.empty()) return false;
  return is_digit(tok[0]) || tok[0] == '.' || tok.substr(0, 3) == "inf" ||
         tok.substr(0, 3) == "nan";
}

void append_float(std::string& out, float v) { append_real<float>(out, v); }
void append_double(std::string& out, double v) { append_real<double>(out, v); }

void append_int(std::string& out, int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_uint(std::string& out, uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_hex(std::string& out, uint64_t v) {
  char buf[24];
  const auto end = fmt::format_to(buf, "0x{:X}", v);
  out.append(buf, end);
}

std::string quote(std::string_view tok) {
  constexpr size_t kShown = 40;
  std::string q = "'";
  for (size_t k = 0; k < tok.size() && k < kShown; ++k) {
    const auto c = static_cast<unsigned char>(tok[k]);
    if (c >= 0x20 && c < 0x7F && c != '\\' && c != '\'')
      q += static_cast<char>(c);
    else
      q += fmt::format("\\x{:02X}", c);
  }
  if (tok.size() > kShown) q += "...";
  q += "'";
  return q;
}

}  // namespace gfx::trace::text
