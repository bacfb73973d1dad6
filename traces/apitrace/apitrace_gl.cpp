#include "apitrace_gl.h"

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <cstring>

namespace gfx::trace::apitrace {
namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

struct MakeCurrentRule {
  std::string_view name;
  int8_t drawable, context;
};
constexpr MakeCurrentRule kMakeCurrent[] = {
    {"glXMakeCurrent", 1, 2},        {"glXMakeContextCurrent", 1, 3}, {"glXMakeCurrentReadSGI", 1, 3},
    {"eglMakeCurrent", 1, 3},        {"wglMakeCurrent", 0, 1},        {"wglMakeContextCurrentARB", 0, 2},
    {"wglMakeContextCurrentEXT", 0, 2}, {"CGLSetCurrentContext", -1, 0},
};

constexpr std::string_view kSwap[] = {
    "glXSwapBuffers", "glXSwapBuffersMscOML", "eglSwapBuffers", "eglSwapBuffersWithDamageEXT",
    "eglSwapBuffersWithDamageKHR", "wglSwapBuffers", "wglSwapLayerBuffers", "CGLFlushDrawable",
};

// Names that only ask, name objects, mark, or set up contexts and visuals: none
// can change a pixel. (glGenLists is in calls.def and so modelled first.)
constexpr std::string_view kDropPrefixes[] = {
    "glGet", "glIs", "glGen", "glAreTexturesResident", "glCheckFramebufferStatus", "glDebugMessage",
    "glObjectLabel", "glObjectPtrLabel", "glPushDebugGroup", "glPopDebugGroup", "glPushGroupMarker",
    "glPopGroupMarker", "glInsertEventMarker", "glStringMarker", "glFrameTerminator",
    "glXGet", "glXQuery", "glXChoose", "glXCreate", "glXDestroy", "glXIsDirect", "glXWait",
    "glXSwapInterval", "glXFreeContext", "glXImportContext", "glXSelectEvent",
    "eglGet", "eglQuery", "eglChoose", "eglCreate", "eglDestroy", "eglInitialize", "eglTerminate",
    "eglBindAPI", "eglSwapInterval", "eglWait", "eglReleaseThread", "eglSurfaceAttrib",
    "wglGet", "wglChoose", "wglCreate", "wglDelete", "wglDescribe", "wglSetPixelFormat", "wglSwapInterval",
    "wglShareLists", "CGLChoose", "CGLCreate", "CGLDestroy", "CGLDescribe", "CGLGet", "CGLQuery",
    "CGLRelease", "CGLRetain",
};
// Calls that make drawing use shaders (GL 2.0 and later, or the ARB
// program extensions): a program that makes one cannot be replayed by a
// fixed-function model. Creating and compiling a shader changes nothing
// (programs probe for support that way and fall back), so only binding one
// for drawing, or feeding generic vertex attributes, counts.
constexpr std::string_view kShaderUse[] = {
    "glUseProgram", "glUseProgramObjectARB", "glBindProgramARB", "glBindProgramNV",
    "glVertexAttribPointer", "glVertexAttribPointerARB", "glEnableVertexAttribArray",
    "glEnableVertexAttribArrayARB", "glUseProgramStages", "glBindProgramPipeline",
};
// Shader set-up that cannot change the image by itself.
constexpr std::string_view kShaderSetupPrefixes[] = {
    "glCreateShader", "glShaderSource", "glCompileShader", "glCreateProgram", "glAttachShader",
    "glAttachObjectARB", "glLinkProgram", "glDetachShader", "glDeleteShader", "glDeleteProgram",
    "glDeleteObjectARB", "glBindAttribLocation", "glValidateProgram", "glProgramString", "glProgramParameter",
    "glProgramEnvParameter", "glProgramLocalParameter", "glDeletePrograms", "glUniform",
};

// Calls of calls.def whose last recorded argument is an output buffer the
// call writes (apitrace records its address): the trace keeps no argument.
constexpr CallId kOutputPointer[] = {CallId::glReadPixels, CallId::glSelectBuffer, CallId::glFeedbackBuffer};

// Element types of client memory that no GL type argument names.
struct RefType {
  CallId id;
  uint8_t arg;  // index of the pointer in the call's arguments
  ElemType type;
};
constexpr RefType kRefTypes[] = {
    {CallId::glDeleteTextures, 1, ElemType::U32}, {CallId::glDeleteBuffers, 1, ElemType::U32},
    {CallId::glDeleteQueries, 1, ElemType::U32},  {CallId::glPrioritizeTextures, 1, ElemType::U32},
    {CallId::glPrioritizeTextures, 2, ElemType::F32}, {CallId::glMap1f, 5, ElemType::F32},
    {CallId::glMap1d, 5, ElemType::F64},          {CallId::glMap2f, 9, ElemType::F32},
    {CallId::glMap2d, 9, ElemType::F64},          {CallId::glPixelMapfv, 2, ElemType::F32},
    {CallId::glPixelMapuiv, 2, ElemType::U32},    {CallId::glPixelMapusv, 2, ElemType::U16},
    {CallId::glMultiDrawArrays, 1, ElemType::I32}, {CallId::glMultiDrawArrays, 2, ElemType::I32},
};

// Extension names promoted to core with the same meaning are read as the
// core call (glActiveTextureARB is glActiveTexture). glPolygonOffsetEXT is not
// among them: its bias is scaled differently.
constexpr std::string_view kSuffixes[] = {"ARB", "EXT", "MESA", "SGIS"};
struct Alias {
  std::string_view name;
  CallId id;
};
// A double list read as floats: GL stores texture-generation planes as floats.
constexpr Alias kAliases[] = {{"glTexGendv", CallId::glTexGenfv}};

std::optional<CallId> gl_call_of(std::string_view name) {
  if (auto id = call_from_name(name)) return id;
  for (const Alias& a : kAliases)
    if (a.name == name) return a.id;
  if (name == "glPolygonOffsetEXT") return std::nullopt;
  for (std::string_view suffix : kSuffixes)
    if (name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix)
      return call_from_name(name.substr(0, name.size() - suffix.size()));
  return std::nullopt;
}

ElemType ref_type(CallId id, size_t arg, ElemType fallback) {
  for (const RefType& r : kRefTypes)
    if (r.id == id && r.arg == arg) return r.type;
  return fallback;
}

// GL data-type enums -> element type of a data block.
std::optional<ElemType> elem_of_gl_type(uint64_t gl_type) {
  switch (gl_type) {
    case 0x1400: return ElemType::I8;   // GL_BYTE
    case 0x1401: return ElemType::U8;   // GL_UNSIGNED_BYTE
    case 0x1402: return ElemType::I16;  // GL_SHORT
    case 0x1403: return ElemType::U16;  // GL_UNSIGNED_SHORT
    case 0x1404: return ElemType::I32;  // GL_INT
    case 0x1405: return ElemType::U32;  // GL_UNSIGNED_INT
    case 0x1406: return ElemType::F32;  // GL_FLOAT
    case 0x140A: return ElemType::F64;  // GL_DOUBLE
  }
  return std::nullopt;
}

bool is_number(const Value& v) {
  switch (v.type) {
    case VType::False: case VType::True: case VType::SInt: case VType::UInt: case VType::Float:
    case VType::Double: case VType::Enum: case VType::Bitmask:
      return true;
    default:
      return false;
  }
}

int64_t to_int(const Value& v) {
  switch (v.type) {
    case VType::True: return 1;
    case VType::SInt: case VType::Enum: return v.i;
    case VType::UInt: case VType::Bitmask: return static_cast<int64_t>(v.u);
    case VType::Float: return std::isfinite(v.f) ? static_cast<int64_t>(v.f) : 0;
    case VType::Double:
      return std::isfinite(v.d) && std::fabs(v.d) < 9.2e18 ? static_cast<int64_t>(v.d) : 0;
    default: return 0;
  }
}

double to_double(const Value& v) {
  switch (v.type) {
    case VType::Float: return v.f;
    case VType::Double: return v.d;
    case VType::UInt: case VType::Bitmask: return static_cast<double>(v.u);
    default: return static_cast<double>(to_int(v));
  }
}

Arg to_arg(ArgKind kind, const Value& v) {
  switch (kind) {
    case ArgKind::Float:
      return Arg::make_float(v.type == VType::Float ? v.f : static_cast<float>(to_double(v)));
    case ArgKind::Double:
      return Arg::make_double(to_double(v));
    case ArgKind::Byte: case ArgKind::Short: case ArgKind::Int:
      return Arg::make_int(kind, to_int(v));
    default:
      return Arg::make_uint(kind, static_cast<uint64_t>(to_int(v)));
  }
}

// Appends the scalar leaves of `v` (arrays and structs flattened, a repr by
// its machine value); false when a leaf is not a number.
bool collect_leaves(const RawCall& raw, const Value& v, std::vector<const Value*>& out, int depth = 0) {
  if (depth > 8) return false;
  switch (v.type) {
    case VType::Array: case VType::Struct: {
      uint32_t c = v.first;
      for (uint32_t k = 0; k < v.count; ++k, c = raw.values[c].next)
        if (!c || !collect_leaves(raw, raw.values[c], out, depth + 1)) return false;
      return true;
    }
    case VType::Repr: {
      const uint32_t machine = v.first ? raw.values[v.first].next : 0;
      return machine && collect_leaves(raw, raw.values[machine], out, depth + 1);
    }
    default:
      if (!is_number(v)) return false;
      out.push_back(&v);
      return true;
  }
}

void encode(ElemType t, const Value& v, std::vector<uint8_t>& out) {
  uint8_t raw[8];
  size_t n = elem_size(t);
  switch (t) {
    case ElemType::U8: case ElemType::I8: raw[0] = static_cast<uint8_t>(to_int(v)); break;
    case ElemType::U16: case ElemType::I16: { const uint16_t x = static_cast<uint16_t>(to_int(v)); std::memcpy(raw, &x, 2); break; }
    case ElemType::U32: case ElemType::I32: { const uint32_t x = static_cast<uint32_t>(to_int(v)); std::memcpy(raw, &x, 4); break; }
    case ElemType::F32: { const float x = v.type == VType::Float ? v.f : static_cast<float>(to_double(v)); std::memcpy(raw, &x, 4); break; }
    case ElemType::F64: { const double x = to_double(v); std::memcpy(raw, &x, 8); break; }
  }
  out.insert(out.end(), raw, raw + n);
}

}  // namespace

