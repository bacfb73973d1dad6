// Reads apitrace's binary .trace files (snappy container, format versions 0
// to 6) natively and yields gfxsim calls one at a time, with memory flat
// however long the file is. apitrace itself is not needed.
//
// Mapping (one apitrace call -> zero or more gfxsim calls):
// - A GL call named in calls.def becomes that call. Its values are taken in
//   order with arrays flattened (glVertex3fv's array gives the three values,
//   glLightfv's list the values its pname needs, glLoadMatrixf 16), each
//   converted to the signature letter's type.
// - Client memory recorded as a blob (the fake gl*Pointer calls apitrace
//   emits before each draw from user arrays, glDrawElements indices,
//   glCallLists names, glTexImage2D pixels) becomes a `data` block just
//   before the call, element type from the call's GL type argument, and the
//   pointer argument @ID+0. Each pointer slot keeps one id, and its next blob
//   replaces the block (apitrace_gl.h says why that is safe): memory stays
//   flat for the consumer too. A null pointer stays null.
// - glXMakeCurrent / glXMakeContextCurrent / eglMakeCurrent (and the wgl/CGL
//   equivalents) binding a drawable: `window W H` with the drawable's size.
//   apitrace does not record window sizes; glretrace sizes each drawable
//   32x32 at first and grows it to (x+width, y+height) of every glViewport
//   with non-zero area. This reader does the same: after a make-current to a
//   new drawable it holds the calls back until the first glViewport (the
//   tracer emits a fake one with the drawable's real size right after the
//   first make-current), then emits `window` and the held calls. A later
//   glViewport that grows the drawable emits a new `window` before it.
//   Sides stop at 16384, gfxsim's largest window (and llvmpipe's largest
//   viewport).
//   A trace that draws, clears, sets a viewport or swaps before any
//   make-current (cut from the middle of a program with `apitrace trim
//   --frames`) gets an implicit drawable there, sized and grown the same
//   way, and notes() says so.
// - glXSwapBuffers / eglSwapBuffers (and wgl/CGL): `present`.
// - Calls that cannot change the image (glGet*, glIs*, glGen* name
//   allocation, glReadPixels, debug markers, visual/context/surface set-up and
//   queries) are dropped and counted per name.
// - Any other call becomes `unmodelled` (data = its name), counted per name;
//   so does a calls.def call whose values do not fit its signature or whose
//   client memory was recorded only as an address (a buffer object offset).
// - Calls of all threads are merged in the order apitrace yields them (at
//   their leave events); thread ids, backtraces and return values are read
//   and not used. Fake calls (written by the tracer, e.g. the viewport after
//   make-current and the client arrays before a draw) are ordinary calls,
//   as they are to glretrace.
//
// The tallies (calls, dropped, unmodelled by name) are on ApitraceReader;
// open_trace() hands out a TraceReader, so dynamic_cast to reach them.
//
// Errors: a truncated or corrupt file raises TraceError "FILE: offset N:
// error: ..." (N in the uncompressed stream, or in the file for a broken
// snappy container; the message says which) after every call before the
// break has been yielded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "trace_io.h"

namespace gfx::trace {

namespace apitrace {
class Parser;
class GlMapper;
struct RawCall;
}  // namespace apitrace

// True when the first bytes look like an apitrace snappy trace: "at" then a
// chunk length and a snappy block header. Needs at least 6 bytes to say yes.
bool is_apitrace(const uint8_t* first_bytes, size_t n);

// Counts per apitrace call name.
using NameCounts = std::map<std::string, uint64_t>;

class ApitraceReader : public TraceReader {
 public:
  explicit ApitraceReader(const std::string& path);  // throws TraceError
  ~ApitraceReader() override;

  bool next(Call& out) override;
  TraceFormat format() const override { return TraceFormat::Apitrace; }
  const std::string& path() const override { return path_; }
  uint64_t bytes_consumed() const override;
  uint64_t file_size() const override;

  // Bytes of the uncompressed trace stream parsed so far.
  uint64_t stream_bytes_consumed() const;
  uint64_t version() const;
  const std::map<std::string, std::string>& properties() const;

  // Every apitrace call read so far, by name (as `apitrace dump -v` lists).
  NameCounts calls_by_name() const;
  NameCounts dropped_by_name() const;
  // Calls yielded as `unmodelled`, and among them those named in calls.def
  // whose values could not be converted.
  NameCounts unmodelled_by_name() const;
  NameCounts unconvertible_by_name() const;
  uint64_t apitrace_calls() const { return apitrace_calls_; }
  uint64_t dropped_calls() const { return dropped_calls_; }
  uint64_t unmodelled_calls() const { return unmodelled_calls_; }
  uint64_t fake_calls() const { return fake_calls_; }
  uint64_t incomplete_calls() const { return incomplete_calls_; }
  uint64_t data_blocks() const;
  uint64_t data_bytes() const;
  std::vector<Note> notes() const override;

 private:
  struct PerName {
    uint64_t calls = 0, dropped = 0, unmodelled = 0, unconvertible = 0;
  };
  struct Size {
    int64_t w = 0, h = 0;
    bool operator==(const Size&) const = default;
  };

  void pump();
  void handle(const apitrace::RawCall& raw);
  std::vector<Call>& sink() { return awaiting_size_ ? hold_ : queue_; }
  void emit(Call&& call);
  void after_emit();
  void on_make_current(const apitrace::RawCall& raw);
  void begin_implicit_drawable(const apitrace::RawCall& raw);
  bool needs_drawable(const apitrace::RawCall& raw);
  void on_viewport(std::vector<Call>& dst, size_t at);
  void resolve_window();
  void emit_window(Size s);
  PerName& per_name(uint32_t sig_id);
  NameCounts collect(uint64_t PerName::*field) const;

  std::string path_;
  std::unique_ptr<apitrace::Parser> parser_;
  std::unique_ptr<apitrace::GlMapper> mapper_;
  std::vector<Call> queue_;     // ready for next(), from queue_head_ on
  size_t queue_head_ = 0;
  std::vector<Call> hold_;      // waiting for the window size
  std::vector<PerName> per_sig_;
  std::optional<TraceError> error_;
  bool finished_ = false;

  // Window state (see the header note).
  std::map<uint64_t, Size> drawables_;
  std::optional<uint64_t> current_drawable_;
  std::optional<Size> window_;  // last `window` emitted
  bool awaiting_size_ = false;
  bool seen_make_current_ = false;
  std::optional<uint64_t> implicit_at_;  // offset of the first call, when no make-current came first
  static constexpr uint64_t kImplicitDrawable = UINT64_MAX;
  uint64_t hold_bytes_ = 0;
  size_t hold_counted_ = 0;  // hold_[0, hold_counted_) are in hold_bytes_

  uint64_t apitrace_calls_ = 0, dropped_calls_ = 0, unmodelled_calls_ = 0;
  uint64_t fake_calls_ = 0, incomplete_calls_ = 0;
};

// The same reader as a plain TraceReader (what open_trace hands out).
std::unique_ptr<TraceReader> open_apitrace(const std::string& path);

}  // namespace gfx::trace
