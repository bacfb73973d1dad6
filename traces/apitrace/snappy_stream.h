// apitrace's snappy container as one byte stream: the file is "at" and then
// chunks of (uint32 little-endian compressed length, raw snappy block); the
// uncompressed blocks concatenated are the trace stream.
//
// Only one chunk is held at a time (apitrace writes chunks of at most 1 MiB
// uncompressed), so memory stays flat however long the file is. A chunk that
// is truncated or corrupt still yields the bytes snappy can recover from it;
// the error is raised when the reader asks for the bytes after them, so the
// calls before the break are not lost.
//
// Offsets: `offset()` counts bytes of the uncompressed stream; errors about
// the container itself name the byte offset in the file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace gfx::trace::apitrace {

class SnappyStream {
 public:
  // Opens `path` and checks the "at" magic; throws TraceError.
  explicit SnappyStream(const std::string& path);
  ~SnappyStream();
  SnappyStream(const SnappyStream&) = delete;
  SnappyStream& operator=(const SnappyStream&) = delete;

  // The unread bytes of the current chunk: [cur, end).
  const uint8_t* cur = nullptr;
  const uint8_t* end = nullptr;

  // Loads the next chunk. False at the clean end of the file; throws
  // TraceError for a container error (after the recoverable bytes of a bad
  // chunk were handed out).
  bool next_chunk();

  // Offset in the uncompressed stream of `cur`.
  uint64_t offset() const { return chunk_start_ + static_cast<uint64_t>(cur - chunk_begin_); }
  // File offset where the current chunk's length field starts.
  uint64_t chunk_file_offset() const { return chunk_file_offset_; }
  uint64_t file_bytes_consumed() const { return file_pos_; }
  uint64_t file_size() const { return file_size_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail_at_file_offset(uint64_t off, const std::string& what) const;

 private:
  void read_exact(void* dst, size_t n);
  size_t decompress(size_t compressed_len, size_t* declared_len);

  std::string path_;
  std::FILE* file_ = nullptr;
  uint64_t file_size_ = 0;
  uint64_t file_pos_ = 0;
  uint64_t chunk_file_offset_ = 0;
  uint64_t chunk_start_ = 0;  // uncompressed offset of chunk_begin_
  const uint8_t* chunk_begin_ = nullptr;
  std::vector<char> compressed_;
  std::unique_ptr<uint8_t[]> plain_;
  size_t plain_capacity_ = 0;
  std::string pending_error_;  // raised by the next next_chunk()
  uint64_t pending_error_offset_ = 0;
};

}  // namespace gfx::trace::apitrace
