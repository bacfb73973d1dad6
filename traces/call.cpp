#include "call.h"

#include <array>
#include <stdexcept>
#include <cmath>
#include <fmt/format.h>
#include <string>
#include <unordered_map>

namespace gfx::trace {
namespace {

constexpr std::array<CallInfo, kCallCount> kCalls = {{
#define GFX_CALL(name, sig) {#name, sig, CallId::name},
#include "calls.def"
#undef GFX_CALL
}};

struct NamedValue {
  std::string_view name;
  uint32_t value;
};

constexpr NamedValue kEnums[] = {
#define GFX_ENUM(name, value) {#name, value},
#include "gl_enums.def"
#undef GFX_ENUM
};

constexpr NamedValue kBits[] = {
#define GFX_BIT(name, value) {#name, value},
#include "gl_bits.def"
#undef GFX_BIT
};

constexpr std::string_view kPrimNames[] = {
    "GL_POINTS",    "GL_LINES",          "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
    "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"};

const std::unordered_map<std::string_view, CallId>& call_names() {
  static const auto m = [] {
    std::unordered_map<std::string_view, CallId> r;
    for (const auto& c : kCalls) r.emplace(c.name, c.id);
    return r;
  }();
  return m;
}

const std::unordered_map<std::string_view, uint32_t>& enum_names() {
  static const auto m = [] {
    std::unordered_map<std::string_view, uint32_t> r;
    for (const auto& e : kEnums) r.emplace(e.name, e.value);
    return r;
  }();
  return m;
}

const std::unordered_map<uint32_t, std::string_view>& enum_values() {
  static const auto m = [] {
    std::unordered_map<uint32_t, std::string_view> r;
    for (const auto& e : kEnums) r.emplace(e.value, e.name);  // first name wins
    return r;
  }();
  return m;
}

}  // namespace

size_t elem_size(ElemType t) {
  switch (t) {
    case ElemType::U8: case ElemType::I8: return 1;
    case ElemType::U16: case ElemType::I16: return 2;
    case ElemType::U32: case ElemType::I32: case ElemType::F32: return 4;
    case ElemType::F64: return 8;
  }
  return 1;
}

std::string_view elem_name(ElemType t) {
  static constexpr std::string_view names[] = {"u8", "i8", "u16", "i16", "u32", "i32", "f32", "f64"};
  return names[static_cast<size_t>(t)];
}

std::optional<ElemType> elem_from_name(std::string_view name) {
  for (uint8_t i = 0; i <= static_cast<uint8_t>(ElemType::F64); ++i)
    if (elem_name(static_cast<ElemType>(i)) == name) return static_cast<ElemType>(i);
  return std::nullopt;
}

double Arg::as_double() const {
  switch (kind) {
    case ArgKind::Float: return f;
    case ArgKind::Double: return d;
    case ArgKind::Byte: case ArgKind::Short: case ArgKind::Int: return static_cast<double>(i);
    default: return static_cast<double>(u);
  }
}

int64_t Arg::as_int() const {
  switch (kind) {
    case ArgKind::Float: return std::isfinite(f) ? static_cast<int64_t>(f) : 0;
    case ArgKind::Double: return std::isfinite(d) ? static_cast<int64_t>(d) : 0;
    case ArgKind::Byte: case ArgKind::Short: case ArgKind::Int: return i;
    default: return static_cast<int64_t>(u);
  }
}

bool Arg::operator==(const Arg& o) const {
  if (kind != o.kind) return false;
  if (kind == ArgKind::Float) return std::memcmp(&f, &o.f, sizeof f) == 0;
  if (kind == ArgKind::DataRef) return ref.id == o.ref.id && ref.offset == o.ref.offset;
  return u == o.u;
}

bool Call::operator==(const Call& o) const {
  if (id != o.id || argc != o.argc) return false;
  for (size_t k = 0; k < argc; ++k)
    if (!(args[k] == o.args[k])) return false;
  if (id == CallId::data)
    return data_id == o.data_id && data_type == o.data_type && data == o.data;
  return true;
}

const CallInfo& call_info(CallId id) { return kCalls[static_cast<size_t>(id)]; }

std::optional<CallId> call_from_name(std::string_view name) {
  const auto& m = call_names();
  auto it = m.find(name);
  if (it == m.end()) return std::nullopt;
  return it->second;
}

ArgKind kind_of_letter(char letter) {
  switch (letter) {
    case 'p': return ArgKind::PrimMode;
    case 'k': return ArgKind::BlendFactor;
    case 'e': return ArgKind::Enum;
    case 'b': return ArgKind::Bitfield;
    case 'z': return ArgKind::Bool;
    case 'c': return ArgKind::Byte;
    case 'C': return ArgKind::UByte;
    case 's': return ArgKind::Short;
    case 'S': return ArgKind::UShort;
    case 'i': case 'I': return ArgKind::Int;
    case 'u': return ArgKind::UInt;
    case 'f': case 'F': case 'M': return ArgKind::Float;
    case 'd': case 'N': return ArgKind::Double;
    case 'r': return ArgKind::DataRef;
  }
  return ArgKind::Int;
}

std::optional<size_t> list_length(CallId id, uint32_t pname) {
  const std::string_view name = call_info(id).name;
  const auto is = [&](std::string_view prefix) { return name.substr(0, prefix.size()) == prefix; };
  // By value, so that an alias listed first in gl_enums.def cannot hide a name.
  const auto one_of = [&](std::initializer_list<std::string_view> names) {
    for (auto n : names)
      if (enum_from_name(n) == pname) return true;
    return false;
  };
  if (is("glLight") && !is("glLightModel")) {
    if (one_of({"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION"})) return 4;
    if (one_of({"GL_SPOT_DIRECTION"})) return 3;
    if (one_of({"GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION",
                "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"})) return 1;
    return std::nullopt;
  }
  if (is("glLightModel")) {
    if (one_of({"GL_LIGHT_MODEL_AMBIENT"})) return 4;
    if (one_of({"GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE",
                "GL_LIGHT_MODEL_COLOR_CONTROL"})) return 1;
    return std::nullopt;
  }
  if (is("glMaterial")) {
    if (one_of({"GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION",
                "GL_AMBIENT_AND_DIFFUSE"})) return 4;
    if (one_of({"GL_SHININESS"})) return 1;
    if (one_of({"GL_COLOR_INDEXES"})) return 3;
    return std::nullopt;
  }
  if (is("glTexEnv")) {
    if (one_of({"GL_TEXTURE_ENV_COLOR"})) return 4;
    if (one_of({"GL_TEXTURE_ENV_MODE", "GL_COMBINE_RGB", "GL_COMBINE_ALPHA", "GL_SOURCE0_RGB", "GL_SOURCE1_RGB",
                "GL_SOURCE2_RGB", "GL_SOURCE0_ALPHA", "GL_SOURCE1_ALPHA", "GL_SOURCE2_ALPHA", "GL_OPERAND0_RGB",
                "GL_OPERAND1_RGB", "GL_OPERAND2_RGB", "GL_OPERAND0_ALPHA", "GL_OPERAND1_ALPHA",
                "GL_OPERAND2_ALPHA", "GL_RGB_SCALE", "GL_ALPHA_SCALE", "GL_TEXTURE_LOD_BIAS",
                "GL_COORD_REPLACE"}))
      return 1;
    return std::nullopt;
  }
  if (is("glFog")) {
    if (one_of({"GL_FOG_COLOR"})) return 4;
    if (one_of({"GL_FOG_MODE", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_INDEX",
                "GL_FOG_COORDINATE_SOURCE"}))
      return 1;
    return std::nullopt;
  }
  if (is("glTexParameter")) {
    if (one_of({"GL_TEXTURE_BORDER_COLOR"})) return 4;
    if (one_of({"GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S", "GL_TEXTURE_WRAP_T",
                "GL_TEXTURE_WRAP_R", "GL_TEXTURE_PRIORITY", "GL_TEXTURE_MIN_LOD", "GL_TEXTURE_MAX_LOD",
                "GL_TEXTURE_BASE_LEVEL", "GL_TEXTURE_MAX_LEVEL", "GL_TEXTURE_LOD_BIAS", "GL_GENERATE_MIPMAP",
                "GL_TEXTURE_MAX_ANISOTROPY_EXT", "GL_DEPTH_TEXTURE_MODE", "GL_TEXTURE_COMPARE_MODE",
                "GL_TEXTURE_COMPARE_FUNC"}))
      return 1;
    return std::nullopt;
  }
  if (is("glTexGen")) {
    if (one_of({"GL_OBJECT_PLANE", "GL_EYE_PLANE"})) return 4;
    if (one_of({"GL_TEXTURE_GEN_MODE"})) return 1;
    return std::nullopt;
  }
  if (is("glPointParameter")) {
    if (one_of({"GL_POINT_DISTANCE_ATTENUATION"})) return 3;
    if (one_of({"GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_FADE_THRESHOLD_SIZE",
                "GL_POINT_SPRITE_COORD_ORIGIN"}))
      return 1;
    return std::nullopt;
  }
  return std::nullopt;
}

Call make_call(CallId id, std::initializer_list<double> values) {
  return make_call(id, values.begin(), values.size());
}

Call make_call(CallId id, const double* values, size_t count) {
  Call c;
  c.id = id;
  const std::string_view sig = call_info(id).signature;
  size_t next = 0;
  const auto take = [&]() {
    if (next >= count)
      throw std::invalid_argument(fmt::format("{}: too few values ({})", call_info(id).name, count));
    return values[next++];
  };
  const auto push_value = [&](ArgKind kind, double v) {
    switch (kind) {
      case ArgKind::Float: c.push(Arg::make_float(static_cast<float>(v))); break;
      case ArgKind::Double: c.push(Arg::make_double(v)); break;
      case ArgKind::Byte: case ArgKind::Short: case ArgKind::Int:
        c.push(Arg::make_int(kind, static_cast<int64_t>(v))); break;
      case ArgKind::DataRef: c.push(Arg::make_ref({static_cast<uint32_t>(v), 0})); break;
      default: c.push(Arg::make_uint(kind, static_cast<uint64_t>(v))); break;
    }
  };
  for (char letter : sig) {
    const ArgKind kind = kind_of_letter(letter);
    if (letter == 'F' || letter == 'I') {
      const uint32_t pname = c.args[c.argc - 1].as_enum();
      const auto n = list_length(id, pname);
      if (!n) throw std::invalid_argument(fmt::format("{}: no list length for pname 0x{:X}", call_info(id).name, pname));
      for (size_t k = 0; k < *n; ++k) push_value(kind, take());
    } else if (letter == 'M' || letter == 'N') {
      for (size_t k = 0; k < 16; ++k) push_value(kind, take());
    } else {
      push_value(kind, take());
    }
  }
  if (next != count)
    throw std::invalid_argument(fmt::format("{}: too many values ({})", call_info(id).name, count));
  return c;
}

Call make_data(uint32_t id, ElemType type, const void* bytes, size_t nbytes) {
  if (nbytes % elem_size(type) != 0)
    throw std::invalid_argument("make_data: size is not a multiple of the element size");
  Call c;
  c.id = CallId::data;
  c.data_id = id;
  c.data_type = type;
  const auto* p = static_cast<const uint8_t*>(bytes);
  c.data.assign(p, p + nbytes);
  return c;
}

std::optional<uint32_t> enum_from_name(std::string_view name) {
  const auto& m = enum_names();
  auto it = m.find(name);
  if (it == m.end()) return std::nullopt;
  return it->second;
}

std::string_view enum_name(uint32_t value, ArgKind kind) {
  if (kind == ArgKind::PrimMode && value < std::size(kPrimNames)) return kPrimNames[value];
  if (kind == ArgKind::BlendFactor && value <= 1) return value == 0 ? "GL_ZERO" : "GL_ONE";
  const auto& m = enum_values();
  auto it = m.find(value);
  return it == m.end() ? std::string_view{} : it->second;
}

std::optional<uint32_t> bit_from_name(std::string_view name) {
  for (const auto& b : kBits)
    if (b.name == name) return b.value;
  return std::nullopt;
}

std::string bitfield_to_string(uint32_t bits) {
  if (bits == 0) return "0";
  std::string out;
  uint32_t left = bits;
  for (const auto& b : kBits) {
    if ((left & b.value) == b.value && b.value != 0) {
      if (!out.empty()) out += '|';
      out += b.name;
      left &= ~b.value;
    }
  }
  if (left != 0) {
    if (!out.empty()) out += '|';
    out += fmt::format("0x{:X}", left);
  }
  return out;
}

}  // namespace gfx::trace
