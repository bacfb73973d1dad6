// Reader of the .gtrb binary form (FORMAT.md). Records are decoded in place
// from the FileSource buffer; a data block's bytes go straight from the file
// into the Call, after its size has been checked against the cap and the
// bytes the file really has. Errors say "FILE: offset N" with the offset of
// the bad record or field.
#include <bit>
#include <fmt/format.h>
#include <limits>

#include "binary_layout.h"
#include "trace_format.h"
#include "trace_readers.h"

namespace gfx::trace {
namespace {

static_assert(std::endian::native == std::endian::little, ".gtrb is little-endian");

using binary::load;

std::string enum_spelling(uint32_t v) {
  const auto n = enum_name(v);
  return n.empty() ? fmt::format("0x{:X}", v) : std::string(n);
}

constexpr size_t kHeaderBytes = 8;
// A huge block is read in steps, so a file that is shorter than its block
// claims (a pipe, say, whose size is unknown) never makes us allocate it all.
constexpr size_t kBlockStep = size_t{64} << 20;

class BinaryReader final : public TraceReader {
 public:
  explicit BinaryReader(std::unique_ptr<FileSource> src) : src_(std::move(src)) {
    p_ = src_->begin();
    read_header();
  }

  bool next(Call& out) override {
    if (done_) return false;
    const uint64_t rec = offset();
    if (!ensure(2)) {
      if (avail() == 0)
        fail(rec, "the trace ends without its end record (the file is truncated)");
      fail(rec, "truncated record: expected a 2-byte call id, got 1 byte");
    }
    const uint16_t raw = load<uint16_t>(p_);
    p_ += 2;
    if (raw == kBinaryEndRecord) {
      if (ensure(1)) fail(offset(), "bytes after the end record");
      done_ = true;
      return false;
    }
    if (raw >= kCallCount)
      fail(rec, fmt::format("unknown call id {} (this gfxsim knows 0..{}, and {} ends the trace)",
                            raw, kCallCount - 1, kBinaryEndRecord));
    out.id = static_cast<CallId>(raw);
    out.argc = 0;
    out.source_pos = rec;
    out.data_id = 0;
    out.data_type = ElemType::U8;
    out.data.clear();
    switch (out.id) {
      case CallId::data: read_data(out, rec); break;
      case CallId::unmodelled: read_unmodelled(out, rec); break;
      default: read_args(out, rec); break;
    }
    return true;
  }

  TraceFormat format() const override { return TraceFormat::Binary; }
  const std::string& path() const override { return src_->path(); }
  uint64_t bytes_consumed() const override { return offset(); }
  uint64_t file_size() const override { return src_->file_size(); }

 private:
  size_t avail() const { return static_cast<size_t>(src_->end() - p_); }
  uint64_t offset() const { return src_->offset_of(p_); }

  // True when `n` bytes are in the buffer at p_ (reading more if needed).
  bool ensure(size_t n) {
    if (avail() >= n) return true;
    src_->refill(p_);
    p_ = src_->begin();
    return avail() >= n;
  }

  [[noreturn]] void fail(uint64_t at, std::string_view what) const {
    throw TraceError(fmt::format("{}: offset {}: error: {}", src_->path(), at, what));
  }

  [[noreturn]] void truncated(uint64_t rec, std::string_view what, uint64_t expected) const {
    fail(rec, fmt::format("truncated {}: expected {} more bytes, got {}", what, expected, avail()));
  }

  void read_header() {
    if (!ensure(kHeaderBytes))
      fail(0, fmt::format("truncated .gtrb header: expected {} bytes, the file has {}", kHeaderBytes,
                          avail()));
    const uint16_t version = load<uint16_t>(p_ + 4);
    const uint16_t flags = load<uint16_t>(p_ + 6);
    if (version != kBinaryVersion)
      fail(4, fmt::format("unsupported .gtrb version {} (this gfxsim reads version {})", version,
                          kBinaryVersion));
    if (flags != 0)
      fail(6, fmt::format("unsupported .gtrb flags 0x{:X} (version {} defines none)", flags,
                          kBinaryVersion));
    p_ += kHeaderBytes;
  }

  void read_args(Call& out, uint64_t rec) {
    const CallInfo& info = call_info(out.id);
    const binary::Layout& layout = binary::layout_of(out.id);
    if (!ensure(layout.fixed_bytes)) truncated(rec, info.name, layout.fixed_bytes);
    for (char letter : info.signature) {
      switch (letter) {
        case 'p': case 'k': case 'e': case 'b': case 'u':
          out.push(Arg::make_uint(kind_of_letter(letter), take<uint32_t>()));
          break;
        case 'z': case 'C': out.push(Arg::make_uint(kind_of_letter(letter), take<uint8_t>())); break;
        case 'c': out.push(Arg::make_int(ArgKind::Byte, take<int8_t>())); break;
        case 's': out.push(Arg::make_int(ArgKind::Short, take<int16_t>())); break;
        case 'S': out.push(Arg::make_uint(ArgKind::UShort, take<uint16_t>())); break;
        case 'i': out.push(Arg::make_int(ArgKind::Int, take<int32_t>())); break;
        case 'f': out.push(Arg::make_float(take<float>())); break;
        case 'd': out.push(Arg::make_double(take<double>())); break;
        case 'r': out.push(Arg::make_ref(take_ref())); break;
        case 'M': for (int k = 0; k < 16; ++k) out.push(Arg::make_float(take<float>())); break;
        case 'N': for (int k = 0; k < 16; ++k) out.push(Arg::make_double(take<double>())); break;
        case 'F': case 'I': read_list(out, rec, letter); return;  // always last
      }
    }
    if (out.id == CallId::window) check_window(out);
  }

