// What a replay noticed but could still run through: GL errors (the call is
// ignored, as GL ignores it) and calls or state that gfxsim does not model
// (so a frame may differ from a real GL's). Each kind is counted, and named
// on stderr the first time it happens, with where it happened, so that a
// user knows exactly why a frame may differ. The counts go into the report.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>

namespace gfx {

class Diagnostics {
 public:
  struct Entry {
    uint64_t count = 0;
    std::string first_at;  // "FILE:LINE" of the first occurrence
  };

  explicit Diagnostics(std::ostream* warnings = nullptr) : out_(warnings) {}
  void set_stream(std::ostream* warnings) { out_ = warnings; }

  // A GL error such as "GL_INVALID_ENUM: glEnable(0x1234)".
  void gl_error(const std::string& what, const std::string& where);
  // Something that changes the image and is not modelled, e.g. "glFogf".
  void unmodelled(const std::string& what, const std::string& where);
  // Something the replay inferred that the trace did not say (e.g. the
  // window size of a trace without a make-current).
  void inferred(const std::string& what, const std::string& where);

  const std::map<std::string, Entry>& gl_errors() const { return gl_errors_; }
  const std::map<std::string, Entry>& unmodelled() const { return unmodelled_; }
  const std::map<std::string, Entry>& inferred() const { return inferred_; }

 private:
  void note(std::map<std::string, Entry>& m, const char* level, const char* kind, const std::string& what,
            const std::string& where);
  std::ostream* out_;
  std::map<std::string, Entry> gl_errors_;
  std::map<std::string, Entry> unmodelled_;
  std::map<std::string, Entry> inferred_;
};

}  // namespace gfx
