// Test-only writer of apitrace .trace files, written from apitrace's
// docs/FORMAT.markdown, so that the reader can be tested on exact bytes:
// every value type, old format versions, chunk boundaries anywhere,
// and deliberately broken streams. Not a general writer (no backtraces
// beyond what the tests need, one enum signature shared by all enums).
#pragma once

#include <snappy.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gfx::trace::testing {

// A value to write.
struct V {
  enum Kind { Null, False, True, SInt, UInt, Float, Double, String, Blob, Enum, Bitmask, Array, Opaque, Repr, WString, Struct } kind = Null;
  int64_t i = 0;
  uint64_t u = 0;
  double d = 0;
  float f = 0;
  std::string bytes;
  std::vector<V> items;
};
inline V Null() { return {}; }
inline V I(int64_t v) { V x; x.kind = v < 0 ? V::SInt : V::UInt; x.i = v; x.u = static_cast<uint64_t>(v); return x; }
inline V F(float v) { V x; x.kind = V::Float; x.f = v; return x; }
inline V D(double v) { V x; x.kind = V::Double; x.d = v; return x; }
inline V E(int64_t v) { V x; x.kind = V::Enum; x.i = v; return x; }
inline V Bits(uint64_t v) { V x; x.kind = V::Bitmask; x.u = v; return x; }
inline V Ptr(uint64_t addr) { V x; x.kind = V::Opaque; x.u = addr; return x; }
inline V Bool(bool b) { V x; x.kind = b ? V::True : V::False; return x; }
inline V Str(std::string s) { V x; x.kind = V::String; x.bytes = std::move(s); return x; }
inline V Blob(const void* p, size_t n) { V x; x.kind = V::Blob; x.bytes.assign(static_cast<const char*>(p), n); return x; }
inline V Arr(std::vector<V> items) { V x; x.kind = V::Array; x.items = std::move(items); return x; }
inline V Repr(V human, V machine) { V x; x.kind = V::Repr; x.items = {std::move(human), std::move(machine)}; return x; }
inline V WStr(std::u32string s) {
  V x; x.kind = V::WString;
  for (char32_t c : s) x.items.push_back(I(static_cast<int64_t>(c)));
  return x;
}
inline V Struct(std::vector<V> members) { V x; x.kind = V::Struct; x.items = std::move(members); return x; }

class TraceBuilder {
 public:
  explicit TraceBuilder(uint64_t version = 6, std::map<std::string, std::string> props = {{"process.name", "test"}})
      : version_(version) {
    uint(version);
    if (version >= 6) {
      uint(version);  // semantic version
      for (const auto& [k, v] : props) { str(k); str(v); }
      str("");
    }
  }

  // Raw pieces, for broken streams.
  void byte(uint8_t b) { s_.push_back(static_cast<char>(b)); }
  void uint(uint64_t v) {
    do {
      uint8_t b = v & 0x7f;
      v >>= 7;
      if (v) b |= 0x80;
      byte(b);
    } while (v);
  }
  void str(std::string_view s) { uint(s.size()); s_.append(s); }

  void value(const V& v) {
    byte(static_cast<uint8_t>(v.kind == V::Struct ? 0x0c : v.kind == V::WString ? 0x0f : kind_code(v.kind)));
    switch (v.kind) {
      case V::Null: case V::False: case V::True: break;
      case V::SInt: uint(static_cast<uint64_t>(-v.i)); break;
      case V::UInt: case V::Opaque: uint(v.u); break;
      case V::Float: s_.append(reinterpret_cast<const char*>(&v.f), 4); break;
      case V::Double: s_.append(reinterpret_cast<const char*>(&v.d), 8); break;
      case V::String: case V::Blob: str(v.bytes); break;
      case V::Enum:
        if (version_ >= 3) {
          uint(0);
          if (!enum_defined_) { uint(1); str("GL_SOMETHING"); sint(0x1234); enum_defined_ = true; }
          sint(v.i);
        } else {
          // Old form: one signature per value; the value is in the signature.
          auto it = old_enums_.find(v.i);
          if (it != old_enums_.end()) { uint(it->second); break; }
          const uint64_t id = old_enums_.size();
          old_enums_[v.i] = id;
          uint(id);
          str("GL_OLD");
          sint(v.i);
        }
        break;
      case V::Bitmask:
        uint(0);
        if (!bitmask_defined_) { uint(2); str("GL_A_BIT"); uint(1); str("GL_B_BIT"); uint(2); bitmask_defined_ = true; }
        uint(v.u);
        break;
      case V::Array: uint(v.items.size()); for (const auto& item : v.items) value(item); break;
      case V::Repr: value(v.items[0]); value(v.items[1]); break;
      case V::WString: uint(v.items.size()); for (const auto& c : v.items) uint(c.u); break;
      case V::Struct: {
        const uint64_t id = v.items.size();
        uint(id);
        if (!structs_defined_[id]) {
          structs_defined_[id] = true;
          str("S");
          uint(v.items.size());
          for (size_t k = 0; k < v.items.size(); ++k) str(numbered("m", k));
        }
        for (const auto& m : v.items) value(m);
        break;
      }
    }
  }

