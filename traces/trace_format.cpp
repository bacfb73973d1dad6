#include "trace_format.h"

#include <fmt/format.h>

#include <limits>

namespace gfx::trace {

bool valid_unmodelled_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxUnmodelledName) return false;
  for (char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x21 || c > 0x7E || c == '#') return false;
  }
  return true;
}

std::string_view type_name_of_letter(char letter) {
  switch (letter) {
    case 'p': case 'k': case 'e': return "GLenum";
    case 'b': return "GLbitfield";
    case 'z': return "GLboolean";
    case 'c': return "GLbyte";
    case 'C': return "GLubyte";
    case 's': return "GLshort";
    case 'S': return "GLushort";
    case 'i': case 'I': return "GLint";
    case 'u': return "GLuint";
    case 'f': case 'F': case 'M': return "GLfloat";
    case 'd': case 'N': return "GLdouble";
    case 'r': return "pointer";
  }
  return "?";
}

std::optional<size_t> expected_argc(const Call& call) {
  size_t n = 0;
  for (char letter : call_info(call.id).signature) {
    if (letter == 'F' || letter == 'I') {
      if (n == 0 || call.argc < n) return std::nullopt;
      const auto len = list_length(call.id, call.args[n - 1].as_enum());
      if (!len) return std::nullopt;
      n += *len;
    } else if (letter == 'M' || letter == 'N') {
      n += 16;
    } else {
      ++n;
    }
  }
  return n;
}

namespace {

struct Range {
  int64_t lo, hi;
};

std::optional<Range> range_of_letter(char letter) {
  switch (letter) {
    case 'p': case 'k': case 'e': case 'b': case 'u':
      return Range{0, std::numeric_limits<uint32_t>::max()};
    case 'z': case 'C': return Range{0, 255};
    case 'c': return Range{-128, 127};
    case 's': return Range{-32768, 32767};
    case 'S': return Range{0, 65535};
    case 'i': case 'I':
      return Range{std::numeric_limits<int32_t>::min(), std::numeric_limits<int32_t>::max()};
  }
  return std::nullopt;  // floats and pointers: every bit pattern is valid
}

bool is_signed_kind(ArgKind k) {
  return k == ArgKind::Byte || k == ArgKind::Short || k == ArgKind::Int;
}

std::optional<std::string> problem_with_arg(const Call& call, size_t index, char letter) {
  const Arg& a = call.args[index];
  const std::string_view name = call_info(call.id).name;
  if (a.kind != kind_of_letter(letter))
    return fmt::format("{} argument {} has the wrong kind", name, index + 1);
  if (letter == 'r') {
    if (a.ref.id == 0 && a.ref.offset != 0)
      return fmt::format("{} argument {}: a null pointer cannot carry an offset ({})", name,
                         index + 1, a.ref.offset);
    return std::nullopt;
  }
  const auto range = range_of_letter(letter);
  if (!range) return std::nullopt;
  const bool fits = is_signed_kind(a.kind)
                        ? a.i >= range->lo && a.i <= range->hi
                        : a.u <= static_cast<uint64_t>(range->hi);
  if (!fits)
    return fmt::format("{} argument {}: value {} does not fit in {}", name, index + 1,
                       is_signed_kind(a.kind) ? fmt::to_string(a.i) : fmt::to_string(a.u),
                       type_name_of_letter(letter));
  return std::nullopt;
}

std::optional<std::string> problem_with_data(const Call& call) {
  if (call.data_id == 0) return std::string("data block id 0 (ids are 1..4294967295)");
  if (static_cast<uint8_t>(call.data_type) > static_cast<uint8_t>(ElemType::F64))
    return std::string("data block with an unknown element type");
  if (call.data.size() % elem_size(call.data_type) != 0)
    return fmt::format("data {}: {} bytes is not a whole number of {} values", call.data_id,
                       call.data.size(), elem_name(call.data_type));
  if (call.data.size() > kMaxDataBlockBytes)
    return fmt::format("data {}: {} bytes exceeds the 1 GiB block limit", call.data_id,
                       call.data.size());
  return std::nullopt;
}

}  // namespace

std::optional<std::string> problem_with(const Call& call) {
  if (static_cast<size_t>(call.id) >= kCallCount) return std::string("unknown call id");
  if (call.id == CallId::data) return problem_with_data(call);
  if (call.id == CallId::unmodelled) {
    const std::string_view n(reinterpret_cast<const char*>(call.data.data()), call.data.size());
    if (!valid_unmodelled_name(n))
      return std::string("unmodelled call name must be 1..255 printable ASCII bytes without '#'");
    return std::nullopt;
  }
  const std::string_view name = call_info(call.id).name;
  const auto want = expected_argc(call);
  if (!want) return fmt::format("{}: the pname has no list length for this call", name);
  if (call.argc != *want)
    return fmt::format("{} takes {} arguments, has {}", name, *want, call.argc);
  size_t index = 0;
  for (char letter : call_info(call.id).signature) {
    size_t n = 1;
    if (letter == 'M' || letter == 'N') n = 16;
    if (letter == 'F' || letter == 'I') n = *want - index;  // a list is always last
    for (size_t k = 0; k < n; ++k, ++index)
      if (auto p = problem_with_arg(call, index, letter)) return p;
  }
  if (call.id == CallId::window) {
    for (size_t k = 0; k < 2; ++k)
      if (call.args[k].i < 1 || call.args[k].i > kMaxWindowSize)
        return fmt::format("window size must be 1..{} pixels a side, got {}", kMaxWindowSize,
                           call.args[k].i);
  }
  return std::nullopt;
}

}  // namespace gfx::trace
