// Conversions to the buffers' formats (common/unorm.h), the depth test
// (DepthCore) and blending (RopCore) on hand-computed bytes
// (MESA_RULES.md sections 6, 8, 11, 13).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "common/unorm.h"
#include "depth/depth_core.h"
#include "rop/rop_core.h"

namespace gfx {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// u8 = clamp(rne(min(c, 1) * 255)), NaN -> 1 (minps).
TEST(Unorm, FloatToUnorm8) {
  EXPECT_EQ(float_to_unorm8(0.0f), 0);
  EXPECT_EQ(float_to_unorm8(-0.0f), 0);
  EXPECT_EQ(float_to_unorm8(1.0f), 255);
  EXPECT_EQ(float_to_unorm8(-1.0f), 0);
  EXPECT_EQ(float_to_unorm8(1.5f), 255);
  EXPECT_EQ(float_to_unorm8(1e30f), 255);
  EXPECT_EQ(float_to_unorm8(kInf), 255);
  EXPECT_EQ(float_to_unorm8(-kInf), 0);
  EXPECT_EQ(float_to_unorm8(kNaN), 255);
  EXPECT_EQ(float_to_unorm8(1e-40f), 0);  // denormal
  // 0.5 * 255 = 127.5 exactly: a tie, to even: 128.
  EXPECT_EQ(float_to_unorm8(0.5f), 128);
  // 0.3f = 0.300000011920928955; * 255 = 76.5000030398... which rounds to
  // the float 76.5 (its neighbours are 2^-17 = 7.6e-6 apart), a tie: 76.
  // (Rounding half up would give 77.)
  EXPECT_EQ(float_to_unorm8(0.3f), 76);
  // 1/255 * 255 rounds to 1.0f: 1.
  EXPECT_EQ(float_to_unorm8(1.0f / 255.0f), 1);
  // 254.5/255 = 0.998039..f: its product is 254.5 or a neighbour; either way
  // the result is 254 or 255, and 254.49/255 is 254.
  EXPECT_EQ(float_to_unorm8(254.49f / 255.0f), 254);
  // Monotonic over [0, 1].
  int prev = 0;
  for (int k = 0; k <= 10000; ++k) {
    const int v = float_to_unorm8(k / 10000.0f);
    EXPECT_GE(v, prev);
    prev = v;
  }
}

// Z24 = rne(clamp(z, 0, 1) * 16777215) with the float product (exact for z
// with <= 24 significant bits times 2^24 - 1... 0.5 * 16777215 = 8388607.5
// is exact): 0.5 is a tie -> 8388608 = 0x800000; 0.25 -> 4194303.75 -> 0x400000.
TEST(Unorm, FloatToDepth24) {
  EXPECT_EQ(float_to_depth24(0.0f), 0u);
  EXPECT_EQ(float_to_depth24(1.0f), 0xFFFFFFu);
  EXPECT_EQ(float_to_depth24(0.5f), 0x800000u);
  EXPECT_EQ(float_to_depth24(0.25f), 0x400000u);
  EXPECT_EQ(float_to_depth24(-0.5f), 0u);
  EXPECT_EQ(float_to_depth24(2.0f), 0xFFFFFFu);
  EXPECT_EQ(float_to_depth24(kInf), 0xFFFFFFu);
  EXPECT_EQ(float_to_depth24(-kInf), 0u);
  EXPECT_EQ(float_to_depth24(kNaN), 0u);
  // 1/16777215 is one step.
  EXPECT_EQ(float_to_depth24(1.0f / 16777215.0f), 1u);
}

// Clears in double: lrint(d * 0xFFFFFF), d >= 1 -> 0xFFFFFF.
//   0.5 -> 8388607.5 -> 8388608 (even; truncation would give 0x7FFFFF)
//   1/3 -> 5592405 exactly = 0x555555
//   0.7 = 0.69999999999999995559 -> 11744050.49999999925 -> 11744050 = 0xB33332
//   0.99999999 -> 16777214.83 -> 0xFFFFFF
TEST(Unorm, ClearDepth24) {
  EXPECT_EQ(clear_depth24(0.0), 0u);
  EXPECT_EQ(clear_depth24(1.0), 0xFFFFFFu);
  EXPECT_EQ(clear_depth24(0.5), 0x800000u);
  EXPECT_EQ(clear_depth24(0.25), 0x400000u);
  EXPECT_EQ(clear_depth24(1.0 / 3.0), 0x555555u);
  EXPECT_EQ(clear_depth24(0.7), 0xB33332u);
  EXPECT_EQ(clear_depth24(0.99999999), 0xFFFFFFu);
}

// mul_unorm8(x, y) = (t + (t >> 8) + 128) >> 8, t = x y.
//   255*255: 65025 + 254 + 128 = 65407 >> 8 = 255
//   128*128: 16384 + 64 + 128 = 16576 >> 8 = 64   (exact 64.25)
//   200*128: 25600 + 100 + 128 = 25828 >> 8 = 100 (exact 100.39)
//   10*127:  1270 + 4 + 128 = 1402 >> 8 = 5       (exact 4.98)
TEST(Unorm, MulUnorm8) {
  EXPECT_EQ(mul_unorm8(255, 255), 255u);
  EXPECT_EQ(mul_unorm8(128, 128), 64u);
  EXPECT_EQ(mul_unorm8(200, 128), 100u);
  EXPECT_EQ(mul_unorm8(10, 127), 5u);
  EXPECT_EQ(mul_unorm8(0, 255), 0u);
  // Exhaustive: x * 255 / 255 = x, x * 0 = 0, commutative, and within one of
  // the exact quotient.
  for (uint32_t x = 0; x < 256; ++x) {
    EXPECT_EQ(mul_unorm8(x, 255), x);
    EXPECT_EQ(mul_unorm8(255, x), x);
    EXPECT_EQ(mul_unorm8(x, 0), 0u);
    for (uint32_t y = 0; y < 256; ++y) {
      const uint32_t m = mul_unorm8(x, y);
      ASSERT_EQ(m, mul_unorm8(y, x));
      ASSERT_LT(std::fabs(m - x * y / 255.0), 1.0) << x << " " << y;
    }
  }
}

TEST(Depth, EveryFunctionOnLessEqualGreater) {
  struct Case {
    GLenum func;
    bool less, equal, greater;  // incoming <, ==, > stored
  };
  const Case cases[] = {
      {GL_NEVER, false, false, false},  {GL_LESS, true, false, false},   {GL_EQUAL, false, true, false},
      {GL_LEQUAL, true, true, false},   {GL_GREATER, false, false, true}, {GL_NOTEQUAL, true, false, true},
      {GL_GEQUAL, false, true, true},   {GL_ALWAYS, true, true, true},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(DepthCore::compare(c.func, 100, 101), c.less) << c.func;
    EXPECT_EQ(DepthCore::compare(c.func, 101, 101), c.equal) << c.func;
    EXPECT_EQ(DepthCore::compare(c.func, 102, 101), c.greater) << c.func;
    EXPECT_EQ(DepthCore::compare(c.func, 0, 0xFFFFFF), c.less) << c.func;
    EXPECT_EQ(DepthCore::compare(c.func, 0xFFFFFF, 0), c.greater) << c.func;
  }
}

class DepthBlockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    words_.assign(8 * 8, 0);
    surface_ = {8, 8, 8, words_.data()};
    // Stored depth 1000 with stencil bits 0xAB above it.
    for (auto& w : words_) w = 0xAB000000u | 1000u;
  }
  FragmentBlock block(uint32_t depth_lo, uint32_t depth_hi) {
    FragmentBlock b;
    b.x = 4;
    b.y = 4;
    b.mask = 0xFFFF;
    for (int k = 0; k < 16; ++k) b.depth[k] = k < 8 ? depth_lo : depth_hi;
    return b;
  }
  std::vector<uint32_t> words_;
  DepthSurface surface_;
};

