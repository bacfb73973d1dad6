// The event layer of apitrace's trace format (docs/FORMAT.markdown of
// apitrace, versions 0 to 6): header and properties, enter/leave events,
// function/enum/bitmask/struct signatures defined at first use and referred
// to by id afterwards, typed values, call flags, thread ids, backtraces.
//
// It knows nothing of GL: it yields one RawCall per leave event (as apitrace
// does), with the values of its arguments as a small tree. Calls still
// entered at the end of the file are yielded as incomplete, as apitrace does.
// Backtraces and argument names are parsed and skipped, since nothing
// downstream uses them. Limits that keep corrupt bytes from exhausting
// memory: signature ids below 2^20, at most 65536 arguments or struct
// members, values nested at most 64 deep, at most 1024 calls entered and not
// yet left.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "snappy_stream.h"

namespace gfx::trace::apitrace {

enum class VType : uint8_t {
  Null, False, True, SInt, UInt, Float, Double, String, Blob,
  Enum, Bitmask, Array, Struct, Opaque, Repr, WString,
};

// One value of a call. Arrays, structs and reprs hold children (`first`,
// linked by `next`); strings, blobs and wide strings hold `count` bytes at
// `first` in the call's byte arena (wide strings as uint32 code points).
struct Value {
  VType type = VType::Null;
  uint32_t count = 0;
  uint32_t first = 0;
  uint32_t next = 0;  // index of the next sibling; 0 ends the list
  union {
    int64_t i;   // SInt, Enum
    uint64_t u;  // UInt, Bitmask, Opaque
    float f;
    double d;
  };
  Value() : u(0) {}
};

struct FunctionSig {
  uint32_t id = 0;
  std::string name;
  uint32_t num_args = 0;
};

struct RawCall {
  const FunctionSig* sig = nullptr;
  uint64_t no = 0;           // call number, counted from 0 as apitrace does
  uint32_t thread = 0;
  bool fake = false;         // emitted by the tracer, not by the program
  bool incomplete = false;   // entered but never left (end of file)
  uint64_t offset = 0;       // uncompressed offset of the enter event
  std::vector<int32_t> args; // value index per argument, -1 when absent
  int32_t ret = -1;
  std::vector<Value> values; // values[0] is unused so that 0 can end lists
  std::vector<uint8_t> bytes;

  void clear();
  const Value* arg(size_t k) const {
    return k < args.size() && args[k] >= 0 ? &values[static_cast<size_t>(args[k])] : nullptr;
  }
};

class Parser {
 public:
  // Opens the file and reads the header; throws TraceError.
  explicit Parser(const std::string& path);

  // The next completed call, or nullptr at the clean end. The pointer stays
  // valid until the next call of next(). Throws TraceError on bad bytes.
  const RawCall* next();

  uint64_t version() const { return version_; }
  uint64_t semantic_version() const { return semantic_version_; }
  const std::map<std::string, std::string>& properties() const { return properties_; }
  const std::deque<FunctionSig>& functions() const { return function_store_; }
  const SnappyStream& stream() const { return in_; }

 private:
  // Bytes.
  bool at_end();
  uint8_t byte() { return in_.cur != in_.end ? *in_.cur++ : byte_slow(); }
  uint8_t byte_slow();
  void read_raw(void* dst, size_t n);
  uint64_t uint();
  int64_t sint();
  void read_bytes(std::vector<uint8_t>& out, uint64_t n);
  void skip_bytes(uint64_t n);
  std::string string();
  void skip_string();
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_at(uint64_t off, const std::string& what) const;

  // Grammar.
  void header();
  void enter();
  const RawCall* leave();
  void call_details(RawCall& call);
  void backtrace();
  FunctionSig* function_sig();
  void enum_sig_value(Value& v);
  void bitmask_sig();
  uint32_t struct_sig();
  uint32_t value(RawCall& call, int depth);
  uint32_t read_id(const char* what);

  std::unique_ptr<RawCall> take_call();

  SnappyStream in_;
  uint64_t version_ = 0;
  uint64_t semantic_version_ = 0;
  std::map<std::string, std::string> properties_;
  uint64_t next_call_no_ = 0;

  std::deque<FunctionSig> function_store_;
  std::vector<FunctionSig*> functions_;
  std::vector<uint8_t> enums_, bitmasks_, frames_;  // 1 once defined
  std::vector<int64_t> old_enum_values_;            // version < 3
  std::vector<int64_t> struct_members_;             // -1 until defined

  std::vector<std::unique_ptr<RawCall>> pending_;   // entered, not left
  std::vector<std::unique_ptr<RawCall>> pool_;
  std::unique_ptr<RawCall> done_;                   // the call last returned
  std::vector<uint8_t> scratch_;
};

}  // namespace gfx::trace::apitrace
