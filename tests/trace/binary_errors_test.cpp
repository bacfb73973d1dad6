// Every kind of bad .gtrb input gives "FILE: offset N" (where the bad record
// or field starts) and says what was expected; a file cut at any byte is a
// clean error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "trace_io.h"
#include "trace_test_util.h"

namespace gfx::trace::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

template <typename T>
std::string le(T v) {
  std::string s(sizeof v, '\0');
  std::memcpy(s.data(), &v, sizeof v);
  return s;
}
std::string u8(uint8_t v) { return le(v); }
std::string u16(uint16_t v) { return le(v); }
std::string u32(uint32_t v) { return le(v); }
std::string u64(uint64_t v) { return le(v); }
std::string f32(float v) { return le(v); }

std::string header(uint16_t version = 1, uint16_t flags = 0) { return "GTRB" + u16(version) + u16(flags); }
std::string id(CallId c) { return u16(static_cast<uint16_t>(c)); }
const std::string kEnd = u16(0xFFFF);

class BinaryErrors : public ::testing::Test {
 protected:
  std::string error_of(const std::string& bytes) {
    write_file(dir_.file("t.gtrb"), bytes);
    return read_error(dir_.file("t.gtrb"));
  }
  std::string at(uint64_t offset) const {
    return dir_.file("t.gtrb") + ": offset " + std::to_string(offset) + ": error: ";
  }
  TempDir dir_;
};

TEST_F(BinaryErrors, ValidMinimalFile) {
  write_file(dir_.file("ok.gtrb"), header() + id(CallId::glVertex3f) + f32(1) + f32(2) + f32(3) + kEnd);
  const auto calls = read_all(dir_.file("ok.gtrb"));
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_TRUE(calls[0] == make_call(CallId::glVertex3f, {1, 2, 3}));
}

TEST_F(BinaryErrors, Header) {
  EXPECT_EQ(error_of(header(7) + kEnd), at(4) + "unsupported .gtrb version 7 (this gfxsim reads version 1)");
  EXPECT_EQ(error_of(header(1, 1) + kEnd), at(6) + "unsupported .gtrb flags 0x1 (version 1 defines none)");
  EXPECT_EQ(error_of("GTRB\x01"), at(0) + "truncated .gtrb header: expected 8 bytes, the file has 5");
  EXPECT_EQ(error_of("GT"), at(0) + "truncated .gtrb header: expected 8 bytes, the file has 2");
}

TEST_F(BinaryErrors, EndRecord) {
  EXPECT_EQ(error_of(header()), at(8) + "the trace ends without its end record (the file is truncated)");
  EXPECT_EQ(error_of(header() + id(CallId::glFlush)),
            at(10) + "the trace ends without its end record (the file is truncated)");
  EXPECT_EQ(error_of(header() + kEnd + "x"), at(10) + "bytes after the end record");
  EXPECT_EQ(error_of(header() + "\x01"), at(8) + "truncated record: expected a 2-byte call id, got 1 byte");
}

TEST_F(BinaryErrors, UnknownCallId) {
  EXPECT_THAT(error_of(header() + id(CallId::glFlush) + u16(999) + kEnd),
              StartsWith(at(10) + "unknown call id 999 (this gfxsim knows 0.."));
}

TEST_F(BinaryErrors, TruncatedRecord) {
  EXPECT_EQ(error_of(header() + id(CallId::glVertex3f) + "\x01\x02\x03\x04\x05"),
            at(8) + "truncated glVertex3f: expected 12 more bytes, got 5");
  EXPECT_EQ(error_of(header() + id(CallId::glLightfv) + u32(0x4000) + u32(0x1203) + u8(4) + f32(1)),
            at(8) + "truncated glLightfv: expected 16 more bytes, got 4");
}

