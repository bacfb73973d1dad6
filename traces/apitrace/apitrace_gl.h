// Turns one apitrace call into gfxsim calls (see apitrace_reader.h for the
// rules). A GL call of calls.def takes its arguments from apitrace's values
// in order, arrays flattened, typed by the call's signature letters; client
// memory that apitrace recorded as a blob becomes a `data` block referenced
// as @ID+0. Window-system calls are classified for the reader, which owns the
// window-size logic.
//
// Data block ids: one id per pointer slot (call and argument; for
// glTexCoordPointer also the client active texture unit), reused by every
// blob of that slot. A block replaces the previous one of its id
// (traces/FORMAT.md), and the pointer state that referred to the old block
// is replaced by the same call, so a consumer that keeps blocks by id needs
// memory for the live blocks only, however long the trace. (Display lists
// need no old blocks either: GL dereferences client arrays when a draw is
// compiled, and gl*Pointer calls are not compiled.)
#pragma once

#include <cstdint>
#include <map>
#include <string_view>
#include <vector>

#include "apitrace_parser.h"
#include "call.h"

namespace gfx::trace::apitrace {

enum class GlClass : uint8_t {
  Modelled,     // in calls.def
  MakeCurrent,  // glXMakeCurrent, eglMakeCurrent, ...
  Swap,         // glXSwapBuffers, eglSwapBuffers, ...
  Dropped,      // cannot change the image: queries, context/visual set-up
  Shaders,      // draws with shaders (GL 2.0 and later): the trace is refused
  Unmodelled,   // would or might change the image; not in calls.def
};

// How a call name is treated; decided once per name.
struct GlRule {
  GlClass cls = GlClass::Unmodelled;
  CallId id = CallId::unmodelled;
  int8_t drawable_arg = -1;  // MakeCurrent: the drawable (-1: none recorded)
  int8_t context_arg = -1;   // MakeCurrent: the context (null = release)
};
GlRule classify_gl_name(std::string_view name);

enum class Outcome : uint8_t {
  Emitted,            // calls appended to `out`
  Dropped,
  NotInTable,         // unmodelled: not in calls.def
  ArgumentShape,      // unmodelled: the values do not fit calls.def's signature
  UnresolvedPointer,  // unmodelled: client memory recorded only as an address
  MakeCurrent,
  Swap,
  NeedsShaders,       // a call that makes drawing use shaders
};

class GlMapper {
 public:
  // Appends the calls for `raw` (data blocks first) to `out`.
  Outcome convert(const RawCall& raw, std::vector<Call>& out);

  const GlRule& rule(const RawCall& raw);
  // MakeCurrent: whether a context is bound, and the drawable's handle.
  bool binds_context(const RawCall& raw);
  // Watches glClientActiveTexture, which picks glTexCoordPointer's slot.
  void observe_texture_unit(const RawCall& raw);
  uint64_t drawable_of(const RawCall& raw);

  uint64_t data_blocks() const { return data_blocks_; }
  uint64_t data_bytes() const { return data_bytes_; }

 private:
  Outcome convert_modelled(const RawCall& raw, CallId id, std::vector<Call>& out);

  std::vector<GlRule> rules_;       // by function signature id
  std::vector<uint8_t> have_rule_;
  uint32_t slot_id(CallId id, size_t arg);

  std::vector<const Value*> leaves_;
  std::map<uint64_t, uint32_t> slots_;
  uint32_t client_texture_unit_ = 0;
  uint64_t data_blocks_ = 0;
  uint64_t data_bytes_ = 0;
};

}  // namespace gfx::trace::apitrace
