// A recorded graphics call: one GL 1.x call (or a trace-structure record such
// as `window`, `present`, `data`) with typed arguments.
//
// Fidelity note: arguments keep the exact type and bits the program passed
// (a float stays a float, NaN payloads included), so text and binary forms
// round-trip and a replay through a real GL means exactly the same calls.
// Client memory (vertex arrays, indices) is not a raw pointer but a reference
// to a `data` block of the same trace: @ID+OFFSET.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gfx::trace {

enum class CallId : uint16_t {
#define GFX_CALL(name, sig) name,
#include "calls.def"
#undef GFX_CALL
  Count
};
inline constexpr size_t kCallCount = static_cast<size_t>(CallId::Count);

// How an argument is typed, spelled in text and stored in binary.
enum class ArgKind : uint8_t {
  PrimMode,     // p: GLenum naming a primitive mode
  BlendFactor,  // k: GLenum naming a blend factor
  Enum,         // e: any other GLenum
  Bitfield,     // b
  Bool,         // z
  Byte,         // c GLbyte
  UByte,        // C GLubyte
  Short,        // s
  UShort,       // S
  Int,          // i GLint / GLsizei
  UInt,         // u
  Float,        // f
  Double,       // d
  DataRef,      // r
};

// Element types of a `data` block.
enum class ElemType : uint8_t { U8, I8, U16, I16, U32, I32, F32, F64 };
size_t elem_size(ElemType t);
std::string_view elem_name(ElemType t);             // "u8", "f32", ...
std::optional<ElemType> elem_from_name(std::string_view name);

// Reference into a data block: id 0 is the null pointer.
struct DataRef {
  uint32_t id = 0;
  uint32_t offset = 0;
  bool is_null() const { return id == 0; }
};

struct Arg {
  ArgKind kind = ArgKind::Int;
  union {
    int64_t i;     // Byte, Short, Int (sign-extended)
    uint64_t u;    // enums, bitfields, bools, unsigned kinds
    float f;       // Float (bits preserved, NaN payloads too)
    double d;      // Double
    DataRef ref;   // DataRef
  };
  Arg() : u(0) {}

  static Arg make_int(ArgKind k, int64_t v) { Arg a; a.kind = k; a.i = v; return a; }
  static Arg make_uint(ArgKind k, uint64_t v) { Arg a; a.kind = k; a.u = v; return a; }
  static Arg make_float(float v) { Arg a; a.kind = ArgKind::Float; a.f = v; return a; }
  static Arg make_double(double v) { Arg a; a.kind = ArgKind::Double; a.d = v; return a; }
  static Arg make_ref(DataRef r) { Arg a; a.kind = ArgKind::DataRef; a.ref = r; return a; }

  // Value converted as C would convert it (no GL normalisation).
  double as_double() const;
  float as_float() const { return static_cast<float>(as_double()); }
  int64_t as_int() const;
  uint32_t as_enum() const { return static_cast<uint32_t>(u); }

  // Bitwise equality (NaN == NaN with the same payload).
  bool operator==(const Arg& o) const;
};

// The most arguments any call has: glMultMatrixd's 16, glTexImage2D's 9.
inline constexpr size_t kMaxArgs = 16;

struct Call {
  CallId id = CallId::glFlush;
  uint8_t argc = 0;
  Arg args[kMaxArgs];
  // `data` blocks: the block's id, element type and raw little-endian bytes.
  // `unmodelled`: a recorded call gfxsim does not model; `data` holds its name.
  uint32_t data_id = 0;
  ElemType data_type = ElemType::U8;
  std::vector<uint8_t> data;
  // Where the call came from: text line (1-based) or binary byte offset.
  uint64_t source_pos = 0;

  const Arg& operator[](size_t i) const { return args[i]; }
  void push(const Arg& a) { args[argc++] = a; }
  size_t data_count() const { return data.size() / elem_size(data_type); }
  bool operator==(const Call& o) const;  // ignores source_pos
};

// Static description of one call.
struct CallInfo {
  std::string_view name;
  std::string_view signature;  // letters as in calls.def
  CallId id;
};
const CallInfo& call_info(CallId id);
std::optional<CallId> call_from_name(std::string_view name);

ArgKind kind_of_letter(char letter);

// Number of values the list argument (F/I) of `id` takes for parameter name
// `pname`, or nullopt when `pname` is not valid for that call.
std::optional<size_t> list_length(CallId id, uint32_t pname);

// Builds a call from plain numbers, each typed by the call's signature: enums
// and bitfields take their value, lists (F/I/M/N) the remaining values, a
// data reference (r) the block id with offset 0 (0 is null; set args[k].ref
// for an offset). Throws std::invalid_argument when the count does not fit.
Call make_call(CallId id, std::initializer_list<double> values = {});
Call make_call(CallId id, const double* values, size_t count);
// A `data` block holding a copy of `bytes` (size must be a multiple of the
// element size).
Call make_data(uint32_t id, ElemType type, const void* bytes, size_t nbytes);

// GL enum and bitfield names.
std::optional<uint32_t> enum_from_name(std::string_view name);
// The name the writer prints for `value` in an argument of `kind`
// (PrimMode, BlendFactor or Enum); empty when it has none.
std::string_view enum_name(uint32_t value, ArgKind kind = ArgKind::Enum);
std::optional<uint32_t> bit_from_name(std::string_view name);
// "GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT"; unnamed bits as one hex term; 0 as "0".
std::string bitfield_to_string(uint32_t bits);

}  // namespace gfx::trace
