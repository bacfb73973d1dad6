// Pieces of the GL front end shared by its source files.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "assembly/primitive_assembly.h"
#include "call.h"
#include "common/vertex.h"
#include "gl_frontend.h"

namespace gfx {

// A data block of the trace: client memory that array pointers refer to.
struct GlFrontEnd::Block {
  trace::ElemType type;
  std::vector<uint8_t> bytes;
};

// glXxxPointer state: the block it points into is the one current when the
// pointer was set (GL dereferences the pointer at draw time, and the trace
// may replace the block by id later).
struct GlFrontEnd::ArrayPointer {
  bool enabled = false;
  int size = 4;
  GLenum type = GL_FLOAT;
  int stride = 0;
  std::shared_ptr<const Block> block;  // null for a null pointer
  uint32_t offset = 0;
};

// A display-list entry: a call to replay, or a draw whose client-array
// vertices were dereferenced at compile time.
struct GlFrontEnd::ListItem {
  trace::Call call;
  GLenum mode = GL_POINTS;
  std::shared_ptr<const std::vector<InputVertex>> vertices;  // set for captured draws
};

// What glPushAttrib saved.
struct GlFrontEnd::AttribFrame {
  GLbitfield mask;
  RenderState state;
  InputVertex current;
  GLenum matrix_mode;
  Vec4 clear_color;
  double clear_depth;
  uint32_t list_base;
};

// Kind of a call, from its name: attribute calls share one code path.
enum class CallClass : uint8_t { Other, Vertex, Normal, Color, TexCoord, Rect };
struct CallShape {
  CallClass cls = CallClass::Other;
  int components = 0;
};
const CallShape& call_shape(trace::CallId id);

// A GL enum's name, or 0xHEX when it has none.
std::string enum_text(uint32_t value);

// GL's conversion of an integer colour/normal component (normalised) or of a
// position/texture coordinate (plain).
float arg_to_float(const trace::Arg& a, bool normalized);

}  // namespace gfx
