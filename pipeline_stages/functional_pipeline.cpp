#include "functional_pipeline.h"

#include <algorithm>
#include <cstring>

#include "common/fp_env.h"
#include "common/unorm.h"

namespace gfx {
namespace {

// Largest index range of one draw for which the post-transform cache is a
// flat table (4 bytes per index); beyond it every position is shaded.
constexpr uint32_t kMaxCachedRange = 1u << 24;

PixelRect intersect(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// A GL window rectangle (origin bottom-left, y up) in device coordinates.
PixelRect device_rect(int x, int y, int w, int h, int surface_height) {
  return {x, surface_height - (y + h), x + w, surface_height - y};
}

// The scissor rectangle, or the whole surface with the test off.
PixelRect scissor_rect(const RasterState& r, int width, int height) {
  const PixelRect all{0, 0, width, height};
  if (!r.scissor_enabled) return all;
  return intersect(all, device_rect(r.scissor_x, r.scissor_y, r.scissor_w, r.scissor_h, height));
}

WindowVertex colours_only(const ClipVertex& v) {
  WindowVertex w{};
  w.front_color = v.front_color;
  w.back_color = v.back_color;
  w.texcoord = v.texcoord;
  return w;
}

}  // namespace

FunctionalPipeline::FunctionalPipeline(const Options& options) : options_(options) {
  setup_.set_fill_convention(options.fill);
}

void FunctionalPipeline::resize(int width, int height) {
  color_bytes_.assign(static_cast<size_t>(width) * height * 4, 0);
  depth_words_.assign(static_cast<size_t>(width) * height, kDepthMax);
  color_ = {width, height, static_cast<size_t>(width) * 4, color_bytes_.data()};
  depth_ = {width, height, static_cast<size_t>(width), depth_words_.data()};
  state_.reset();  // the draw rectangle depends on the surface size
}

void FunctionalPipeline::bind_state(const std::shared_ptr<const RenderState>& s) {
  if (s == state_) return;
  state_ = s;
  vertex_.prepare(*s);
  clip_.set_viewport(s->viewport, color_.height, options_.guard_band);
  const ViewportState& vp = s->viewport;
  wide_rect_ = scissor_rect(s->raster, color_.width, color_.height);
  draw_rect_ = intersect(wide_rect_, device_rect(vp.x, vp.y, vp.width, vp.height, color_.height));
  setup_.set_state(*s, draw_rect_);
  depth_test_.set_state(s->depth);
  rop_.set_state(s->blend);
}

void FunctionalPipeline::clear(const ClearCommand& c) {
  if (!color_.valid() || options_.geometry_only) return;
  ++cstats_.clears;
  const RenderState& s = *c.state;
  const PixelRect r = scissor_rect(s.raster, color_.width, color_.height);
  if (r.empty()) return;
  const auto& cm = s.blend.color_mask;
  if ((c.mask & GL_COLOR_BUFFER_BIT) && (cm[0] || cm[1] || cm[2] || cm[3])) {
    const uint8_t v[4] = {float_to_unorm8(c.color.x), float_to_unorm8(c.color.y),
                          float_to_unorm8(c.color.z), float_to_unorm8(c.color.w)};
    if (cm[0] && cm[1] && cm[2] && cm[3]) {
      uint32_t packed;
      std::memcpy(&packed, v, 4);
      for (int y = r.y0; y < r.y1; ++y) {
        uint8_t* row = color_.pixel(r.x0, y);
        for (int x = 0; x < r.x1 - r.x0; ++x) std::memcpy(row + 4 * x, &packed, 4);
      }
    } else {
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
          uint8_t* p = color_.pixel(x, y);
          for (int i = 0; i < 4; ++i)
            if (cm[i]) p[i] = v[i];
        }
    }
    cstats_.color_pixels += static_cast<uint64_t>(r.x1 - r.x0) * (r.y1 - r.y0);
  }
  if ((c.mask & GL_DEPTH_BUFFER_BIT) && s.depth.write_mask) {
    const uint32_t d = clear_depth24(c.depth);
    for (int y = r.y0; y < r.y1; ++y)
      std::fill(depth_.word(r.x0, y), depth_.word(r.x0, y) + (r.x1 - r.x0), d);
    cstats_.depth_pixels += static_cast<uint64_t>(r.x1 - r.x0) * (r.y1 - r.y0);
  }
}

void FunctionalPipeline::shade_vertices(const DrawCommand& d) {
  const uint32_t n = d.count;
  slot_of_position_.resize(n);
  shaded_.clear();
  if (!d.indices) {
    shaded_.reserve(n);
    for (uint32_t p = 0; p < n; ++p) {
      shaded_.push_back(vertex_.process(fetch_vertex(*d.arrays, d.first + p)));
      slot_of_position_[p] = p;
    }
  } else if (d.max_index - d.min_index < kMaxCachedRange) {
    slot_of_index_.assign(d.max_index - d.min_index + 1, -1);
    for (uint32_t p = 0; p < n; ++p) {
      int32_t& slot = slot_of_index_[d.indices[p] - d.min_index];
      if (slot < 0) {
        slot = static_cast<int32_t>(shaded_.size());
        shaded_.push_back(vertex_.process(fetch_vertex(*d.arrays, d.indices[p])));
      }
      slot_of_position_[p] = static_cast<uint32_t>(slot);
    }
  } else {
    shaded_.reserve(n);
    for (uint32_t p = 0; p < n; ++p) {
      shaded_.push_back(vertex_.process(fetch_vertex(*d.arrays, d.indices[p])));
      slot_of_position_[p] = p;
    }
  }
  vstats_.vertices_in += n;
  vstats_.vertices_shaded += shaded_.size();
  vstats_.lights_evaluated += static_cast<uint64_t>(shaded_.size()) * vertex_.active_lights();
}

GLenum FunctionalPipeline::polygon_mode(bool front) const {
  return front ? state_->raster.polygon_mode_front : state_->raster.polygon_mode_back;
}

void FunctionalPipeline::draw(const DrawCommand& d) {
  if (!color_.valid() || d.count == 0) return;
  const DenormalsAreZero daz;
  bind_state(d.state);
  ++vstats_.draws;
  shade_vertices(d);
  const auto vtx = [&](uint32_t pos) -> const ClipVertex& { return shaded_[slot_of_position_[pos]]; };
  QuadSplit split = QuadSplit::BD;
  if (d.mode == GL_QUADS && state_->raster.shade_model == GL_SMOOTH && !d.indices) {
    const bool clipped = std::any_of(shaded_.begin(), shaded_.end(),
                                     [&](const ClipVertex& v) { return clip_.needs_clipping(v); });
    if (!clipped) split = QuadSplit::AC;
  }
  assemble(d.mode, d.count, split, [&](const AssembledPrim& p) {
    switch (p.kind) {
      case PrimKind::Triangle:
        ++astats_.triangles;
        draw_triangle(vtx(p.v[0]), vtx(p.v[1]), vtx(p.v[2]), vtx(p.provoking), p.edge_mask);
        break;
      case PrimKind::Line:
        ++astats_.lines;
        draw_line(vtx(p.v[0]), vtx(p.v[1]), vtx(p.provoking));
        break;
      case PrimKind::Point:
        ++astats_.points;
        draw_point(vtx(p.v[0]));
        break;
    }
  });
}

void FunctionalPipeline::draw_triangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                                       const ClipVertex& provoking, uint8_t edge_mask) {
  ClipPolygon poly;
  clip_.clip_triangle(a, b, c, poly);
  if (poly.count < 3) return;
  const WindowVertex prov = colours_only(provoking);
  WindowVertex w[ClipPolygon::kMax];
  for (int i = 0; i < poly.count; ++i) w[i] = clip_.to_window(poly.v[i]);
  const bool fill_only = state_->raster.polygon_mode_front == GL_FILL &&
                         state_->raster.polygon_mode_back == GL_FILL;
  SetupTriangle t;
  // Mesa's fan of a clipped polygon: (v[i-1], v[i], v[0]).
  for (int i = 2; i < poly.count; ++i) {
    if (!setup_.setup(w[i - 1], w[i], w[0], prov, t)) continue;
    if (on_triangle_) on_triangle_(t);
    if (options_.geometry_only) continue;
    if (fill_only || polygon_mode(t.front_facing) == GL_FILL) {
      rasterize(t);
      continue;
    }
    // glPolygonMode GL_LINE / GL_POINT: the polygon's own edges or vertices
    // (edge flags say which edges), once per polygon, clipped as lines/points.
    const ClipVertex* v[3] = {&a, &b, &c};
    for (int e = 0; e < 3; ++e) {
      if (polygon_mode(t.front_facing) == GL_POINT)
        draw_point(*v[e]);
      else if (edge_mask & (1u << e))
        draw_line(*v[e], *v[(e + 1) % 3], provoking);
    }
    break;
  }
}

