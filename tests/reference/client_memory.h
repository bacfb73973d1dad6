// Client memory of a replayed trace: the bytes of its `data` blocks, the
// client arrays GL points into, and the range checks that keep a real GL
// from reading outside them.
//
// GL dereferences client arrays at draw time, not when glVertexPointer is
// called, so an array keeps a reference to the block that was current when
// its pointer was set, even after a new block with the same id replaces it.
// The checks are conservative: a draw is refused when any enabled array or
// the index list would be read outside its block, even if GL would have
// rejected that draw for another reason. Uses GL's constants, calls no GL
// function, so it is tested without a context.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "call.h"

namespace gfx::ref {

// Bad input found while replaying; the message has no location yet (the
// renderer prefixes the call's place in the trace).
class ReplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Block {
  uint32_t id = 0;
  std::vector<uint8_t> owned;      // empty when borrowing the call's bytes
  const uint8_t* bytes = nullptr;  // start of the block
  size_t size = 0;
  bool contains(const void* p) const {  // [bytes, bytes + size], end included
    const auto* q = static_cast<const uint8_t*>(p);
    return bytes && q >= bytes && q <= bytes + size;
  }
};
using BlockPtr = std::shared_ptr<const Block>;

// A pointer into a block and the block it belongs to (both null for @0).
struct Resolved {
  BlockPtr block;
  const uint8_t* ptr = nullptr;
  size_t available() const { return block ? size_t(block->bytes + block->size - ptr) : 0; }
};

class BlockStore {
 public:
  // Stores a `data` call's bytes, replacing a block with the same id.
  // `borrow`: refer to call.data instead of copying it (call must outlive
  // every use of the block).
  void define(const trace::Call& call, bool borrow);
  // Throws ReplayError for an undefined id or an offset past the block's end.
  Resolved resolve(trace::DataRef ref) const;
  size_t block_count() const { return blocks_.size(); }

 private:
  std::unordered_map<uint32_t, BlockPtr> blocks_;
};

// Names of the client arrays the trace format can point (texture unit 0).
enum class ArrayKind : uint8_t { Vertex, Normal, Color, TexCoord };
inline constexpr size_t kArrayKinds = 4;
const char* array_name(ArrayKind kind);  // "GL_VERTEX_ARRAY", ...

// One client array as GL holds it.
struct ClientArray {
  bool enabled = false;
  int size = 4;            // components; GL_BGRA counts as 4
  uint32_t type = 0x1406;  // GL_FLOAT
  int stride = 0;          // as given: 0 means tightly packed
  BlockPtr block;          // the block `ptr` points into; null with ptr
  const uint8_t* ptr = nullptr;
  bool lost = false;       // GL holds a pointer into no known block
};

// Bytes of one array element of `size` components of GL type `type`, or 0
// when the type is not one a client array can hold.
size_t array_element_bytes(int size, uint32_t type);

// Throws ReplayError unless elements first..last (inclusive) of `array`
// lie inside its block.
void check_array_range(ArrayKind kind, const ClientArray& array, int64_t first, int64_t last);

struct IndexRange {
  uint32_t min = 0, max = 0;
};
// Bytes of one index of type GL_UNSIGNED_BYTE/SHORT/INT; 0 otherwise.
size_t index_bytes(uint32_t type);
// Checks that `count` indices of `type` fit at `at` and returns their
// smallest and largest value (count > 0, index_bytes(type) > 0).
IndexRange scan_indices(const Resolved& at, int64_t count, uint32_t type);

// Bytes glCallLists reads per name for `type`; 0 for an invalid type.
size_t call_lists_bytes(uint32_t type);
// The `n` list names glCallLists reads at `at` (before the list base is
// added), as GL converts them; throws ReplayError when they do not fit.
// n > 0, call_lists_bytes(type) > 0.
std::vector<uint32_t> decode_list_names(const Resolved& at, int64_t n, uint32_t type);

// GL's pixel unpack state (glPixelStore GL_UNPACK_*).
struct PixelUnpack {
  int alignment = 4, row_length = 0, skip_pixels = 0, skip_rows = 0, image_height = 0, skip_images = 0;
};

// Bytes GL reads for a width x height x depth image of `format`/`type`
// under `unpack` (GL 1.5 section 3.6.4, the last row read only as far as
// its last pixel); 0 when the reference does not know the combination or a
// size is not positive.
size_t unpacked_image_bytes(int width, int height, int depth, uint32_t format, uint32_t type,
                            const PixelUnpack& unpack);

// The same with GL's default unpack state (alignment 4, no row length or skips).
size_t tex_image_bytes(int width, int height, uint32_t format, uint32_t type);

}  // namespace gfx::ref
