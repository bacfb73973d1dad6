#include "apitrace_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>

#include "trace_io.h"

namespace gfx::trace::apitrace {
namespace {

constexpr uint64_t kMaxVersion = 6;
constexpr uint64_t kMaxSigId = 1u << 20;
constexpr uint64_t kMaxMembers = 1u << 16;
constexpr int kMaxDepth = 64;
constexpr size_t kMaxPending = 1024;

enum Event : uint8_t { kEnter = 0, kLeave = 1 };
enum Detail : uint8_t { kEnd = 0, kArg, kRet, kThread, kBacktrace, kFlags };
enum FrameDetail : uint8_t { kFrameEnd = 0, kModule, kFunction, kFileName, kLine, kOffset };
constexpr uint64_t kFlagFake = 1;

template <typename T>
T& slot(std::vector<T>& table, uint32_t id, const T& fill) {
  if (id >= table.size()) table.resize(id + 1, fill);
  return table[id];
}

}  // namespace

void RawCall::clear() {
  sig = nullptr;
  fake = incomplete = false;
  args.clear();
  ret = -1;
  values.resize(1);
  bytes.clear();
}

Parser::Parser(const std::string& path) : in_(path) { header(); }

// ---- bytes ----------------------------------------------------------------

void Parser::fail(const std::string& what) const { fail_at(in_.offset(), what); }

void Parser::fail_at(uint64_t off, const std::string& what) const {
  throw TraceError(fmt::format("{}: offset {}: error: {} (offset in the uncompressed stream; its snappy chunk "
                               "starts at file offset {})",
                               in_.path(), off, what, in_.chunk_file_offset()));
}

bool Parser::at_end() {
  while (in_.cur == in_.end)
    if (!in_.next_chunk()) return true;
  return false;
}

uint8_t Parser::byte_slow() {
  if (at_end()) fail("unexpected end of the trace (file truncated?)");
  return *in_.cur++;
}

void Parser::read_raw(void* dst, size_t n) {
  if (static_cast<size_t>(in_.end - in_.cur) >= n) {
    std::memcpy(dst, in_.cur, n);
    in_.cur += n;
    return;
  }
  auto* out = static_cast<uint8_t*>(dst);
  for (size_t k = 0; k < n; ++k) out[k] = byte();
}

uint64_t Parser::uint() {
  // Fast path: the whole varint lies in this chunk.
  const uint8_t* p = in_.cur;
  uint64_t v = 0;
  for (unsigned shift = 0; shift < 64 && p < in_.end; shift += 7) {
    const uint8_t c = *p++;
    v |= static_cast<uint64_t>(c & 0x7f) << shift;
    if (!(c & 0x80)) {
      if (shift == 63 && (c & 0x7e)) break;
      in_.cur = p;
      return v;
    }
  }
  v = 0;
  for (unsigned shift = 0;; shift += 7) {
    const uint8_t c = byte();
    if (shift >= 64 || (shift == 63 && (c & 0x7e))) fail("variable-length integer longer than 64 bits");
    v |= static_cast<uint64_t>(c & 0x7f) << shift;
    if (!(c & 0x80)) return v;
  }
}

int64_t Parser::sint() {
  const uint64_t at = in_.offset();
  const uint8_t type = byte();
  if (type == static_cast<uint8_t>(VType::SInt)) return static_cast<int64_t>(0 - uint());
  if (type == static_cast<uint8_t>(VType::UInt)) return static_cast<int64_t>(uint());
  fail_at(at, fmt::format("expected an integer value (type 3 or 4), found type {}", type));
}

void Parser::read_bytes(std::vector<uint8_t>& out, uint64_t n) {
  // Copy chunk by chunk, so a corrupt length costs no more memory than the
  // bytes really present.
  while (n > 0) {
    if (in_.cur == in_.end && at_end()) fail("unexpected end of the trace inside a string or blob");
    const size_t take = static_cast<size_t>(std::min<uint64_t>(n, static_cast<uint64_t>(in_.end - in_.cur)));
    out.insert(out.end(), in_.cur, in_.cur + take);
    in_.cur += take;
    n -= take;
  }
}

void Parser::skip_bytes(uint64_t n) {
  while (n > 0) {
    if (in_.cur == in_.end && at_end()) fail("unexpected end of the trace inside a string");
    const size_t take = static_cast<size_t>(std::min<uint64_t>(n, static_cast<uint64_t>(in_.end - in_.cur)));
    in_.cur += take;
    n -= take;
  }
}

std::string Parser::string() {
  scratch_.clear();
  read_bytes(scratch_, uint());
  return std::string(scratch_.begin(), scratch_.end());
}

void Parser::skip_string() { skip_bytes(uint()); }

// ---- grammar ----------------------------------------------------------------

void Parser::header() {
  if (at_end()) fail("empty trace stream (no version number)");
  version_ = uint();
  if (version_ > kMaxVersion)
    fail_at(0, fmt::format("unsupported apitrace format version {} (this reader knows 0 to {})", version_, kMaxVersion));
  semantic_version_ = version_;
  if (version_ >= 6) {
    semantic_version_ = uint();
    if (semantic_version_ > version_)
      fail(fmt::format("semantic version {} is newer than the format version {}", semantic_version_, version_));
    for (;;) {
      std::string name = string();
      if (name.empty()) break;
      properties_[std::move(name)] = string();
    }
  }
}

uint32_t Parser::read_id(const char* what) {
  const uint64_t at = in_.offset();
  const uint64_t id = uint();
  if (id >= kMaxSigId) fail_at(at, fmt::format("{} signature id {} is too large (limit {})", what, id, kMaxSigId));
  return static_cast<uint32_t>(id);
}

std::unique_ptr<RawCall> Parser::take_call() {
  std::unique_ptr<RawCall> call;
  if (!pool_.empty()) {
    call = std::move(pool_.back());
    pool_.pop_back();
  } else {
    call = std::make_unique<RawCall>();
  }
  call->clear();
  return call;
}

const RawCall* Parser::next() {
  if (done_) {
    pool_.push_back(std::move(done_));
  }
  for (;;) {
    if (at_end()) {
      if (pending_.empty()) return nullptr;
      done_ = std::move(pending_.front());
      pending_.erase(pending_.begin());
      done_->incomplete = true;
      return done_.get();
    }
    const uint64_t at = in_.offset();
    const uint8_t event = *in_.cur++;
    if (event == kEnter) {
      enter();
    } else if (event == kLeave) {
      if (const RawCall* c = leave()) return c;
    } else {
      fail_at(at, fmt::format("unknown event type {} (expected 0 enter or 1 leave)", event));
    }
  }
}

void Parser::enter() {
  const uint64_t at = in_.offset() - 1;
  if (pending_.size() >= kMaxPending)
    fail_at(at, fmt::format("more than {} calls entered and not left", kMaxPending));
  std::unique_ptr<RawCall> call = take_call();
  call->offset = at;
  if (version_ >= 4) call->thread = static_cast<uint32_t>(uint());
  FunctionSig* sig = function_sig();
  call->sig = sig;
  call->no = next_call_no_++;
  call->args.assign(sig->num_args, -1);
  call_details(*call);
  pending_.push_back(std::move(call));
}

const RawCall* Parser::leave() {
  const uint64_t at = in_.offset() - 1;
  const uint64_t no = uint();
  auto it = std::find_if(pending_.rbegin(), pending_.rend(), [&](const auto& c) { return c->no == no; });
  if (it == pending_.rend()) fail_at(at, fmt::format("leave event for call {}, which was not entered", no));
  done_ = std::move(*it);
  if (it == pending_.rbegin()) pending_.pop_back();  // the usual case: the call just entered
  else pending_.erase(std::next(it).base());
  call_details(*done_);
  return done_.get();
}

void Parser::call_details(RawCall& call) {
  for (;;) {
    const uint64_t at = in_.offset();
    const uint8_t detail = byte();
    switch (detail) {
      case kEnd:
        return;
      case kArg: {
        const uint64_t index = uint();
        if (index >= call.args.size())
          fail_at(at, fmt::format("argument {} of {}, which has {} arguments", index, call.sig->name,
                                  call.args.size()));
        call.args[static_cast<size_t>(index)] = static_cast<int32_t>(value(call, 0));
        break;
      }
      case kRet:
        call.ret = static_cast<int32_t>(value(call, 0));
        break;
      case kThread:
        call.thread = static_cast<uint32_t>(uint());
        break;
      case kBacktrace:
        backtrace();
        break;
      case kFlags:
        if (uint() & kFlagFake) call.fake = true;
        break;
      default:
        fail_at(at, fmt::format("unknown call detail {} in {}", detail, call.sig->name));
    }
  }
}

void Parser::backtrace() {
  const uint64_t frames = uint();
  for (uint64_t k = 0; k < frames; ++k) {
    const uint32_t id = read_id("backtrace frame");
    uint8_t& defined = slot(frames_, id, uint8_t{0});
    if (defined) continue;
    defined = 1;
    for (;;) {
      const uint64_t at = in_.offset();
      const uint8_t d = byte();
      if (d == kFrameEnd) break;
      if (d == kModule || d == kFunction || d == kFileName) skip_string();
      else if (d == kLine || d == kOffset) uint();
      else fail_at(at, fmt::format("unknown backtrace frame detail {}", d));
    }
    // A frame's details may end the file only at its terminator.
  }
}

FunctionSig* Parser::function_sig() {
  const uint32_t id = read_id("function");
  FunctionSig*& sig = slot(functions_, id, static_cast<FunctionSig*>(nullptr));
  if (sig) return sig;
  FunctionSig& fresh = function_store_.emplace_back();
  fresh.id = id;
  fresh.name = string();
  const uint64_t at = in_.offset();
  const uint64_t n = uint();
  if (n > kMaxMembers) fail_at(at, fmt::format("function {} with {} arguments (limit {})", fresh.name, n, kMaxMembers));
  fresh.num_args = static_cast<uint32_t>(n);
  for (uint64_t k = 0; k < n; ++k) skip_string();
  // `sig` may dangle if the vector grew meanwhile; index again.
  functions_[id] = &fresh;
  return &fresh;
}

void Parser::enum_sig_value(Value& v) {
  const uint32_t id = read_id("enum");
  if (version_ >= 3) {
    uint8_t& defined = slot(enums_, id, uint8_t{0});
    if (!defined) {
      defined = 1;
      const uint64_t n = uint();
      for (uint64_t k = 0; k < n; ++k) {
        skip_string();
        sint();
      }
    }
    v.i = sint();
    return;
  }
  // Version < 3: a signature holds one name and its value, nothing follows.
  if (!slot(enums_, id, uint8_t{0})) {
    skip_string();
    const int64_t value = sint();
    slot(old_enum_values_, id, int64_t{0}) = value;
    enums_[id] = 1;
  }
  v.i = old_enum_values_[id];
}

void Parser::bitmask_sig() {
  const uint32_t id = read_id("bitmask");
  uint8_t& defined = slot(bitmasks_, id, uint8_t{0});
  if (defined) return;
  defined = 1;
  const uint64_t n = uint();
  for (uint64_t k = 0; k < n; ++k) {
    skip_string();
    uint();
  }
}

uint32_t Parser::struct_sig() {
  const uint32_t id = read_id("struct");
  int64_t& members = slot(struct_members_, id, int64_t{-1});
  if (members >= 0) return static_cast<uint32_t>(members);
  skip_string();
  const uint64_t at = in_.offset();
  const uint64_t n = uint();
  if (n > kMaxMembers) fail_at(at, fmt::format("struct with {} members (limit {})", n, kMaxMembers));
  for (uint64_t k = 0; k < n; ++k) skip_string();
  struct_members_[id] = static_cast<int64_t>(n);
  return static_cast<uint32_t>(n);
}

// Parses one value into call.values and returns its index.
uint32_t Parser::value(RawCall& call, int depth) {
  const uint64_t at = in_.offset();
  if (depth > kMaxDepth) fail_at(at, fmt::format("values nested more than {} deep", kMaxDepth));
  const uint8_t type = byte();
  const uint32_t index = static_cast<uint32_t>(call.values.size());
  call.values.emplace_back();
  auto v = [&]() -> Value& { return call.values[index]; };  // the vector may grow
  const auto children = [&](uint64_t n) {
    uint32_t prev = 0;
    for (uint64_t k = 0; k < n; ++k) {
      const uint32_t child = value(call, depth + 1);
      if (prev) call.values[prev].next = child;
      else v().first = child;
      prev = child;
    }
    v().count = static_cast<uint32_t>(std::min<uint64_t>(n, UINT32_MAX));
  };
  const auto bytes = [&](uint64_t n) {
    if (n > UINT32_MAX) fail_at(at, fmt::format("string or blob of {} bytes", n));
    v().first = static_cast<uint32_t>(call.bytes.size());
    v().count = static_cast<uint32_t>(n);
    read_bytes(call.bytes, n);
  };
  if (type > static_cast<uint8_t>(VType::WString)) fail_at(at, fmt::format("unknown value type {}", type));
  v().type = static_cast<VType>(type);
  switch (v().type) {
    case VType::Null: case VType::False: case VType::True:
      break;
    case VType::SInt: v().i = static_cast<int64_t>(0 - uint()); break;
    case VType::UInt: case VType::Opaque: v().u = uint(); break;
    case VType::Float: read_raw(&v().f, 4); break;
    case VType::Double: read_raw(&v().d, 8); break;
    case VType::String: case VType::Blob: bytes(uint()); break;
    case VType::Enum: {
      Value e;
      enum_sig_value(e);
      v().i = e.i;
      break;
    }
    case VType::Bitmask: bitmask_sig(); v().u = uint(); break;
    case VType::Array: children(uint()); break;
    case VType::Struct: children(struct_sig()); break;
    case VType::Repr: children(2); break;
    case VType::WString: {
      const uint64_t n = uint();
      v().first = static_cast<uint32_t>(call.bytes.size());
      for (uint64_t k = 0; k < n; ++k) {
        const uint32_t cp = static_cast<uint32_t>(uint());
        const auto* p = reinterpret_cast<const uint8_t*>(&cp);
        call.bytes.insert(call.bytes.end(), p, p + 4);
      }
      v().count = static_cast<uint32_t>(std::min<uint64_t>(n * 4, UINT32_MAX));
      break;
    }
  }
  return index;
}

}  // namespace gfx::trace::apitrace
