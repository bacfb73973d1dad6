#include "apitrace_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>

#include "apitrace_gl.h"
#include "apitrace_parser.h"

namespace gfx::trace {
namespace {

using apitrace::Outcome;
using apitrace::RawCall;

// glretrace's first size for a drawable it has not seen sized yet.
constexpr int64_t kDefaultDrawable = 32;
// Bounds on the calls held back while waiting for a drawable's size.
constexpr size_t kMaxHeldCalls = 1u << 16;
constexpr uint64_t kMaxHeldBytes = 64ull << 20;
// Bound on remembered drawables (each make-current to a new one adds one).
constexpr size_t kMaxDrawables = 4096;
// gfxsim's largest window side (traces/FORMAT.md).
constexpr int64_t kMaxWindow = 16384;

Call window_call(int64_t w, int64_t h) {
  return make_call(CallId::window, {static_cast<double>(w), static_cast<double>(h)});
}

Call unmodelled_call(const std::string& name, uint64_t pos) {
  Call c;
  c.id = CallId::unmodelled;
  c.data.assign(name.begin(), name.end());
  c.source_pos = pos;
  return c;
}

}  // namespace

bool is_apitrace(const uint8_t* b, size_t n) {
  if (n < 2 || b[0] != 'a' || b[1] != 't') return false;
  if (n < 6) return true;  // too short to tell more; the reader will say what is wrong
  const uint32_t len = static_cast<uint32_t>(b[2]) | (static_cast<uint32_t>(b[3]) << 8) |
                       (static_cast<uint32_t>(b[4]) << 16) | (static_cast<uint32_t>(b[5]) << 24);
  return len != 0;
}

ApitraceReader::ApitraceReader(const std::string& path)
    : path_(path), parser_(std::make_unique<apitrace::Parser>(path)),
      mapper_(std::make_unique<apitrace::GlMapper>()) {}

ApitraceReader::~ApitraceReader() = default;

uint64_t ApitraceReader::bytes_consumed() const { return parser_->stream().file_bytes_consumed(); }
uint64_t ApitraceReader::file_size() const { return parser_->stream().file_size(); }
uint64_t ApitraceReader::stream_bytes_consumed() const { return parser_->stream().offset(); }
uint64_t ApitraceReader::version() const { return parser_->version(); }
const std::map<std::string, std::string>& ApitraceReader::properties() const { return parser_->properties(); }
uint64_t ApitraceReader::data_blocks() const { return mapper_->data_blocks(); }
uint64_t ApitraceReader::data_bytes() const { return mapper_->data_bytes(); }

bool ApitraceReader::next(Call& out) {
  while (queue_head_ == queue_.size()) {
    queue_.clear();  // keeps its capacity: no allocation per call
    queue_head_ = 0;
    if (error_) {
      TraceError e = *error_;
      error_.reset();
      finished_ = true;
      throw e;
    }
    if (finished_) return false;
    pump();
  }
  out = std::move(queue_[queue_head_++]);
  return true;
}

// Reads one apitrace call (or the end, or an error) and queues its calls.
void ApitraceReader::pump() {
  const RawCall* raw = nullptr;
  try {
    raw = parser_->next();
  } catch (const TraceError& e) {
    error_ = e;
  }
  if (!raw) {
    // End or error: what was held back goes out first.
    if (awaiting_size_) resolve_window();
    if (!error_) finished_ = true;
    return;
  }
  handle(*raw);
}

ApitraceReader::PerName& ApitraceReader::per_name(uint32_t sig_id) {
  if (sig_id >= per_sig_.size()) per_sig_.resize(sig_id + 1);
  return per_sig_[sig_id];
}

void ApitraceReader::handle(const RawCall& raw) {
  PerName& counts = per_name(raw.sig->id);
  ++counts.calls;
  ++apitrace_calls_;
  if (raw.fake) ++fake_calls_;
  if (raw.incomplete) ++incomplete_calls_;

  if (!seen_make_current_ && needs_drawable(raw)) begin_implicit_drawable(raw);
  std::vector<Call>& dst = sink();
  const size_t mark = dst.size();
  const Outcome outcome = mapper_->convert(raw, dst);
  switch (outcome) {
    case Outcome::Emitted:
      for (size_t k = mark; k < dst.size(); ++k)
        if (dst[k].id == CallId::glViewport) {
          on_viewport(dst, k);
          break;  // (dst may now be another vector; one viewport per call)
        }
      after_emit();
      return;
    case Outcome::Dropped:
      ++counts.dropped;
      ++dropped_calls_;
      return;
    case Outcome::MakeCurrent:
      if (mapper_->binds_context(raw)) {
        on_make_current(raw);
      } else {
        if (awaiting_size_) resolve_window();  // the released drawable keeps its size
        current_drawable_.reset();  // a release changes nothing on screen
        ++counts.dropped;
        ++dropped_calls_;
      }
      return;
    case Outcome::NeedsShaders:
      if (awaiting_size_) resolve_window();
      error_ = TraceError(fmt::format(
          "{}: offset {}: error: {} (call {} of the trace) draws with shaders (OpenGL 2.0 or the ARB program "
          "extensions); gfxsim models OpenGL 1.x fixed function only (offset in the uncompressed stream)",
          path_, raw.offset, raw.sig->name, apitrace_calls_ - 1));
      finished_ = true;
      return;
    case Outcome::Swap: {
      if (awaiting_size_) resolve_window();
      Call present = make_call(CallId::present);
      present.source_pos = raw.offset;
      emit(std::move(present));
      return;
    }
    case Outcome::ArgumentShape: case Outcome::UnresolvedPointer:
      ++counts.unconvertible;
      [[fallthrough]];
    case Outcome::NotInTable:
      ++counts.unmodelled;
      ++unmodelled_calls_;
      emit(unmodelled_call(raw.sig->name, raw.offset));
      return;
  }
}

void ApitraceReader::emit(Call&& call) {
  sink().push_back(std::move(call));
  after_emit();
}

// Held calls are bounded: past the limits the window is resolved as it is.
void ApitraceReader::after_emit() {
  if (!awaiting_size_) return;
  for (; hold_counted_ < hold_.size(); ++hold_counted_) hold_bytes_ += sizeof(Call) + hold_[hold_counted_].data.size();
  if (hold_.size() >= kMaxHeldCalls || hold_bytes_ >= kMaxHeldBytes) resolve_window();
}

// Calls that draw, clear, size or show the drawable: the first of them
// before any make-current begins the implicit one.
bool ApitraceReader::needs_drawable(const RawCall& raw) {
  const apitrace::GlRule& r = mapper_->rule(raw);
  if (r.cls == apitrace::GlClass::Swap) return true;
  if (r.cls != apitrace::GlClass::Modelled) return false;
  switch (r.id) {
    case CallId::glViewport: case CallId::glClear: case CallId::glBegin: case CallId::glDrawArrays:
    case CallId::glDrawElements: case CallId::glDrawRangeElements: case CallId::glMultiDrawArrays:
    case CallId::glCallList: case CallId::glCallLists: case CallId::glBitmap: case CallId::glDrawPixels:
    case CallId::glCopyPixels: case CallId::glAccum: case CallId::glEvalMesh1: case CallId::glEvalMesh2:
    case CallId::glRectf: case CallId::glRecti: case CallId::glRectd: case CallId::glRects:
    case CallId::glRectfv: case CallId::glRectiv: case CallId::glRectdv: case CallId::glRectsv:
      return true;
    default:
      return false;
  }
}

// A trace cut from the middle of a program (apitrace trim --frames) has no
// make-current before its first GL call. glretrace then draws into its
// default drawable, grown by glViewport as always; so does this reader, and
// says so once.
void ApitraceReader::begin_implicit_drawable(const RawCall& raw) {
  seen_make_current_ = true;
  current_drawable_ = kImplicitDrawable;
  drawables_[kImplicitDrawable] = Size{kDefaultDrawable, kDefaultDrawable};
  awaiting_size_ = true;
  implicit_at_ = raw.offset;
}

std::vector<TraceReader::Note> ApitraceReader::notes() const {
  if (!implicit_at_) return {};
  return {{fmt::format("{}: offset {}", path_, *implicit_at_),
           fmt::format("no make-current before the first GL call (a trace cut from the middle of a program?): "
                       "drawing into a default window as glretrace does, {}x{} grown to every glViewport",
                       kDefaultDrawable, kDefaultDrawable)}};
}

void ApitraceReader::on_make_current(const RawCall& raw) {
  seen_make_current_ = true;
  if (awaiting_size_) resolve_window();
  const uint64_t drawable = mapper_->drawable_of(raw);
  current_drawable_ = drawable;
  auto it = drawables_.find(drawable);
  if (it != drawables_.end()) {
    if (window_ != it->second) emit_window(it->second);
    return;
  }
  if (drawables_.size() >= kMaxDrawables) drawables_.clear();
  drawables_[drawable] = Size{kDefaultDrawable, kDefaultDrawable};
  awaiting_size_ = true;
}

// glretrace's rule: the drawable grows to cover every non-empty viewport
// (up to gfxsim's largest window, which is also llvmpipe's largest viewport).
void ApitraceReader::on_viewport(std::vector<Call>& dst, size_t at) {
  if (!current_drawable_) return;
  const Call& vp = dst[at];
  // GLint range first, so that the sums cannot overflow.
  const auto gl_int = [](int64_t v) { return std::clamp<int64_t>(v, INT32_MIN, INT32_MAX); };
  const int64_t w = gl_int(vp[2].as_int()), h = gl_int(vp[3].as_int());
  const int64_t right = std::min(gl_int(vp[0].as_int()) + std::min(w, kMaxWindow), kMaxWindow);
  const int64_t top = std::min(gl_int(vp[1].as_int()) + std::min(h, kMaxWindow), kMaxWindow);
  if (w <= 0 || h <= 0 || right <= 0 || top <= 0) return;
  Size& s = drawables_[*current_drawable_];
  const Size grown{std::max(s.w, right), std::max(s.h, top)};
  s = grown;
  if (awaiting_size_) {
    resolve_window();
  } else if (window_ != grown) {
    window_ = grown;
    dst.insert(dst.begin() + static_cast<std::ptrdiff_t>(at), window_call(grown.w, grown.h));
  }
}

void ApitraceReader::resolve_window() {
  awaiting_size_ = false;
  Size s{kDefaultDrawable, kDefaultDrawable};
  if (current_drawable_) {
    auto it = drawables_.find(*current_drawable_);
    if (it != drawables_.end()) s = it->second;
  }
  if (window_ != s) emit_window(s);
  for (Call& c : hold_) queue_.push_back(std::move(c));
  hold_.clear();
  hold_bytes_ = 0;
  hold_counted_ = 0;
}

void ApitraceReader::emit_window(Size s) {
  window_ = s;
  queue_.push_back(window_call(s.w, s.h));
}

NameCounts ApitraceReader::collect(uint64_t PerName::*field) const {
  NameCounts out;
  for (const auto& sig : parser_->functions()) {
    if (sig.id >= per_sig_.size()) continue;
    const uint64_t n = per_sig_[sig.id].*field;
    if (n) out[sig.name] += n;
  }
  return out;
}

NameCounts ApitraceReader::calls_by_name() const { return collect(&PerName::calls); }
NameCounts ApitraceReader::dropped_by_name() const { return collect(&PerName::dropped); }
NameCounts ApitraceReader::unmodelled_by_name() const { return collect(&PerName::unmodelled); }
NameCounts ApitraceReader::unconvertible_by_name() const { return collect(&PerName::unconvertible); }

std::unique_ptr<TraceReader> open_apitrace(const std::string& path) {
  return std::make_unique<ApitraceReader>(path);
}

}  // namespace gfx::trace