TEST_F(DepthBlockTest, LessWritesPassingAndKeepsStencilBits) {
  DepthCore d;
  DepthState s;
  s.test_enabled = true;
  s.func = GL_LESS;
  d.set_state(s);
  FragmentBlock b = block(999, 1000);  // first 8 pass (999 < 1000), last 8 are equal: fail
  b.mask = 0x7FFF;                     // pixel 15 not covered
  d.test(b, surface_);
  EXPECT_EQ(b.mask, 0x00FF);
  EXPECT_EQ(d.stats().tested, 15u);
  EXPECT_EQ(d.stats().passed, 8u);
  EXPECT_EQ(d.stats().writes, 8u);
  EXPECT_EQ(*surface_.word(4, 4), 0xAB000000u | 999u);   // k = 0
  EXPECT_EQ(*surface_.word(7, 5), 0xAB000000u | 999u);   // k = 7
  EXPECT_EQ(*surface_.word(4, 6), 0xAB000000u | 1000u);  // k = 8: failed, unchanged
  EXPECT_EQ(*surface_.word(0, 0), 0xAB000000u | 1000u);  // outside the block
}

TEST_F(DepthBlockTest, MaskOffStillTests) {
  DepthCore d;
  DepthState s;
  s.test_enabled = true;
  s.func = GL_GREATER;
  s.write_mask = false;
  d.set_state(s);
  FragmentBlock b = block(999, 1001);
  d.test(b, surface_);
  EXPECT_EQ(b.mask, 0xFF00);  // only 1001 > 1000
  EXPECT_EQ(d.stats().passed, 8u);
  EXPECT_EQ(d.stats().writes, 0u);
  for (uint32_t w : words_) EXPECT_EQ(w, 0xAB000000u | 1000u);
}