void FunctionalPipeline::rasterize(const SetupTriangle& t) {
  raster_.rasterize(t, [&](int x, int y, CoverageMask m) { emit_block(t, x, y, m); });
}

void FunctionalPipeline::emit_block(const SetupTriangle& t, int x, int y, CoverageMask mask) {
  FragmentBlock b;
  b.x = x;
  b.y = y;
  b.mask = mask;
  if (depth_test_.active()) {
    fragment_.compute_depth(t, b);
    depth_test_.test(b, depth_);
    if (b.mask == 0) return;
  }
  fragment_.shade(t, b);
  rop_.write(b, color_);
}

void FunctionalPipeline::draw_line(const ClipVertex& a, const ClipVertex& b, const ClipVertex& provoking) {
  if (options_.geometry_only) return;
  ClipVertex oa, ob;
  if (!clip_.clip_line(a, b, oa, ob)) return;
  WindowVertex wb = clip_.to_window(ob);
  if (state_->raster.shade_model == GL_FLAT) wb.front_color = provoking.front_color;
  SetupTriangle t;
  if (setup_.setup_line(clip_.to_window(oa), wb, state_->raster.line_width, wide_rect_, t)) rasterize(t);
}

void FunctionalPipeline::draw_point(const ClipVertex& a) {
  if (options_.geometry_only || !clip_.point_visible(a)) return;
  SetupTriangle t;
  if (setup_.setup_point(clip_.to_window(a), state_->raster.point_size, wide_rect_, t)) rasterize(t);
}

void FunctionalPipeline::present() {
  if (on_frame_) on_frame_(color_, frames_);
  ++frames_;
}

PipelineStats FunctionalPipeline::stats() const {
  PipelineStats s;
  s.vertex = vstats_;
  s.assembly = astats_;
  s.clip = clip_.stats();
  s.setup = setup_.stats();
  s.raster = raster_.stats();
  s.fragment = fragment_.stats();
  s.depth = depth_test_.stats();
  s.rop = rop_.stats();
  s.clear = cstats_;
  return s;
}

}  // namespace gfx
