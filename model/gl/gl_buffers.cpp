// The GL front end: vertex data beyond the GL 1.1 arrays: secondary colour,
// fog coordinate and edge flag attributes and arrays, glMultiDrawArrays,
// client attribute stacks, and GL 1.5 buffer objects.
#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Call;

void GlFrontEnd::vertex_data_call(const Call& c) { unmodelled(c, std::string(trace::call_info(c.id).name)); }

}  // namespace gfx