class RopTest : public ::testing::Test {
 protected:
  // Blends src over a one-pixel destination with the given state.
  std::array<uint8_t, 4> blend(GLenum src_f, GLenum dst_f, std::array<uint8_t, 4> src, std::array<uint8_t, 4> dst,
                               GLenum eq = GL_FUNC_ADD, Vec4 constant = {0, 0, 0, 0}) {
    BlendState s;
    s.enabled = true;
    s.src = src_f;
    s.dst = dst_f;
    s.equation = eq;
    s.constant = constant;
    s.color_mask = mask_;
    RopCore rop;
    rop.set_state(s);
    uint8_t pixels[4 * 4 * 4] = {};
    ColorSurface surf{4, 4, 16, pixels};
    for (int i = 0; i < 4; ++i) pixels[i] = dst[i];
    FragmentBlock b;
    b.x = 0;
    b.y = 0;
    b.mask = 1;
    for (int i = 0; i < 4; ++i) b.rgba[0][i] = src[i];
    rop.write(b, surf);
    EXPECT_EQ(rop.stats().pixels_written, 1u);
    EXPECT_EQ(rop.stats().pixels_blended, 1u);
    return {pixels[0], pixels[1], pixels[2], pixels[3]};
  }
  using P = std::array<uint8_t, 4>;
  std::array<bool, 4> mask_{true, true, true, true};
};

// src (200,100,50,128) over dst (10,20,30,255), SRC_ALPHA / ONE_MINUS_SRC_ALPHA:
//   r = mul(200,128) + mul(10,127) = 100 + 5 = 105
//   g = mul(100,128) + mul(20,127): (12800+50+128)>>8 = 50; (2540+9+128)>>8 = 10 -> 60
//   b = mul(50,128) + mul(30,127): (6400+25+128)>>8 = 25; (3810+14+128)>>8 = 15 -> 40
//   a = mul(128,128) + mul(255,127) = 64 + 127 = 191
TEST_F(RopTest, SrcAlphaOneMinusSrcAlpha) {
  EXPECT_EQ(blend(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, {200, 100, 50, 128}, {10, 20, 30, 255}), (P{105, 60, 40, 191}));
}

// ONE, ONE saturates: 200 + 100 = 255 (clamped), 100 + 100 = 200.
TEST_F(RopTest, AdditiveSaturates) {
  EXPECT_EQ(blend(GL_ONE, GL_ONE, {200, 100, 0, 255}, {100, 100, 0, 0}), (P{255, 200, 0, 255}));
  EXPECT_EQ(blend(GL_ONE, GL_ONE, {1, 1, 1, 1}, {254, 0, 7, 255}), (P{255, 1, 8, 255}));
}

// ZERO, SRC_COLOR (modulate): dst * src: mul(200,128) = 100, mul(50,255) =
// (12750+49+128)>>8 = 50, mul(255,0) = 0, mul(255,64) = (16320+63+128)>>8 = 64.
// DST_COLOR, ZERO is the same product.
TEST_F(RopTest, Modulate) {
  EXPECT_EQ(blend(GL_ZERO, GL_SRC_COLOR, {128, 255, 0, 64}, {200, 50, 255, 255}), (P{100, 50, 0, 64}));
  EXPECT_EQ(blend(GL_DST_COLOR, GL_ZERO, {128, 255, 0, 64}, {200, 50, 255, 255}), (P{100, 50, 0, 64}));
}

