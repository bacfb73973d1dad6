#include "functional_pipeline.h"

#include "common/draw_rects.h"
#include "common/fp_env.h"

namespace gfx {

void process_block(const SetupTriangle& t, int x, int y, CoverageMask mask, DepthCore& depth,
                   FragmentCore& fragment, RopCore& rop, const ColorSurface& color, const DepthSurface& z) {
  FragmentBlock b;
  b.x = x;
  b.y = y;
  b.mask = mask;
  if (depth.active()) {
    fragment.compute_depth(t, b);
    depth.test(b, z);
    if (b.mask == 0) return;
  }
  fragment.shade(t, b);
  rop.write(b, color);
}

FunctionalPipeline::FunctionalPipeline(const Options& options) : options_(options) {
  setup_.core().set_fill_convention(options.fill);
  raster_.configure(options.raster, options.fill);
  aa_.configure(options.aa);
  setup_.core().set_conservative_bounds(aa_.active());
}

void FunctionalPipeline::resize(int width, int height) {
  color_bytes_.assign(static_cast<size_t>(width) * height * 4, 0);
  depth_words_.assign(static_cast<size_t>(width) * height, kDepthMax);
  color_ = {width, height, static_cast<size_t>(width) * 4, color_bytes_.data()};
  depth_ = {width, height, static_cast<size_t>(width), depth_words_.data()};
  state_.reset();  // the draw rectangles depend on the surface size
  aa_.resize(width, height);
}

void FunctionalPipeline::bind_state(const std::shared_ptr<const RenderState>& s) {
  if (s == state_) return;
  state_ = s;
  vertex_.bind(*s);
  clip_.bind(*s, color_.height, options_.guard_band);
  setup_.bind(*s, triangle_rect(*s, color_.width, color_.height), scissor_rect(s->raster, color_.width, color_.height));
  depth_test_.set_state(s->depth);
  rop_.set_state(s->blend);
}

void FunctionalPipeline::clear(const ClearCommand& c) {
  if (options_.geometry_only) return;
  // With antialiasing the AA buffers are the image (the resolve writes
  // every pixel), as in the timed model.
  if (aa_.active()) return aa_.clear(c);
  clear_surfaces(c, color_, depth_, cstats_);
}

void FunctionalPipeline::draw(const DrawCommand& d) {
  if (!color_.valid() || d.count == 0) return;
  const DenormalsAreZero daz;
  bind_state(d.state);
  vertex_.shade(d);
  SetupTriangle t;
  vertex_.assemble_primitives(d, clip_.core(), [&](const Primitive& p, uint32_t) {
    clip_.process(p, [&](const WindowPrimitive& w) {
      if (!setup_.setup(w, t)) return;
      if (on_triangle_ && w.kind == PrimKind::Triangle) on_triangle_(t);
      if (options_.geometry_only) return;
      if (aa_.active()) return aa_.draw(t, *state_);
      raster_.rasterize(t, [&](int x, int y, CoverageMask m) {
        process_block(t, x, y, m, depth_test_, fragment_, rop_, color_, depth_);
      });
    });
  });
}

void FunctionalPipeline::present() {
  if (aa_.active()) aa_.resolve(color_);
  if (on_frame_) on_frame_(color_, frames_);
  ++frames_;
}

PipelineStats FunctionalPipeline::stats() const {
  PipelineStats s;
  auto& self = const_cast<FunctionalPipeline&>(*this);
  s.vertex = self.vertex_.stats();
  s.assembly = self.vertex_.assembly_stats();
  s.clip = clip_.core().stats();
  s.setup = self.setup_.core().stats();
  s.raster = raster_.stats();
  s.fragment = fragment_.stats();
  s.depth = depth_test_.stats();
  s.rop = rop_.stats();
  s.clear = cstats_;
  s.aa = aa_.stats();
  return s;
}

}  // namespace gfx
