// Writer of the .gtr text form in its canonical spelling (FORMAT.md): one
// call a line, arguments separated by one space, enums by name, numbers in
// their shortest exact form, data blocks 12 values a line. The canonical text
// of a trace is unique, so text -> binary -> text gives the same bytes.
// Output collects in a string and goes to the stream in large writes.
#include <cstring>
#include <fmt/format.h>
#include <ostream>
#include <stdexcept>

#include "number_text.h"
#include "trace_format.h"
#include "trace_io.h"

namespace gfx::trace {
namespace {

constexpr size_t kFlushAt = size_t{1} << 20;
constexpr size_t kValuesPerLine = 12;

class TextWriter final : public TraceWriter {
 public:
  explicit TextWriter(std::ostream& out) : out_(out) {
    buf_.reserve(kFlushAt + 4096);
    buf_ += fmt::format("gfxtrace {}\n", kTextVersion);
  }

  void write(const Call& call) override {
    if (const auto problem = problem_with(call))
      throw std::invalid_argument("cannot write a trace call: " + *problem);
    const CallInfo& info = call_info(call.id);
    buf_ += info.name;
    if (call.id == CallId::data) {
      write_data(call);
    } else if (call.id == CallId::unmodelled) {
      buf_ += ' ';
      buf_.append(reinterpret_cast<const char*>(call.data.data()), call.data.size());
      buf_ += '\n';
    } else {
      write_args(call, info.signature);
      buf_ += '\n';
    }
    if (buf_.size() >= kFlushAt) flush();
  }

  void finish() override {
    flush();
    out_.flush();
    if (!out_) throw std::runtime_error("the text trace could not be written");
  }

 private:
  void flush() {
    out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

  void write_args(const Call& call, std::string_view signature) {
    size_t index = 0;
    for (char letter : signature) {
      size_t n = 1;
      if (letter == 'M' || letter == 'N') n = 16;
      if (letter == 'F' || letter == 'I') n = call.argc - index;  // a list is last
      for (size_t k = 0; k < n; ++k, ++index) {
        buf_ += ' ';
        append_arg(letter, call.args[index]);
      }
    }
  }

  void append_arg(char letter, const Arg& a) {
    switch (letter) {
      case 'p': case 'k': case 'e': {
        const auto name = enum_name(a.as_enum(), a.kind);
        if (name.empty()) text::append_hex(buf_, a.as_enum());
        else buf_ += name;
        return;
      }
      case 'b': buf_ += bitfield_to_string(a.as_enum()); return;
      case 'z':
        if (a.u <= 1) buf_ += a.u ? "GL_TRUE" : "GL_FALSE";
        else text::append_uint(buf_, a.u);
        return;
      case 'f': case 'F': case 'M': text::append_float(buf_, a.f); return;
      case 'd': case 'N': text::append_double(buf_, a.d); return;
      case 'r':
        if (a.ref.is_null()) {
          buf_ += "null";
          return;
        }
        buf_ += '@';
        text::append_uint(buf_, a.ref.id);
        if (a.ref.offset != 0) {
          buf_ += '+';
          text::append_uint(buf_, a.ref.offset);
        }
        return;
      case 'c': case 's': case 'i': case 'I': text::append_int(buf_, a.i); return;
      default: text::append_uint(buf_, a.u); return;
    }
  }

  void write_data(const Call& call) {
    const size_t count = call.data_count();
    buf_ += fmt::format(" {} {} {}\n", call.data_id, elem_name(call.data_type), count);
    const uint8_t* p = call.data.data();
    const size_t esize = elem_size(call.data_type);
    for (size_t k = 0; k < count; ++k, p += esize) {
      buf_ += (k % kValuesPerLine == 0) ? "  " : " ";
      append_value(call.data_type, p);
      if (k % kValuesPerLine == kValuesPerLine - 1 || k + 1 == count) buf_ += '\n';
      if (buf_.size() >= kFlushAt) flush();
    }
  }

  void append_value(ElemType type, const uint8_t* p) {
    switch (type) {
      case ElemType::U8: text::append_uint(buf_, *p); return;
      case ElemType::I8: text::append_int(buf_, static_cast<int8_t>(*p)); return;
      case ElemType::U16: text::append_uint(buf_, load<uint16_t>(p)); return;
      case ElemType::I16: text::append_int(buf_, load<int16_t>(p)); return;
      case ElemType::U32: text::append_uint(buf_, load<uint32_t>(p)); return;
      case ElemType::I32: text::append_int(buf_, load<int32_t>(p)); return;
      case ElemType::F32: text::append_float(buf_, load<float>(p)); return;
      case ElemType::F64: text::append_double(buf_, load<double>(p)); return;
    }
  }

  template <typename T>
  static T load(const uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }

  std::ostream& out_;
  std::string buf_;
};

}  // namespace

std::unique_ptr<TraceWriter> make_text_writer(std::ostream& out) {
  return std::make_unique<TextWriter>(out);
}

}  // namespace gfx::trace
