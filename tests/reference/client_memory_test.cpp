// Client memory: block replacement keeps old bytes alive for arrays, and the
// range checks refuse reads past a block's end by exactly one byte.
#include <gtest/gtest.h>

#include <GL/gl.h>

#include <cstring>

#include "client_memory.h"

namespace {

using gfx::ref::ArrayKind;
using gfx::ref::BlockStore;
using gfx::ref::ClientArray;
using gfx::ref::ReplayError;
using gfx::trace::DataRef;
using gfx::trace::ElemType;

gfx::trace::Call floats(uint32_t id, std::vector<float> v) {
  return gfx::trace::make_data(id, ElemType::F32, v.data(), v.size() * sizeof(float));
}

TEST(BlockStore, ResolvesOffsetsAndRejectsBadReferences) {
  BlockStore store;
  store.define(floats(3, {1, 2, 3}), false);
  const auto r = store.resolve(DataRef{3, 4});
  ASSERT_TRUE(r.block);
  EXPECT_EQ(r.available(), 8u);
  float second;
  std::memcpy(&second, r.ptr, 4);
  EXPECT_EQ(second, 2.0f);
  EXPECT_EQ(store.resolve(DataRef{3, 12}).available(), 0u);  // end pointer is fine
  EXPECT_THROW(store.resolve(DataRef{3, 13}), ReplayError);
  EXPECT_THROW(store.resolve(DataRef{4, 0}), ReplayError);
  EXPECT_FALSE(store.resolve(DataRef{0, 0}).ptr);  // @0 is null
}

TEST(BlockStore, ReplacedBlockStaysAliveWhileReferenced) {
  BlockStore store;
  store.define(floats(1, {5, 6}), false);
  const auto old_ref = store.resolve(DataRef{1, 0});
  store.define(floats(1, {7, 8, 9}), false);
  const auto new_ref = store.resolve(DataRef{1, 0});
  EXPECT_NE(old_ref.block, new_ref.block);
  float v;
  std::memcpy(&v, old_ref.ptr, 4);
  EXPECT_EQ(v, 5.0f);
  EXPECT_EQ(old_ref.available(), 8u);
  EXPECT_EQ(new_ref.available(), 12u);
}

ClientArray array_over(const gfx::ref::Resolved& r, int size, GLenum type, int stride) {
  ClientArray a;
  a.enabled = true;
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.block = r.block;
  a.ptr = r.ptr;
  return a;
}

TEST(ClientArrays, RangeCheckIsExactToTheByte) {
  BlockStore store;
  store.define(floats(1, std::vector<float>(9)), false);  // 36 bytes: three xyz vertices
  const ClientArray tight = array_over(store.resolve({1, 0}), 3, GL_FLOAT, 0);
  EXPECT_NO_THROW(check_array_range(ArrayKind::Vertex, tight, 0, 2));
  EXPECT_THROW(check_array_range(ArrayKind::Vertex, tight, 0, 3), ReplayError);
  // From offset 4 the third vertex would end at byte 40.
  const ClientArray shifted = array_over(store.resolve({1, 4}), 3, GL_FLOAT, 0);
  EXPECT_NO_THROW(check_array_range(ArrayKind::Vertex, shifted, 1, 1));
  EXPECT_THROW(check_array_range(ArrayKind::Vertex, shifted, 2, 2), ReplayError);
  // Stride 12, 2 floats: element k spans 12k .. 12k+7; element 2 ends at
  // byte 32 <= 36, element 3 would end at 44.
  const ClientArray strided = array_over(store.resolve({1, 0}), 2, GL_FLOAT, 12);
  EXPECT_NO_THROW(check_array_range(ArrayKind::TexCoord, strided, 0, 2));
  EXPECT_THROW(check_array_range(ArrayKind::TexCoord, strided, 0, 3), ReplayError);
}

TEST(ClientArrays, NullOrUnknownArraysAreRefused) {
  ClientArray null_array;
  null_array.enabled = true;
  try {
    check_array_range(ArrayKind::Normal, null_array, 0, 0);
    ADD_FAILURE() << "no error";
  } catch (const ReplayError& e) {
    EXPECT_NE(std::string(e.what()).find("GL_NORMAL_ARRAY"), std::string::npos) << e.what();
  }
  BlockStore store;
  store.define(floats(1, {1, 2, 3, 4}), false);
  ClientArray odd = array_over(store.resolve({1, 0}), 4, 0x1234, 0);
  EXPECT_THROW(check_array_range(ArrayKind::Color, odd, 0, 0), ReplayError);
}

TEST(ClientArrays, ElementSizes) {
  EXPECT_EQ(gfx::ref::array_element_bytes(3, GL_FLOAT), 12u);
  EXPECT_EQ(gfx::ref::array_element_bytes(4, GL_UNSIGNED_BYTE), 4u);
  EXPECT_EQ(gfx::ref::array_element_bytes(2, GL_DOUBLE), 16u);
  EXPECT_EQ(gfx::ref::array_element_bytes(3, GL_SHORT), 6u);
  EXPECT_EQ(gfx::ref::array_element_bytes(5, GL_FLOAT), 0u);
}

TEST(Indices, ScanFindsRangeAndChecksLength) {
  BlockStore store;
  const uint16_t idx[] = {4, 1, 9, 2};
  store.define(gfx::trace::make_data(2, ElemType::U16, idx, sizeof idx), false);
  const auto r = gfx::ref::scan_indices(store.resolve({2, 0}), 4, GL_UNSIGNED_SHORT);
  EXPECT_EQ(r.min, 1u);
  EXPECT_EQ(r.max, 9u);
  EXPECT_THROW(gfx::ref::scan_indices(store.resolve({2, 2}), 4, GL_UNSIGNED_SHORT), ReplayError);
  EXPECT_THROW(gfx::ref::scan_indices(store.resolve({0, 0}), 1, GL_UNSIGNED_SHORT), ReplayError);
  // An odd offset reads unaligned indices safely.
  const uint8_t bytes[] = {0, 7, 0, 0, 0};
  store.define(gfx::trace::make_data(3, ElemType::U8, bytes, sizeof bytes), false);
  EXPECT_EQ(gfx::ref::scan_indices(store.resolve({3, 1}), 1, GL_UNSIGNED_INT).max, 7u);
}

TEST(TexImage, BytesFollowUnpackAlignmentFour) {
  // 3 RGB bytes per pixel: a 5-pixel row is 15 bytes, padded to 16 but the
  // last row is not padded: 2 rows = 16 + 15.
  EXPECT_EQ(gfx::ref::tex_image_bytes(5, 2, GL_RGB, GL_UNSIGNED_BYTE), 31u);
  EXPECT_EQ(gfx::ref::tex_image_bytes(4, 4, GL_RGBA, GL_UNSIGNED_BYTE), 64u);
  EXPECT_EQ(gfx::ref::tex_image_bytes(2, 2, GL_RGBA, GL_FLOAT), 64u);
  EXPECT_EQ(gfx::ref::tex_image_bytes(3, 3, GL_RGB, GL_UNSIGNED_SHORT_5_6_5), 8u + 8u + 6u);
  EXPECT_EQ(gfx::ref::tex_image_bytes(2, 2, 0x1234, GL_UNSIGNED_BYTE), 0u);
  // Unpack state, by hand from GL 1.5 section 3.6.4.
  gfx::ref::PixelUnpack u;
  u.alignment = 1;
  EXPECT_EQ(gfx::ref::unpacked_image_bytes(5, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, u), 30u);
  u.alignment = 8;
  u.row_length = 7;  // rows of 21 bytes, padded to 24
  u.skip_rows = 1;
  u.skip_pixels = 2;  // 6 bytes into a row
  EXPECT_EQ(gfx::ref::unpacked_image_bytes(5, 2, 1, GL_RGB, GL_UNSIGNED_BYTE, u), 24u + 6u + 24u + 15u);
  gfx::ref::PixelUnpack b;  // a 32x32 bitmap (glPolygonStipple): 4 bytes a row
  EXPECT_EQ(gfx::ref::unpacked_image_bytes(32, 32, 1, GL_COLOR_INDEX, GL_BITMAP, b), 128u);
  b.skip_pixels = 3;  // 10 bits from bit 3: 2 bytes of the last row
  EXPECT_EQ(gfx::ref::unpacked_image_bytes(10, 3, 1, GL_COLOR_INDEX, GL_BITMAP, b), 4u + 4u + 2u);
  gfx::ref::PixelUnpack d;  // two 2x2 RGBA8 images, the second skipped into
  d.skip_images = 1;
  EXPECT_EQ(gfx::ref::unpacked_image_bytes(2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, d), 16u + 16u + 16u);
  d.alignment = 3;
  EXPECT_EQ(gfx::ref::unpacked_image_bytes(2, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, d), 0u);
  EXPECT_EQ(gfx::ref::call_lists_bytes(GL_3_BYTES), 3u);
  EXPECT_EQ(gfx::ref::call_lists_bytes(GL_DOUBLE), 0u);
}

}  // namespace
