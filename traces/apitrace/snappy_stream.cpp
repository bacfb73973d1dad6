#include "snappy_stream.h"

#include <fmt/format.h>
#include <snappy-sinksource.h>
#include <snappy.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstring>

#include "trace_io.h"

namespace gfx::trace::apitrace {
namespace {

// Snappy's densest tag (a 3-byte copy of 64 bytes) expands about 21 times,
// so a block that claims more than this is corrupt; checking it before
// allocating keeps a bad length field from asking for gigabytes.
constexpr uint64_t kMaxExpansion = 24;
// apitrace writes 1 MiB chunks; allow far more, but not unbounded.
constexpr uint64_t kMaxChunkPlain = 256ull << 20;

// A sink that writes at most `capacity` bytes into a caller's buffer: used to
// recover the good prefix of a corrupt or truncated block.
class BoundedSink : public snappy::Sink {
 public:
  BoundedSink(uint8_t* dst, size_t capacity) : dst_(dst), capacity_(capacity) {}
  void Append(const char* bytes, size_t n) override {
    const size_t take = std::min(n, capacity_ - used_);
    if (bytes != reinterpret_cast<const char*>(dst_ + used_)) std::memmove(dst_ + used_, bytes, take);
    used_ += take;
  }
  char* GetAppendBuffer(size_t length, char* scratch) override {
    return length <= capacity_ - used_ ? reinterpret_cast<char*>(dst_ + used_) : scratch;
  }
  size_t used() const { return used_; }

 private:
  uint8_t* dst_;
  size_t capacity_;
  size_t used_ = 0;
};

}  // namespace

SnappyStream::SnappyStream(const std::string& path) : path_(path) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) throw TraceError(fmt::format("{}: error: cannot open file", path));
  if (S_ISDIR(st.st_mode)) throw TraceError(fmt::format("{}: error: is a directory, not a trace", path));
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) throw TraceError(fmt::format("{}: error: cannot open file", path));
  file_size_ = static_cast<uint64_t>(st.st_size);
  uint8_t magic[2] = {0, 0};
  const size_t got = std::fread(magic, 1, 2, file_);
  file_pos_ = got;
  if (got == 2 && magic[0] == 0x1f && magic[1] == 0x8b)
    fail_at_file_offset(0, "a gzip-compressed apitrace trace: only snappy-compressed ones are read; "
                           "convert it with `apitrace repack IN OUT`");
  if (got == 2 && magic[0] == 0x28 && magic[1] == 0xb5)
    fail_at_file_offset(0, "a zstd-compressed apitrace trace: only snappy-compressed ones are read; "
                           "convert it with `apitrace repack IN OUT`");
  if (got < 2 || magic[0] != 'a' || magic[1] != 't')
    fail_at_file_offset(0, "not an apitrace snappy trace (expected the bytes \"at\")");
}

SnappyStream::~SnappyStream() {
  if (file_) std::fclose(file_);
}

void SnappyStream::fail_at_file_offset(uint64_t off, const std::string& what) const {
  throw TraceError(fmt::format("{}: offset {}: error: {} (file offset)", path_, off, what));
}

void SnappyStream::read_exact(void* dst, size_t n) {
  const size_t got = std::fread(dst, 1, n, file_);
  file_pos_ += got;
  if (got != n) fail_at_file_offset(file_pos_, "read error");
}

bool SnappyStream::next_chunk() {
  // Whatever was left of the current chunk is skipped; offsets stay exact
  // however often the end is asked for.
  chunk_start_ = chunk_start_ + static_cast<uint64_t>(end - chunk_begin_);
  chunk_begin_ = cur = end;
  if (!pending_error_.empty()) fail_at_file_offset(pending_error_offset_, pending_error_);
  chunk_file_offset_ = file_pos_;
  const uint64_t left = file_size_ - std::min(file_size_, file_pos_);
  if (left == 0) return false;
  if (left < 4)
    fail_at_file_offset(file_pos_, fmt::format("truncated snappy chunk header ({} of 4 bytes)", left));
  uint8_t len_bytes[4];
  read_exact(len_bytes, 4);
  const uint32_t clen = static_cast<uint32_t>(len_bytes[0]) | (static_cast<uint32_t>(len_bytes[1]) << 8) |
                        (static_cast<uint32_t>(len_bytes[2]) << 16) | (static_cast<uint32_t>(len_bytes[3]) << 24);
  if (clen == 0) fail_at_file_offset(chunk_file_offset_, "snappy chunk of length 0");
  const uint64_t avail = file_size_ - file_pos_;
  const size_t have = static_cast<size_t>(std::min<uint64_t>(clen, avail));
  if (compressed_.size() < have) compressed_.resize(have);
  read_exact(compressed_.data(), have);
  size_t declared = 0;
  const size_t produced = decompress(have, &declared);
  chunk_begin_ = plain_.get();
  cur = chunk_begin_;
  end = chunk_begin_ + produced;
  if (have < clen) {
    pending_error_ = fmt::format(
        "file truncated in the snappy chunk at file offset {}: {} compressed bytes declared, {} present",
        chunk_file_offset_, clen, have);
    pending_error_offset_ = file_pos_;
  } else if (produced < declared && pending_error_.empty()) {
    pending_error_ = fmt::format("corrupt snappy data in the chunk at file offset {} ({} of {} bytes recovered)",
                                 chunk_file_offset_, produced, declared);
    pending_error_offset_ = chunk_file_offset_;
  }
  return true;
}

// Decompresses compressed_[0, n) into plain_; returns the bytes produced and
// sets *declared to the length the block header claims.
size_t SnappyStream::decompress(size_t n, size_t* declared) {
  *declared = 0;
  if (!snappy::GetUncompressedLength(compressed_.data(), n, declared) ||
      *declared > kMaxExpansion * n + 64 || *declared > kMaxChunkPlain) {
    pending_error_ = fmt::format("corrupt snappy chunk at file offset {} (bad uncompressed length)", chunk_file_offset_);
    pending_error_offset_ = chunk_file_offset_;
    *declared = 0;
    return 0;
  }
  if (plain_capacity_ < *declared) {
    plain_capacity_ = std::max(*declared, plain_capacity_ * 2);
    plain_.reset(new uint8_t[plain_capacity_]);
  }
  if (snappy::RawUncompress(compressed_.data(), n, reinterpret_cast<char*>(plain_.get()))) return *declared;
  snappy::ByteArraySource source(compressed_.data(), n);
  BoundedSink sink(plain_.get(), *declared);
  snappy::UncompressAsMuchAsPossible(&source, &sink);
  return sink.used();
}

}  // namespace gfx::trace::apitrace
