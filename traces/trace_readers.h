// Internal to traces/: the concrete readers open_trace picks from, and the
// "did you mean" helper their error messages use.
#pragma once

#include <memory>
#include <string_view>

#include "file_source.h"
#include "trace_io.h"

namespace gfx::trace {

// Each takes a source positioned at the start of the file (its first bytes
// already checked by open_trace) and reads the header; throws TraceError.
std::unique_ptr<TraceReader> make_text_reader(std::unique_ptr<FileSource> src);
std::unique_ptr<TraceReader> make_binary_reader(std::unique_ptr<FileSource> src);

enum class NameKind { Call, Enum, Bit };
// The known name closest to `word` by edit distance, or empty when none is
// close enough to be a likely typo.
std::string_view nearest_name(std::string_view word, NameKind kind);

}  // namespace gfx::trace