  template <typename T>
  T take() {
    const T v = load<T>(p_);
    p_ += sizeof(T);
    return v;
  }

  DataRef take_ref() {
    const uint64_t at = offset();
    const DataRef r{take<uint32_t>(), take<uint32_t>()};
    if (r.id == 0 && r.offset != 0)
      fail(at, fmt::format("a null data reference cannot carry an offset ({})", r.offset));
    return r;
  }

  void check_window(const Call& out) const {
    for (size_t k = 0; k < 2; ++k) {
      const int64_t side = out.args[k].i;
      if (side < 1 || side > kMaxWindowSize)
        fail(out.source_pos + 2 + 4 * k,
             fmt::format("window size must be 1..{} pixels a side, got {}", kMaxWindowSize, side));
    }
  }

  void read_list(Call& out, uint64_t rec, char letter) {
    const CallInfo& info = call_info(out.id);
    const uint64_t count_at = offset();
    const uint32_t pname = out.args[out.argc - 1].as_enum();
    const auto want = list_length(out.id, pname);
    if (!want)
      fail(count_at - 4, fmt::format("{} does not take the parameter {}", info.name, enum_spelling(pname)));
    const uint8_t count = take<uint8_t>();
    if (count != *want)
      fail(count_at, fmt::format("{} {} takes {} values, got {}", info.name, enum_spelling(pname),
                                 *want, count));
    if (!ensure(size_t{count} * 4)) truncated(rec, info.name, size_t{count} * 4);
    for (size_t k = 0; k < count; ++k)
      out.push(letter == 'F' ? Arg::make_float(take<float>()) : Arg::make_int(ArgKind::Int, take<int32_t>()));
  }

  void read_unmodelled(Call& out, uint64_t rec) {
    if (!ensure(2)) truncated(rec, "unmodelled", 2);
    const uint64_t len_at = offset();
    const uint16_t len = take<uint16_t>();
    if (len == 0 || len > kMaxUnmodelledName)
      fail(len_at, fmt::format("unmodelled call name length {} (expected 1..{})", len, kMaxUnmodelledName));
    if (!ensure(len)) truncated(rec, "unmodelled", len);
    const std::string_view name(reinterpret_cast<const char*>(p_), len);
    if (!valid_unmodelled_name(name))
      fail(len_at + 2, "unmodelled call name must be printable ASCII without spaces or '#'");
    out.data.assign(p_, p_ + len);
    p_ += len;
  }

  void read_data(Call& out, uint64_t rec) {
    if (!ensure(binary::kDataHeaderBytes)) truncated(rec, "data", binary::kDataHeaderBytes);
    const uint64_t fields = offset();
    const uint32_t id = take<uint32_t>();
    const uint8_t type = take<uint8_t>();
    const uint64_t count = take<uint64_t>();
    if (id == 0) fail(fields, "data block id 0 (ids are 1..4294967295)");
    if (type > static_cast<uint8_t>(ElemType::F64))
      fail(fields + 4, fmt::format("bad data element type {} (expected 0..7: u8 i8 u16 i16 u32 i32 f32 f64)", type));
    const auto etype = static_cast<ElemType>(type);
    const size_t esize = elem_size(etype);
    if (count > kMaxDataBlockBytes / esize)
      fail(fields + 5, fmt::format("data {}: {} {} values would be over the 1 GiB block limit", id,
                                   count, elem_name(etype)));
    const uint64_t bytes = count * esize;
    const uint64_t payload_at = offset();
    if (src_->file_size() != 0 && payload_at + bytes > src_->file_size())
      fail(rec, fmt::format("truncated data {}: expected {} more bytes, the file has {}", id, bytes,
                            src_->file_size() - payload_at));
    out.data_id = id;
    out.data_type = etype;
    read_block(out, rec, static_cast<size_t>(bytes));
  }

  void read_block(Call& out, uint64_t rec, size_t bytes) {
    const size_t from_buffer = std::min(bytes, avail());
    out.data.assign(p_, p_ + from_buffer);
    p_ += from_buffer;
    while (out.data.size() < bytes) {
      const size_t have = out.data.size();
      const size_t step = std::min(bytes - have, kBlockStep);
      out.data.resize(have + step);
      const size_t got = src_->read_direct(out.data.data() + have, step);
      p_ = src_->begin();
      if (got < step)
        fail(rec, fmt::format("truncated data {}: expected {} more bytes, got {}", out.data_id,
                              bytes, have + got));
    }
  }

  std::unique_ptr<FileSource> src_;
  const uint8_t* p_ = nullptr;
  bool done_ = false;
};

}  // namespace

std::unique_ptr<TraceReader> make_binary_reader(std::unique_ptr<FileSource> src) {
  return std::make_unique<BinaryReader>(std::move(src));
}

}  // namespace gfx::trace
