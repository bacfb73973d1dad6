// The functional pipeline: every stage chained in order, on real data, with
// no notion of time. It makes the frames; the SystemC units put FIFOs and
// time between the same stages.
//
//   vertex stage (fetch, T&L, assembly) -> clip stage -> setup -> raster
//   -> depth test (early depth) -> fragment colour -> ROP
//
// Work a scene does not need is skipped: vertices of an indexed draw are
// transformed once each, culled and zero-area triangles die at setup, empty
// tiles are never visited, depth is neither read nor written with the test
// off, and colour is computed only for fragments that passed the depth test
// (early depth: without alpha test or texturing nothing later can discard a
// fragment, so the order cannot change the image).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "clip/clip_stage.h"
#include "common/commands.h"
#include "common/surface.h"
#include "depth/depth_core.h"
#include "fragment/fragment_core.h"
#include "aa/aa_stage.h"
#include "raster/raster_engine.h"
#include "rop/clear_core.h"
#include "rop/rop_core.h"
#include "setup/setup_stage.h"
#include "vertex/vertex_stage.h"

namespace gfx {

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
  AaStats aa;  // only reported when an antialiasing mode is on
};

struct PipelineOptions {
  FillConvention fill = FillConvention::BottomLeft;
  RasterOptions raster;  // traversal algorithm, line rule, small table (raster_engine.h)
  AaOptions aa;
  float guard_band = 1.0f;     // 1: clip x/y exactly at the viewport, as Mesa
  bool geometry_only = false;  // stop after setup: no rasterization (trace statistics)
};

// One 4x4 block through early depth, colour and ROP.
void process_block(const SetupTriangle& t, int x, int y, CoverageMask mask, DepthCore& depth,
                   FragmentCore& fragment, RopCore& rop, const ColorSurface& color, const DepthSurface& z);

class FunctionalPipeline : public PipelineSink {
 public:
  using FrameCallback = std::function<void(const ColorSurface& frame, uint64_t index)>;
  // Called for every primitive that leaves setup, before rasterization.
  using TriangleObserver = std::function<void(const SetupTriangle&)>;
  using Options = PipelineOptions;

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
  const RasterEngine& raster_engine() const { return raster_; }

 private:
  void bind_state(const std::shared_ptr<const RenderState>& s);

  Options options_;
  std::shared_ptr<const RenderState> state_;
  VertexStage vertex_;
  ClipStage clip_;
  SetupStage setup_;
  RasterEngine raster_;
  AaStage aa_;
  FragmentCore fragment_;
  DepthCore depth_test_;
  RopCore rop_;
  ClearStats cstats_;

  std::vector<uint8_t> color_bytes_;
  std::vector<uint32_t> depth_words_;
  ColorSurface color_;
  DepthSurface depth_;
  uint64_t frames_ = 0;
  FrameCallback on_frame_;
  TriangleObserver on_triangle_;
};

}  // namespace gfx
