#include "diagnostics.h"

#include <ostream>

namespace gfx {

void Diagnostics::note(std::map<std::string, Entry>& m, const char* level, const char* kind, const std::string& what,
                       const std::string& where) {
  Entry& e = m[what];
  if (e.count++ == 0) {
    e.first_at = where;
    if (out_) *out_ << where << ": " << level << ": " << kind << what << " (reported once; in the report)\n";
  }
}

void Diagnostics::gl_error(const std::string& what, const std::string& where) {
  note(gl_errors_, "warning", "GL error, call ignored: ", what, where);
}

void Diagnostics::unmodelled(const std::string& what, const std::string& where) {
  note(unmodelled_, "warning", "not modelled, the frame may differ from a real GL: ", what, where);
}

void Diagnostics::inferred(const std::string& what, const std::string& where) {
  note(inferred_, "note", "", what, where);
}

}  // namespace gfx