// SRC_ALPHA_SATURATE, ONE: rgb factor min(as, 255 - ad) = min(200, 155) =
// 155, alpha factor 255. r = mul(100,155) + 10 = (15500+60+128)>>8 + 10 = 71;
// g = mul(200,155) + 10 = (31000+121+128)>>8 + 10 = 122 + 10 = 132;
// b = mul(50,155) + 10 = (7750+30+128)>>8 + 10 = 30 + 10 = 40; a = 200 + 100 = 255 (sat).
TEST_F(RopTest, SrcAlphaSaturate) {
  EXPECT_EQ(blend(GL_SRC_ALPHA_SATURATE, GL_ONE, {100, 200, 50, 200}, {10, 10, 10, 100}), (P{71, 132, 40, 255}));
}

// Constant colour 0.5 -> 128: r = mul(200,128) + mul(10, 255-128=127) = 105.
TEST_F(RopTest, ConstantColor) {
  EXPECT_EQ(blend(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, {200, 200, 200, 200}, {10, 10, 10, 10},
                  GL_FUNC_ADD, {0.5f, 0.5f, 0.5f, 0.5f}),
            (P{105, 105, 105, 105}));
  EXPECT_EQ(blend(GL_CONSTANT_ALPHA, GL_ZERO, {200, 100, 0, 255}, {0, 0, 0, 0}, GL_FUNC_ADD, {0, 0, 0, 1.0f}),
            (P{200, 100, 0, 255}));
}

// Equations: SUBTRACT clamps at 0; REVERSE_SUBTRACT; MIN/MAX ignore factors.
TEST_F(RopTest, Equations) {
  EXPECT_EQ(blend(GL_ONE, GL_ONE, {200, 50, 0, 255}, {100, 100, 0, 0}, GL_FUNC_SUBTRACT), (P{100, 0, 0, 255}));
  EXPECT_EQ(blend(GL_ONE, GL_ONE, {200, 50, 0, 255}, {100, 100, 0, 0}, GL_FUNC_REVERSE_SUBTRACT), (P{0, 50, 0, 0}));
  EXPECT_EQ(blend(GL_ZERO, GL_ZERO, {200, 50, 7, 255}, {100, 100, 9, 0}, GL_MIN), (P{100, 50, 7, 0}));
  EXPECT_EQ(blend(GL_ZERO, GL_ZERO, {200, 50, 7, 255}, {100, 100, 9, 0}, GL_MAX), (P{200, 100, 9, 255}));
}

TEST_F(RopTest, ColorMaskKeepsMaskedChannels) {
  mask_ = {true, false, true, false};
  EXPECT_EQ(blend(GL_ONE, GL_ZERO, {1, 2, 3, 4}, {50, 60, 70, 80}), (P{1, 60, 3, 80}));
}

TEST(Rop, UnblendedWritesAndReadsDestination) {
  RopCore rop;
  BlendState s;
  rop.set_state(s);
  EXPECT_FALSE(rop.reads_destination());
  s.color_mask = {true, true, false, true};
  rop.set_state(s);
  EXPECT_TRUE(rop.reads_destination());
  s = BlendState{};
  s.enabled = true;
  s.src = GL_SRC_ALPHA;
  s.dst = GL_ZERO;
  rop.set_state(s);
  EXPECT_FALSE(rop.reads_destination());  // src * alpha + 0: the destination is not needed
  s.dst = GL_ONE_MINUS_SRC_ALPHA;
  rop.set_state(s);
  EXPECT_TRUE(rop.reads_destination());

  rop.set_state(BlendState{});
  uint8_t px[4 * 4 * 4] = {};
  ColorSurface surf{4, 4, 16, px};
  FragmentBlock b;
  b.x = 0;
  b.y = 0;
  b.mask = 0x8001;  // pixels (0,0) and (3,3)
  for (int k = 0; k < 16; ++k)
    for (int i = 0; i < 4; ++i) b.rgba[k][i] = static_cast<uint8_t>(k * 4 + i);
  rop.write(b, surf);
  EXPECT_EQ(px[0], 0);
  EXPECT_EQ(px[3], 3);
  EXPECT_EQ(surf.pixel(3, 3)[0], 60);
  EXPECT_EQ(surf.pixel(1, 0)[0], 0);
  EXPECT_EQ(rop.stats().pixels_written, 2u);
  EXPECT_EQ(rop.stats().pixels_blended, 0u);
}

}  // namespace
}  // namespace gfx
