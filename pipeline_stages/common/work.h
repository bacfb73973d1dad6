// What flows through the FIFOs of the timed pipeline: one item type for all
// of them, so that clears, presents and resizes travel in order with the
// primitives and blocks they follow.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "common/commands.h"
#include "common/primitive.h"
#include "fragment/fragment_core.h"
#include "setup/setup_core.h"

namespace gfx {

// A draw as the CPU left it in memory: the command, its array bindings
// pointing into the vertex heap, the indices, and where the bytes are.
struct DrawWork {
  DrawCommand cmd;  // cmd.arrays points to `arrays`, cmd.indices into `indices`
  ArrayBindings arrays;
  std::vector<uint32_t> indices;
  uint64_t heap_begin = 0, heap_end = 0;  // vertex heap bytes this draw uses
  uint64_t index_addr = 0;                // indices in memory (index_bytes each)
  struct Stream {
    uint64_t addr;
    uint32_t element_bytes, stride;
  };
  std::vector<Stream> streams;  // enabled arrays as stored in memory
  uint64_t sequence = 0;
};

enum class WorkKind : uint8_t { Draw, Primitives, Windows, Setups, Blocks, Clear, Present, Resize, Sync, End };

// A 4x4 block and the primitive it belongs to.
struct BlockWork {
  uint32_t primitive;  // index into Work::setups
  FragmentBlock block;
};

struct Work {
  WorkKind kind = WorkKind::End;
  std::shared_ptr<const RenderState> state;
  std::shared_ptr<DrawWork> draw;
  std::vector<Primitive> primitives;
  std::vector<WindowPrimitive> windows;
  std::shared_ptr<const std::vector<SetupTriangle>> setups;  // shared by the block batches cut from them
  std::vector<BlockWork> blocks;
  ClearCommand clear;
  int width = 0, height = 0;  // Resize
  uint64_t frame = 0;         // Present: the frame it ends
  uint64_t ring_addr = 0;     // where its packet is in the command ring
  uint32_t packet_bytes = 0;

  bool is_marker() const { return kind >= WorkKind::Clear; }
};

}  // namespace gfx