  // Writes enter (with the arguments) and leave events; returns the call number.
  uint64_t call(std::string_view name, const std::vector<V>& args, bool fake = false, const V* ret = nullptr) {
    const uint64_t no = enter(name, args, fake);
    leave(no, ret);
    return no;
  }
  uint64_t enter(std::string_view name, const std::vector<V>& args, bool fake = false, uint64_t thread = 0) {
    byte(0);
    if (version_ >= 4) uint(thread);
    signature(name, args.size());
    for (size_t k = 0; k < args.size(); ++k) {
      byte(1);
      uint(k);
      value(args[k]);
    }
    if (fake) { byte(5); uint(1); }
    if (version_ < 4 && thread) { byte(3); uint(thread); }
    byte(0);
    return next_no_++;
  }
  void leave(uint64_t no, const V* ret = nullptr) {
    byte(1);
    uint(no);
    if (ret) { byte(2); value(*ret); }
    byte(0);
  }
  void signature(std::string_view name, size_t nargs) {
    auto it = sigs_.find(std::string(name));
    if (it != sigs_.end()) { uint(it->second); return; }
    const uint64_t id = 5 + 3 * sigs_.size();  // sparse ids, as apitrace's are
    sigs_[std::string(name)] = id;
    uint(id);
    str(name);
    uint(nargs);
    for (size_t k = 0; k < nargs; ++k) str(numbered("a", k));
  }

  const std::string& stream() const { return s_; }

  // The snappy container, cut into chunks of `chunk` uncompressed bytes.
  static std::string container(const std::string& stream, size_t chunk = 1 << 20) {
    std::string out = "at";
    for (size_t pos = 0; pos < stream.size(); pos += chunk) {
      std::string c;
      snappy::Compress(stream.data() + pos, std::min(chunk, stream.size() - pos), &c);
      const uint32_t n = static_cast<uint32_t>(c.size());
      for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((n >> (8 * k)) & 0xff));
      out += c;
    }
    return out;
  }
  std::string file_bytes(size_t chunk = 1 << 20) const { return container(s_, chunk); }

 private:
  // (Not "a" + to_string(k): GCC 12 warns falsely about that in -O2 builds.)
  static std::string numbered(const char* prefix, size_t k) {
    std::string s(prefix);
    s += std::to_string(k);
    return s;
  }
  void sint(int64_t v) {
    if (v < 0) { byte(3); uint(static_cast<uint64_t>(-v)); }
    else { byte(4); uint(static_cast<uint64_t>(v)); }
  }
  static int kind_code(V::Kind k) {
    switch (k) {
      case V::Null: return 0; case V::False: return 1; case V::True: return 2; case V::SInt: return 3;
      case V::UInt: return 4; case V::Float: return 5; case V::Double: return 6; case V::String: return 7;
      case V::Blob: return 8; case V::Enum: return 9; case V::Bitmask: return 10; case V::Array: return 11;
      case V::Opaque: return 13; case V::Repr: return 14; default: return 0;
    }
  }

  uint64_t version_;
  std::string s_;
  std::map<std::string, uint64_t> sigs_;
  std::map<int64_t, uint64_t> old_enums_;
  std::map<uint64_t, bool> structs_defined_;
  bool enum_defined_ = false, bitmask_defined_ = false;
  uint64_t next_no_ = 0;
};

inline void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream f(path, std::ios::binary);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace gfx::trace::testing
