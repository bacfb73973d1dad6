// Reading and writing traces: text (.gtr), binary (.gtrb) and, through the
// apitrace importer, apitrace's .trace files. Readers stream one call at a
// time, so memory stays flat however long the trace is.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "call.h"

namespace gfx::trace {

// Bad input. what() is the whole message, already in the form
// "FILE:LINE:COL: error: ..." (text) or "FILE: offset N: error: ..." (binary).
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class TraceFormat { Text, Binary, Apitrace };

class TraceReader {
 public:
  virtual ~TraceReader() = default;
  // Reads the next call into `out`; false at the clean end of the trace.
  // Throws TraceError on bad input (after which the reader must not be used).
  virtual bool next(Call& out) = 0;
  virtual TraceFormat format() const = 0;
  virtual const std::string& path() const = 0;
  // Bytes of the file consumed so far and its size (for progress lines).
  virtual uint64_t bytes_consumed() const = 0;
  virtual uint64_t file_size() const = 0;
  // What the reader inferred and the user should know, e.g. a window size
  // no call of the trace gave. Stable texts: a consumer may ask repeatedly.
  struct Note {
    std::string where;  // "FILE: offset N"
    std::string what;
  };
  virtual std::vector<Note> notes() const { return {}; }
};

// Opens a trace of any supported form, told apart by its first bytes, not
// its name. Throws TraceError for a missing file, a folder, an empty file or
// an unknown form.
std::unique_ptr<TraceReader> open_trace(const std::string& path);

class TraceWriter {
 public:
  virtual ~TraceWriter() = default;
  virtual void write(const Call& call) = 0;
  // Flushes; throws std::runtime_error if the output could not be written.
  virtual void finish() = 0;
};

// Writes text for a .gtr path and binary for .gtrb; anything else throws.
std::unique_ptr<TraceWriter> create_trace_writer(const std::string& path);
std::unique_ptr<TraceWriter> make_text_writer(std::ostream& out);
std::unique_ptr<TraceWriter> make_binary_writer(std::ostream& out);

}  // namespace gfx::trace
