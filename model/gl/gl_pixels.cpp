// The GL front end: the raster position, bitmaps, pixel rectangles
// (glDrawPixels, glCopyPixels, glReadPixels), pixel storage, transfer, maps
// and zoom, and the accumulation buffer.
#include "gl_frontend.h"
#include "gl_frontend_internal.h"

namespace gfx {

using trace::Call;

void GlFrontEnd::pixel_call(const Call& c) { unmodelled(c, std::string(trace::call_info(c.id).name)); }

}  // namespace gfx