GlRule classify_gl_name(std::string_view name) {
  GlRule r;
  if (starts_with(name, "gl") && !starts_with(name, "glX")) {
    if (auto id = gl_call_of(name)) {
      r.cls = GlClass::Modelled;
      r.id = *id;
      return r;
    }
    for (auto s : kShaderUse)
      if (s == name) { r.cls = GlClass::Shaders; return r; }
    for (auto p : kShaderSetupPrefixes)
      if (starts_with(name, p)) { r.cls = GlClass::Dropped; return r; }
  }
  for (const auto& m : kMakeCurrent)
    if (m.name == name) {
      r.cls = GlClass::MakeCurrent;
      r.drawable_arg = m.drawable;
      r.context_arg = m.context;
      return r;
    }
  for (auto s : kSwap)
    if (s == name) { r.cls = GlClass::Swap; return r; }
  for (auto p : kDropPrefixes)
    if (starts_with(name, p)) { r.cls = GlClass::Dropped; return r; }
  return r;
}

const GlRule& GlMapper::rule(const RawCall& raw) {
  const uint32_t id = raw.sig->id;
  if (id >= rules_.size()) {
    rules_.resize(id + 1);
    have_rule_.resize(id + 1, 0);
  }
  if (!have_rule_[id]) {
    rules_[id] = classify_gl_name(raw.sig->name);
    have_rule_[id] = 1;
  }
  return rules_[id];
}

