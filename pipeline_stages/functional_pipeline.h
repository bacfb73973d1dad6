// The functional pipeline: every stage's core chained in order, on real
// data, with no notion of time. It makes the frames; the SystemC units add
// time around the same cores.
//
//   vertex fetch -> vertex (T&L) -> assembly -> clip -> setup -> raster
//   -> fragment depth -> depth test -> fragment colour -> ROP
//
// Work a scene does not need is skipped: vertices of an indexed draw are
// transformed once each (a post-transform cache over the draw's index
// range), culled and zero-area triangles die at setup, empty tiles are
// never visited, depth is neither read nor written with the test off, and
// colour is computed only for fragments that passed the depth test.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "assembly/primitive_assembly.h"
#include "clip/clip_core.h"
#include "common/commands.h"
#include "common/surface.h"
#include "depth/depth_core.h"
#include "fragment/fragment_core.h"
#include "raster/raster_core.h"
#include "rop/rop_core.h"
#include "setup/setup_core.h"
#include "vertex/vertex_core.h"

namespace gfx {

struct VertexStats {
  uint64_t draws = 0;
  uint64_t vertices_in = 0;        // vertex positions in draws
  uint64_t vertices_shaded = 0;    // transformed and lit (after cache)
  uint64_t lights_evaluated = 0;   // vertex x light evaluations
};

struct AssemblyStats {
  uint64_t triangles = 0, lines = 0, points = 0;
};

struct ClearStats {
  uint64_t clears = 0;
  uint64_t color_pixels = 0, depth_pixels = 0;
};

struct PipelineStats {
  VertexStats vertex;
  AssemblyStats assembly;
  ClipStats clip;
  SetupStats setup;
  RasterStats raster;
  FragmentStats fragment;
  DepthStats depth;
  RopStats rop;
  ClearStats clear;
};

class FunctionalPipeline : public PipelineSink {
 public:
  using FrameCallback = std::function<void(const ColorSurface& frame, uint64_t index)>;

  struct Options {
    FillConvention fill = FillConvention::BottomLeft;
    float guard_band = 1.0f;  // 1: clip x/y exactly at the viewport, as Mesa
    bool geometry_only = false;  // stop after setup: no rasterization (trace statistics)
  };
  // Called for every triangle that leaves setup, before rasterization.
  using TriangleObserver = std::function<void(const SetupTriangle&)>;
  FunctionalPipeline() : FunctionalPipeline(Options{}) {}
  explicit FunctionalPipeline(const Options& options);

  void set_frame_callback(FrameCallback cb) { on_frame_ = std::move(cb); }
  void set_triangle_observer(TriangleObserver cb) { on_triangle_ = std::move(cb); }

  void resize(int width, int height) override;
  void clear(const ClearCommand& c) override;
  void draw(const DrawCommand& d) override;
  void present() override;

  PipelineStats stats() const;
  uint64_t frames() const { return frames_; }
  const ColorSurface& color() const { return color_; }
  const DepthSurface& depth() const { return depth_; }

 private:
  void bind_state(const std::shared_ptr<const RenderState>& s);
  void shade_vertices(const DrawCommand& d);
  void draw_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                     const ClipVertex& provoking, uint8_t edge_mask);
  void draw_line(const ClipVertex& a, const ClipVertex& b, const ClipVertex& provoking);
  void draw_point(const ClipVertex& a);
  void rasterize(const SetupTriangle& t);
  void emit_block(const SetupTriangle& t, int x, int y, CoverageMask mask);
  GLenum polygon_mode(bool front) const;

  Options options_;
  std::shared_ptr<const RenderState> state_;
  PixelRect draw_rect_;  // viewport, scissor and surface: where triangles land
  PixelRect wide_rect_;  // scissor and surface: wide lines and points may leave the viewport
  VertexCore vertex_;
  ClipCore clip_;
  SetupCore setup_;
  RasterCore raster_;
  FragmentCore fragment_;
  DepthCore depth_test_;
  RopCore rop_;

  // Per draw: shaded vertex of each draw position (via the index cache).
  std::vector<ClipVertex> shaded_;
  std::vector<uint32_t> slot_of_position_;
  std::vector<int32_t> slot_of_index_;

  std::vector<uint8_t> color_bytes_;
  std::vector<uint32_t> depth_words_;
  ColorSurface color_;
  DepthSurface depth_;
  uint64_t frames_ = 0;
  FrameCallback on_frame_;
  TriangleObserver on_triangle_;
  VertexStats vstats_;
  AssemblyStats astats_;
  ClearStats cstats_;
};

}  // namespace gfx
