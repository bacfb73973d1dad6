#include "gl_call_groups.h"

#include <array>
#include <string_view>

namespace gfx {
namespace {

using trace::CallId;

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

CallGroup group_by_name(std::string_view n) {
  // Colour index mode and queries: no effect on an RGBA visual.
  if (starts_with(n, "glIndex") || n == "glClearIndex" || n == "glBeginQuery" || n == "glEndQuery" ||
      n == "glDeleteQueries" || n == "glSampleCoverage" || n == "glLockArraysEXT" || n == "glUnlockArraysEXT" ||
      n == "glFlush" || n == "glFinish" || n == "glHint")
    return CallGroup::NoEffect;
  if (starts_with(n, "glStencil") || n == "glClearStencil" || n == "glLogicOp" || n == "glBlendFuncSeparate" ||
      n == "glBlendEquationSeparate" || (starts_with(n, "glFog") && !starts_with(n, "glFogCoord")) ||
      n == "glDrawBuffer" || n == "glReadBuffer")
    return CallGroup::FragmentState;
  if (n == "glLineStipple" || n == "glPolygonStipple" || n == "glClipPlane" || starts_with(n, "glPointParameter") ||
      n == "glPolygonOffset")
    return CallGroup::RasterState;
  if (starts_with(n, "glRasterPos") || starts_with(n, "glWindowPos") || n == "glBitmap" || n == "glDrawPixels" ||
      n == "glCopyPixels" || n == "glReadPixels" || starts_with(n, "glPixel") || n == "glAccum" || n == "glClearAccum")
    return CallGroup::Pixels;
  if ((starts_with(n, "glMap") && !starts_with(n, "glMapBuffer")) || starts_with(n, "glEval") || n == "glRenderMode" ||
      n == "glSelectBuffer" || n == "glFeedbackBuffer" || n == "glInitNames" || n == "glLoadName" ||
      n == "glPushName" || n == "glPopName" || n == "glPassThrough")
    return CallGroup::Eval;
  if (starts_with(n, "glSecondaryColor") || starts_with(n, "glFogCoord") || starts_with(n, "glEdgeFlag") ||
      n == "glMultiDrawArrays" || n == "glPushClientAttrib" || n == "glPopClientAttrib" || n == "glBindBuffer" ||
      n == "glDeleteBuffers" || n == "glBufferData" || n == "glBufferSubData" || n == "glMapBuffer" ||
      n == "glUnmapBuffer")
    return CallGroup::VertexData;
  if ((starts_with(n, "glTex") && !starts_with(n, "glTexCoord")) || starts_with(n, "glCopyTex") ||
      starts_with(n, "glCompressedTex") || n == "glBindTexture" || n == "glDeleteTextures" ||
      n == "glPrioritizeTextures" || n == "glActiveTexture" || n == "glClientActiveTexture" ||
      starts_with(n, "glMultiTexCoord"))
    return CallGroup::Texture;
  return CallGroup::Core;
}

}  // namespace

CallGroup call_group(CallId id) {
  static const auto table = [] {
    std::array<CallGroup, trace::kCallCount> t{};
    for (size_t k = 0; k < trace::kCallCount; ++k) t[k] = group_by_name(trace::call_info(static_cast<CallId>(k)).name);
    return t;
  }();
  return table[static_cast<size_t>(id)];
}

}  // namespace gfx