bool GlMapper::binds_context(const RawCall& raw) {
  const GlRule& r = rule(raw);
  const Value* ctx = r.context_arg >= 0 ? raw.arg(static_cast<size_t>(r.context_arg)) : nullptr;
  if (!ctx) return false;
  return ctx->type != VType::Null && !((ctx->type == VType::Opaque || ctx->type == VType::UInt) && ctx->u == 0);
}

uint64_t GlMapper::drawable_of(const RawCall& raw) {
  const GlRule& r = rule(raw);
  const Value* d = r.drawable_arg >= 0 ? raw.arg(static_cast<size_t>(r.drawable_arg)) : nullptr;
  if (!d) return 0;
  if (d->type == VType::Opaque) return d->u;
  return is_number(*d) ? static_cast<uint64_t>(to_int(*d)) : 0;
}

uint32_t GlMapper::slot_id(CallId id, size_t arg) {
  const uint64_t unit = id == CallId::glTexCoordPointer ? client_texture_unit_ : 0;
  const uint64_t key = (static_cast<uint64_t>(id) << 40) | (static_cast<uint64_t>(arg) << 32) | unit;
  return slots_.try_emplace(key, static_cast<uint32_t>(slots_.size() + 1)).first->second;
}

void GlMapper::observe_texture_unit(const RawCall& raw) {
  const Value* unit = raw.arg(0);
  constexpr int64_t kTexture0 = 0x84C0, kMaxUnits = 32;  // GL_TEXTURE0
  if (unit && is_number(*unit) && to_int(*unit) >= kTexture0 && to_int(*unit) < kTexture0 + kMaxUnits)
    client_texture_unit_ = static_cast<uint32_t>(to_int(*unit) - kTexture0);
}

Outcome GlMapper::convert(const RawCall& raw, std::vector<Call>& out) {
  const GlRule& r = rule(raw);
  switch (r.cls) {
    case GlClass::Modelled:
      if (r.id == CallId::glClientActiveTexture) observe_texture_unit(raw);
      return convert_modelled(raw, r.id, out);
    case GlClass::MakeCurrent: return Outcome::MakeCurrent;
    case GlClass::Swap: return Outcome::Swap;
    case GlClass::Dropped: return Outcome::Dropped;
    case GlClass::Shaders: {
      // glUseProgram(0) and glBindProgramARB(target, 0) go back to fixed function.
      const bool binds = raw.sig->name.find("Attrib") == std::string_view::npos;
      const Value* program = binds && !raw.args.empty() ? raw.arg(raw.args.size() - 1) : nullptr;
      if (program && is_number(*program) && to_int(*program) == 0) return Outcome::Dropped;
      return Outcome::NeedsShaders;
    }
    case GlClass::Unmodelled: break;
  }
  return Outcome::NotInTable;
}