TEST_F(BinaryErrors, Lists) {
  const std::string light = header() + id(CallId::glLightfv) + u32(0x4000);
  EXPECT_EQ(error_of(light + u32(0x1203) + u8(3) + f32(1) + f32(2) + f32(3) + kEnd),
            at(18) + "glLightfv GL_POSITION takes 4 values, got 3");
  EXPECT_EQ(error_of(light + u32(0x9999) + u8(1) + f32(1) + kEnd),
            at(14) + "glLightfv does not take the parameter 0x9999");
}

TEST_F(BinaryErrors, DataBlocks) {
  const std::string d = header() + id(CallId::data);
  EXPECT_EQ(error_of(d + u32(0) + u8(0) + u64(0) + kEnd), at(10) + "data block id 0 (ids are 1..4294967295)");
  EXPECT_EQ(error_of(d + u32(1) + u8(9) + u64(0) + kEnd),
            at(14) + "bad data element type 9 (expected 0..7: u8 i8 u16 i16 u32 i32 f32 f64)");
  EXPECT_EQ(error_of(d + u32(1) + u8(7) + u64(uint64_t{1} << 62) + kEnd),
            at(15) + "data 1: 4611686018427387904 f64 values would be over the 1 GiB block limit");
  EXPECT_EQ(error_of(d + u32(5) + u8(6) + u64(1000) + f32(1) + kEnd),
            at(8) + "truncated data 5: expected 4000 more bytes, the file has 6");
  EXPECT_EQ(error_of(d + u32(5) + u8(0)), at(8) + "truncated data: expected 13 more bytes, got 5");
}

TEST_F(BinaryErrors, DataReferencesAndWindow) {
  EXPECT_EQ(error_of(header() + id(CallId::glVertexPointer) + u32(3) + u32(0x1406) + u32(0) + u32(0) + u32(8) + kEnd),
            at(22) + "a null data reference cannot carry an offset (8)");
  EXPECT_EQ(error_of(header() + id(CallId::window) + u32(640) + u32(0) + kEnd),
            at(14) + "window size must be 1..16384 pixels a side, got 0");
  EXPECT_EQ(error_of(header() + id(CallId::window) + u32(0xFFFFFFFF) + u32(480) + kEnd),
            at(10) + "window size must be 1..16384 pixels a side, got -1");
}

TEST_F(BinaryErrors, Unmodelled) {
  const std::string u = header() + id(CallId::unmodelled);
  EXPECT_EQ(error_of(u + u16(0) + kEnd), at(10) + "unmodelled call name length 0 (expected 1..255)");
  EXPECT_EQ(error_of(u + u16(300) + std::string(300, 'a') + kEnd),
            at(10) + "unmodelled call name length 300 (expected 1..255)");
  EXPECT_EQ(error_of(u + u16(3) + "a b" + kEnd),
            at(12) + "unmodelled call name must be printable ASCII without spaces or '#'");
  EXPECT_EQ(error_of(u + u16(5) + "ab"), at(8) + "truncated unmodelled: expected 5 more bytes, got 2");
}

// Each call of calls.def once (and the data blocks), to keep the cuts few.
std::vector<Call> every_call_once() {
  std::vector<Call> once;
  std::vector<bool> seen(kCallCount);
  for (const auto& c : every_call_trace()) {
    if (seen[static_cast<size_t>(c.id)] && c.id != CallId::data) continue;
    seen[static_cast<size_t>(c.id)] = true;
    once.push_back(c);
  }
  return once;
}

TEST_F(BinaryErrors, CutAtEveryByteIsACleanError) {
  const std::string full = to_binary(every_call_once());
  write_file(dir_.file("full.gtrb"), full);
  ASSERT_NO_THROW(read_all(dir_.file("full.gtrb")));
  const std::string prefix = dir_.file("t.gtrb") + ": offset ";
  for (size_t n = 1; n < full.size(); ++n) {
    const std::string e = error_of(full.substr(0, n));
    ASSERT_THAT(e, StartsWith(prefix)) << "cut at " << n;
    ASSERT_THAT(e, HasSubstr(": error: ")) << "cut at " << n;
  }
}

}  // namespace
}  // namespace gfx::trace::test
