// The commands the GL front end (the driver running on the CPU) hands to the
// graphics hardware: resize, clear, draw, present. A draw references its
// vertex arrays and indices through memory the front end keeps alive until
// the command has been consumed.
#pragma once

#include <GL/gl.h>

#include <cstdint>
#include <memory>

#include "common/render_state.h"
#include "vertex/vertex_fetch.h"

namespace gfx {

struct DrawCommand {
  std::shared_ptr<const RenderState> state;
  GLenum mode = GL_TRIANGLES;
  const ArrayBindings* arrays = nullptr;
  uint32_t first = 0;   // sequential draws: vertices first .. first + count - 1
  uint32_t count = 0;   // vertices (or indices) in the draw
  const uint32_t* indices = nullptr;  // indexed draws: `count` indices
  uint32_t index_bytes = 0;           // 1, 2 or 4: as recorded (for bandwidth)
  uint32_t min_index = 0, max_index = 0;  // range of indices (validated)
  bool immediate = false;             // vertices came from glBegin/glEnd
};

struct ClearCommand {
  std::shared_ptr<const RenderState> state;  // scissor, colour and depth masks
  GLbitfield mask = 0;
  Vec4 color;       // clamped to [0, 1]
  double depth = 1; // clamped to [0, 1]
};

class PipelineSink {
 public:
  virtual ~PipelineSink() = default;
  virtual void resize(int width, int height) = 0;
  virtual void clear(const ClearCommand& c) = 0;
  virtual void draw(const DrawCommand& d) = 0;
  virtual void present() = 0;
};

}  // namespace gfx
