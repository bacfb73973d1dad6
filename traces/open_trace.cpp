// open_trace: picks the reader by the file's first bytes, never its name, so
// a renamed or extension-less trace still opens. create_trace_writer: picks
// the writer by the output name, since there are no bytes to look at yet.
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

#include "apitrace/apitrace_reader.h"
#include "number_text.h"
#include "trace_format.h"
#include "trace_readers.h"

namespace gfx::trace {
namespace {

constexpr std::string_view kTextMagic = "gfxtrace";
constexpr std::string_view kBinaryMagicView(kBinaryMagic, sizeof kBinaryMagic);

// True when the file's first `n` bytes are `magic` or, for a file shorter
// than `magic`, a prefix of it: the reader then reports the cut-off header.
bool starts_with_magic(const uint8_t* head, size_t n, std::string_view magic) {
  return n > 0 && std::memcmp(head, magic.data(), std::min(n, magic.size())) == 0;
}

// apitrace's .trace files are compressed streams: snappy ('a' 't'; the
// default) or gzip (1f 8b) in older recordings.
bool looks_like_apitrace(const uint8_t* head, size_t n) {
  return n >= 2 && ((head[0] == 'a' && head[1] == 't') || (head[0] == 0x1f && head[1] == 0x8b));
}

bool ends_with(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A writer that owns its file, so finish() can report a failed write by name.
class FileWriter final : public TraceWriter {
 public:
  FileWriter(std::string path, bool binary) : path_(std::move(path)) {
    file_.open(path_, std::ios::binary | std::ios::trunc);
    if (!file_)
      throw std::runtime_error(fmt::format("{}: error: cannot create: {}", path_, std::strerror(errno)));
    inner_ = binary ? make_binary_writer(file_) : make_text_writer(file_);
  }
  void write(const Call& call) override { inner_->write(call); }
  void finish() override {
    errno = 0;
    try {
      inner_->finish();
      file_.close();
      if (!file_) throw std::runtime_error("close failed");
    } catch (const std::runtime_error&) {
      throw std::runtime_error(fmt::format("{}: error: cannot write: {}", path_,
                                           errno ? std::strerror(errno) : "write failed"));
    }
  }

 private:
  std::string path_;
  std::ofstream file_;
  std::unique_ptr<TraceWriter> inner_;
};

}  // namespace

std::unique_ptr<TraceReader> open_trace(const std::string& path) {
  auto src = std::make_unique<FileSource>(path);
  src->refill(src->begin());
  const uint8_t* head = src->begin();
  const size_t n = static_cast<size_t>(src->end() - head);
  if (n == 0)
    throw TraceError(fmt::format(
        "{}: error: empty file (expected a gfxsim trace: text starting with 'gfxtrace 1' "
        "or binary starting with 'GTRB')", path));
  if (starts_with_magic(head, n, kTextMagic)) return make_text_reader(std::move(src));
  if (starts_with_magic(head, n, kBinaryMagicView)) return make_binary_reader(std::move(src));
  if (is_apitrace(head, n)) {
    src.reset();
    return open_apitrace(path);
  }
  if (looks_like_apitrace(head, n))
    throw TraceError(fmt::format(
        "{}: error: this looks like a gzip-compressed apitrace file; only snappy-compressed "
        "recordings (apitrace 3 and later) are read", path));
  const std::string_view shown(reinterpret_cast<const char*>(head), std::min<size_t>(n, 8));
  throw TraceError(fmt::format(
      "{}: error: not a gfxsim trace: it starts with {} (expected 'gfxtrace 1' for the text "
      "form or 'GTRB' for the binary form)", path, text::quote(shown)));
}

std::unique_ptr<TraceWriter> create_trace_writer(const std::string& path) {
  const bool binary = ends_with(path, ".gtrb");
  if (!binary && !ends_with(path, ".gtr"))
    throw std::invalid_argument(fmt::format(
        "{}: error: unknown trace form: the name must end in .gtr (text) or .gtrb (binary)", path));
  return std::make_unique<FileWriter>(path, binary);
}

}  // namespace gfx::trace
