// A file read through one fixed-size buffer (kReadBufferSize, less for a
// small file), so a reader's memory stays flat however large the trace. POSIX read(), no iostreams: the
// readers scan the buffer in place.
//
// The byte after the last valid one is always '\n', a sentinel that lets the
// text lexer scan a token without checking the buffer end on every byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <memory>

namespace gfx::trace {

class FileSource {
 public:
  // Opens `path`; throws TraceError ("PATH: error: ...") for a missing or
  // unreadable file or a folder.
  explicit FileSource(std::string path);
  ~FileSource();
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  const std::string& path() const { return path_; }
  // Size from fstat (0 for a pipe or other non-regular file).
  uint64_t file_size() const { return file_size_; }

  const uint8_t* begin() const { return buf_.get(); }
  const uint8_t* end() const { return buf_.get() + len_; }
  // File offset of begin().
  uint64_t offset() const { return offset_; }
  uint64_t offset_of(const uint8_t* p) const { return offset_ + static_cast<uint64_t>(p - begin()); }
  bool at_eof() const { return eof_; }

  // Drops the bytes before `keep`, moves the rest to the front and reads
  // until the buffer is full or the file ends. Returns the number of new
  // bytes (0 at the end of the file). Pointers into the buffer are invalid
  // afterwards; recompute them from begin().
  size_t refill(const uint8_t* keep);

  // Reads up to `n` bytes straight into `dst`, bypassing the buffer; every
  // byte in the buffer counts as consumed (it is emptied). Returns the bytes
  // read (fewer only at the end of the file).
  size_t read_direct(uint8_t* dst, size_t n);

 private:
  size_t read_some(uint8_t* dst, size_t n);

  std::string path_;
  int fd_ = -1;
  uint64_t file_size_ = 0;
  std::unique_ptr<uint8_t[]> buf_;  // capacity_ + 1 for the sentinel
  size_t capacity_ = 0;
  size_t len_ = 0;
  uint64_t offset_ = 0;
  bool eof_ = false;
};

}  // namespace gfx::trace
