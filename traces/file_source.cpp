#include "file_source.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>

#include "trace_format.h"
#include "trace_io.h"

namespace gfx::trace {

FileSource::FileSource(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw TraceError(fmt::format("{}: error: cannot open: {}", path_, std::strerror(errno)));
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int e = errno;
    ::close(fd_);
    throw TraceError(fmt::format("{}: error: cannot stat: {}", path_, std::strerror(e)));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd_);
    throw TraceError(fmt::format("{}: error: is a folder, not a trace file", path_));
  }
  if (S_ISREG(st.st_mode)) file_size_ = static_cast<uint64_t>(st.st_size);
  // A small file gets a small buffer (tests open thousands), but never one
  // too small for the longest token of the text form.
  constexpr size_t kMinBuffer = 64 * 1024;
  static_assert(kMinBuffer > 2 * kMaxTextToken);
  capacity_ = S_ISREG(st.st_mode)
                  ? std::clamp<size_t>(static_cast<size_t>(std::min<uint64_t>(file_size_, kReadBufferSize)),
                                       kMinBuffer, kReadBufferSize)
                  : kReadBufferSize;
  buf_.reset(new uint8_t[capacity_ + 1]);
  buf_[0] = '\n';
}

FileSource::~FileSource() {
  if (fd_ >= 0) ::close(fd_);
}

size_t FileSource::read_some(uint8_t* dst, size_t n) {
  size_t got = 0;
  while (got < n) {
    const ssize_t r = ::read(fd_, dst + got, n - got);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw TraceError(fmt::format("{}: offset {}: error: read failed: {}", path_,
                                   offset_ + len_ + got, std::strerror(errno)));
    }
    if (r == 0) {
      eof_ = true;
      break;
    }
    got += static_cast<size_t>(r);
  }
  return got;
}

size_t FileSource::refill(const uint8_t* keep) {
  const size_t drop = static_cast<size_t>(keep - begin());
  const size_t kept = len_ - drop;
  if (drop > 0 && kept > 0) std::memmove(buf_.get(), buf_.get() + drop, kept);
  offset_ += drop;
  len_ = kept;
  size_t got = 0;
  if (!eof_ && len_ < capacity_) got = read_some(buf_.get() + len_, capacity_ - len_);
  len_ += got;
  buf_[len_] = '\n';
  return got;
}

size_t FileSource::read_direct(uint8_t* dst, size_t n) {
  // The buffer is empty, so the file position is offset_ + len_ == offset_.
  offset_ += len_;
  len_ = 0;
  const size_t got = eof_ ? 0 : read_some(dst, n);
  offset_ += got;
  buf_[0] = '\n';
  return got;
}

}  // namespace gfx::trace
