// Writer of the .gtrb binary form (FORMAT.md): the 8-byte header, one record
// per call, and the end record on finish(). Records collect in a buffer that
// goes to the stream in large writes; a big data block goes out directly.
#include <bit>
#include <ostream>
#include <stdexcept>

#include "binary_layout.h"
#include "trace_format.h"
#include "trace_io.h"

namespace gfx::trace {
namespace {

static_assert(std::endian::native == std::endian::little, ".gtrb is little-endian");

constexpr size_t kFlushAt = size_t{1} << 20;

class BinaryWriter final : public TraceWriter {
 public:
  explicit BinaryWriter(std::ostream& out) : out_(out) {
    buf_.reserve(kFlushAt + 4096);
    buf_.insert(buf_.end(), std::begin(kBinaryMagic), std::end(kBinaryMagic));
    put<uint16_t>(kBinaryVersion);
    put<uint16_t>(0);  // flags
  }

  void write(const Call& call) override {
    if (finished_) throw std::logic_error("write after finish on a binary trace writer");
    if (const auto problem = problem_with(call))
      throw std::invalid_argument("cannot write a trace call: " + *problem);
    put<uint16_t>(static_cast<uint16_t>(call.id));
    if (call.id == CallId::data) {
      put<uint32_t>(call.data_id);
      put<uint8_t>(static_cast<uint8_t>(call.data_type));
      put<uint64_t>(call.data_count());
      put_bytes(call.data.data(), call.data.size());
    } else if (call.id == CallId::unmodelled) {
      put<uint16_t>(static_cast<uint16_t>(call.data.size()));
      put_bytes(call.data.data(), call.data.size());
    } else {
      put_args(call);
    }
    if (buf_.size() >= kFlushAt) flush();
  }

  void finish() override {
    if (!finished_) put<uint16_t>(kBinaryEndRecord);
    finished_ = true;
    flush();
    out_.flush();
    if (!out_) throw std::runtime_error("the binary trace could not be written");
  }

 private:
  template <typename T>
  void put(T v) {
    const auto* p = reinterpret_cast<const char*>(&v);
    buf_.insert(buf_.end(), p, p + sizeof v);
  }

  void put_bytes(const uint8_t* p, size_t n) {
    if (n < kFlushAt) {
      buf_.insert(buf_.end(), p, p + n);
      return;
    }
    flush();
    out_.write(reinterpret_cast<const char*>(p), static_cast<std::streamsize>(n));
  }

  void put_args(const Call& call) {
    size_t index = 0;
    for (char letter : call_info(call.id).signature) {
      if (letter == 'F' || letter == 'I') {
        put<uint8_t>(static_cast<uint8_t>(call.argc - index));  // a list is last
        for (; index < call.argc; ++index) put_value(letter, call.args[index]);
        return;
      }
      const size_t n = (letter == 'M' || letter == 'N') ? 16 : 1;
      for (size_t k = 0; k < n; ++k) put_value(letter, call.args[index++]);
    }
  }

  void put_value(char letter, const Arg& a) {
    switch (letter) {
      case 'z': case 'C': put<uint8_t>(static_cast<uint8_t>(a.u)); return;
      case 'c': put<int8_t>(static_cast<int8_t>(a.i)); return;
      case 's': put<int16_t>(static_cast<int16_t>(a.i)); return;
      case 'S': put<uint16_t>(static_cast<uint16_t>(a.u)); return;
      case 'i': case 'I': put<int32_t>(static_cast<int32_t>(a.i)); return;
      case 'f': case 'F': case 'M': put<float>(a.f); return;
      case 'd': case 'N': put<double>(a.d); return;
      case 'r':
        put<uint32_t>(a.ref.id);
        put<uint32_t>(a.ref.offset);
        return;
      default: put<uint32_t>(static_cast<uint32_t>(a.u)); return;  // p k e b u
    }
  }

  void flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

  std::ostream& out_;
  std::vector<char> buf_;
  bool finished_ = false;
};

}  // namespace

std::unique_ptr<TraceWriter> make_binary_writer(std::ostream& out) {
  return std::make_unique<BinaryWriter>(out);
}

}  // namespace gfx::trace