Outcome GlMapper::convert_modelled(const RawCall& raw, CallId id, std::vector<Call>& out) {
  const size_t out_mark = out.size();
  const uint64_t blocks_mark = data_blocks_;
  const uint64_t bytes_mark = data_bytes_;
  const auto reject = [&](Outcome why) {
    out.resize(out_mark);
    data_blocks_ = blocks_mark;
    data_bytes_ = bytes_mark;
    return why;
  };

  Call call;
  call.id = id;
  call.source_pos = raw.offset;
  size_t next_arg = 0;
  size_t leaf = 0;
  leaves_.clear();
  // The next scalar, flattening arguments one after another.
  const auto next_scalar = [&]() -> const Value* {
    while (leaf == leaves_.size()) {
      if (next_arg >= raw.args.size()) return nullptr;
      const Value* v = raw.arg(next_arg++);
      leaves_.clear();
      leaf = 0;
      if (!v || !collect_leaves(raw, *v, leaves_)) return nullptr;
    }
    return leaves_[leaf++];
  };
  const auto push_scalars = [&](ArgKind kind, size_t n) {
    if (call.argc + n > kMaxArgs) return false;
    for (size_t k = 0; k < n; ++k) {
      const Value* v = next_scalar();
      if (!v) return false;
      call.push(to_arg(kind, *v));
    }
    return true;
  };

  for (const char letter : call_info(id).signature) {
    const ArgKind kind = kind_of_letter(letter);
    if (letter == 'r') {
      if (leaf != leaves_.size() || next_arg >= raw.args.size()) return reject(Outcome::ArgumentShape);
      const Value* v = raw.arg(next_arg++);
      if (!v) return reject(Outcome::ArgumentShape);
      // The element type: the nearest GL data type named before the pointer.
      ElemType elem = ref_type(id, call.argc, ElemType::U8);
      for (size_t k = call.argc; k-- > 0;)
        if (call.args[k].kind == ArgKind::Enum) {
          if (auto t = elem_of_gl_type(call.args[k].u)) { elem = *t; break; }
        }
      if (v->type == VType::Null || ((v->type == VType::Opaque || v->type == VType::UInt) && v->u == 0)) {
        call.push(Arg::make_ref({0, 0}));
        continue;
      }
      const uint32_t block_id = slot_id(id, call.argc);
      Call data;
      if (v->type == VType::Blob || v->type == VType::String) {
        if (v->count % elem_size(elem) != 0) elem = ElemType::U8;
        data = make_data(block_id, elem, raw.bytes.data() + v->first, v->count);
      } else if (v->type == VType::Array) {
        std::vector<const Value*> items;
        if (!collect_leaves(raw, *v, items)) return reject(Outcome::ArgumentShape);
        std::vector<uint8_t> bytes;
        for (const Value* item : items) encode(elem, *item, bytes);
        data = make_data(block_id, elem, bytes.data(), bytes.size());
      } else {
        return reject(Outcome::UnresolvedPointer);
      }
      data.source_pos = raw.offset;
      data_bytes_ += data.data.size();
      ++data_blocks_;
      call.push(Arg::make_ref({block_id, 0}));
      out.push_back(std::move(data));
      continue;
    }
    size_t n = 1;
    if (letter == 'F' || letter == 'I') {
      if (call.argc == 0) return reject(Outcome::ArgumentShape);
      const auto len = list_length(id, call.args[call.argc - 1].as_enum());
      if (!len) return reject(Outcome::ArgumentShape);
      n = *len;
    } else if (letter == 'M' || letter == 'N') {
      n = 16;
    }
    if (!push_scalars(kind, n)) return reject(Outcome::ArgumentShape);
  }
  // Every recorded value must have been used (absent trailing arguments too),
  // but an output buffer's address.
  if (leaf != leaves_.size()) return reject(Outcome::ArgumentShape);
  if (std::find(std::begin(kOutputPointer), std::end(kOutputPointer), id) != std::end(kOutputPointer) &&
      next_arg + 1 == raw.args.size())
    ++next_arg;
  for (; next_arg < raw.args.size(); ++next_arg)
    if (raw.arg(next_arg)) return reject(Outcome::ArgumentShape);
  out.push_back(std::move(call));
  return Outcome::Emitted;
}

}  // namespace gfx::trace::apitrace
