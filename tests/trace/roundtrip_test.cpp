// Round trips between the text and binary forms: every call of calls.def
// with edge values, and a hand-written trace with comments and alternative
// spellings.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <fstream>
#include <set>
#include <sstream>

#include "trace_io.h"
#include "trace_test_util.h"

namespace gfx::trace::test {
namespace {

using ::testing::HasSubstr;

void expect_same_calls(const std::vector<Call>& got, const std::vector<Call>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t k = 0; k < want.size(); ++k)
    ASSERT_TRUE(got[k] == want[k]) << "call " << k << " (" << call_info(want[k].id).name
                                   << ") differs";
}

TEST(TraceRoundTrip, EveryCallIsInTheEdgeTrace) {
  std::set<CallId> seen;
  for (const auto& c : every_call_trace()) seen.insert(c.id);
  EXPECT_EQ(seen.size(), kCallCount);
}

TEST(TraceRoundTrip, TextToBinaryToTextIsByteIdentical) {
  TempDir dir;
  const auto calls = every_call_trace();
  const std::string text = to_text(calls);
  write_file(dir.file("a.gtr"), text);
  const auto from_text = read_all(dir.file("a.gtr"));
  expect_same_calls(from_text, calls);

  write_file(dir.file("a.gtrb"), to_binary(from_text));
  const auto from_binary = read_all(dir.file("a.gtrb"));
  expect_same_calls(from_binary, calls);
  EXPECT_EQ(to_text(from_binary), text);
}

TEST(TraceRoundTrip, BinaryToTextToBinaryIsByteIdentical) {
  TempDir dir;
  const std::string binary = to_binary(every_call_trace());
  write_file(dir.file("a.gtrb"), binary);
  write_file(dir.file("b.gtr"), to_text(read_all(dir.file("a.gtrb"))));
  EXPECT_EQ(to_binary(read_all(dir.file("b.gtr"))), binary);
}

// Traces several times the 1 MiB read buffer: tokens, records and data
// blocks that straddle a refill must read the same as any other.
TEST(TraceRoundTrip, LargeTracesCrossTheReadBuffer) {
  TempDir dir;
  std::vector<Call> calls;
  const auto edge = every_call_trace();
  std::vector<float> big(700000);  // 2.8 MB: wider than the buffer
  for (size_t k = 0; k < big.size(); ++k) big[k] = static_cast<float>(k) * 0.37f - 1000.0f;
  for (int copy = 0; copy < 12; ++copy) {
    calls.insert(calls.end(), edge.begin(), edge.end());
    if (copy % 4 == 1) calls.push_back(make_data(20 + copy, ElemType::F32, big.data(), big.size() * sizeof(float)));
  }
  const std::string text = to_text(calls), binary = to_binary(calls);
  ASSERT_GT(text.size(), 3u << 20);
  ASSERT_GT(binary.size(), 3u << 20);
  write_file(dir.file("big.gtr"), text);
  write_file(dir.file("big.gtrb"), binary);
  expect_same_calls(read_all(dir.file("big.gtr")), calls);
  expect_same_calls(read_all(dir.file("big.gtrb")), calls);
}

TEST(TraceRoundTrip, SourcePositionIsLineOrOffset) {
  TempDir dir;
  write_file(dir.file("a.gtr"), "gfxtrace 1\n\n# c\nglFlush\nglFinish\n");
  const auto text = read_all(dir.file("a.gtr"));
  ASSERT_EQ(text.size(), 2u);
  EXPECT_EQ(text[0].source_pos, 4u);
  EXPECT_EQ(text[1].source_pos, 5u);
  write_file(dir.file("a.gtrb"), to_binary(text));
  const auto binary = read_all(dir.file("a.gtrb"));
  EXPECT_EQ(binary[0].source_pos, 8u);   // after the 8-byte header
  EXPECT_EQ(binary[1].source_pos, 10u);  // each record is its 2-byte id
}

// Spelling variants a person may write; all read as the canonical calls.
constexpr const char* kHandWritten =
    "gfxtrace 1   # the header may carry a comment\r\n"
    "\n"
    "   # an indented comment\n"
    "window\t640  480\r\n"
    "glClear GL_DEPTH_BUFFER_BIT|GL_COLOR_BUFFER_BIT\n"
    "glClear 0x4100\n"
    "glDepthMask 0 # GL_FALSE by number\n"
    "glColorMask GL_TRUE 1 GL_FALSE 7\n"
    "glColor3ub 0xFF +0 0x0\n"
    "glVertex3f 1.0 -0.0 1e0\n"
    "glVertex3f .5 5e-1 +inf\n"
    "glVertex3d nan -nan nan:0x7FF8000000000001\n"
    "glEnable 0xB50\n"
    "glLightfv GL_LIGHT0 GL_POSITION 0 0 1 0\n"
    "data 3 u16 5 # comment after the header\n"
    "  1 2\n"
    "  # a comment between values\n"
    "\n"
    "  3 0x4 5\n"
    "glDrawElements GL_TRIANGLES 3 GL_UNSIGNED_SHORT @3+0\n"
    "glVertexPointer 3 GL_FLOAT 12 null\n"
    "unmodelled glXSwapBuffers\n"
    "present";  // no newline at the end

constexpr const char* kCanonical =
    "gfxtrace 1\n"
    "window 640 480\n"
    "glClear GL_DEPTH_BUFFER_BIT|GL_COLOR_BUFFER_BIT\n"
    "glClear GL_DEPTH_BUFFER_BIT|GL_COLOR_BUFFER_BIT\n"
    "glDepthMask GL_FALSE\n"
    "glColorMask GL_TRUE GL_TRUE GL_FALSE 7\n"
    "glColor3ub 255 0 0\n"
    "glVertex3f 1 -0 1\n"
    "glVertex3f 0.5 0.5 inf\n"
    "glVertex3d nan -nan nan:0x7FF8000000000001\n"
    "glEnable GL_LIGHTING\n"
    "glLightfv GL_LIGHT0 GL_POSITION 0 0 1 0\n"
    "data 3 u16 5\n"
    "  1 2 3 4 5\n"
    "glDrawElements GL_TRIANGLES 3 GL_UNSIGNED_SHORT @3\n"
    "glVertexPointer 3 GL_FLOAT 12 null\n"
    "unmodelled glXSwapBuffers\n"
    "present\n";

TEST(TraceRoundTrip, HandWrittenTextReadsAsItsCanonicalForm) {
  TempDir dir;
  write_file(dir.file("hand.gtr"), kHandWritten);
  const auto calls = read_all(dir.file("hand.gtr"));
  EXPECT_EQ(to_text(calls), kCanonical);

  write_file(dir.file("canon.gtr"), kCanonical);
  expect_same_calls(read_all(dir.file("canon.gtr")), calls);
  write_file(dir.file("canon.gtrb"), to_binary(calls));
  EXPECT_EQ(to_text(read_all(dir.file("canon.gtrb"))), kCanonical);
}

TEST(TraceRoundTrip, HandWrittenValuesAreExact) {
  TempDir dir;
  write_file(dir.file("hand.gtr"), kHandWritten);
  const auto calls = read_all(dir.file("hand.gtr"));
  const Call& v = calls[6];  // glVertex3f 1.0 -0.0 1e0
  ASSERT_EQ(v.id, CallId::glVertex3f);
  EXPECT_EQ(std::bit_cast<uint32_t>(v[1].f), 0x80000000u);
  const Call& d = calls[8];  // glVertex3d nan -nan nan:0x7FF8000000000001
  EXPECT_EQ(std::bit_cast<uint64_t>(d[0].d), 0x7FF8000000000000u);
  EXPECT_EQ(std::bit_cast<uint64_t>(d[1].d), 0xFFF8000000000000u);
  EXPECT_EQ(std::bit_cast<uint64_t>(d[2].d), 0x7FF8000000000001u);
  const Call& block = calls[11];
  ASSERT_EQ(block.id, CallId::data);
  EXPECT_EQ(block.data_id, 3u);
  EXPECT_EQ(block.data_type, ElemType::U16);
  EXPECT_EQ(block.data_count(), 5u);
  EXPECT_EQ(block.data[6], 4);
}

TEST(TraceRoundTrip, FloatSpellingIsShortestExact) {
  std::vector<Call> calls{make_call(CallId::glVertex3f, {1.0, 0.1, 1e20}),
                          make_call(CallId::glVertex3d, {0.1, 1e300, -2.5})};
  EXPECT_EQ(to_text(calls), "gfxtrace 1\nglVertex3f 1 0.1 1e+20\nglVertex3d 0.1 1e+300 -2.5\n");
}

TEST(TraceRoundTrip, DataBlocksWrapAtTwelveValues) {
  std::vector<uint8_t> bytes(25, 7);
  const std::string text = to_text({make_data(1, ElemType::U8, bytes.data(), bytes.size())});
  EXPECT_THAT(text, HasSubstr("data 1 u8 25\n  7 7 7 7 7 7 7 7 7 7 7 7\n  7 7 7 7 7 7 7 7 7 7 7 7\n  7\n"));
}

TEST(TraceWriter, RejectsCallsThatCouldNotBeReadBack) {
  std::ostringstream s;
  auto w = make_text_writer(s);
  Call c = make_call(CallId::glColor3ub, {1, 2, 3});
  c.args[0] = Arg::make_uint(ArgKind::UByte, 300);
  EXPECT_THROW(w->write(c), std::invalid_argument);
  Call win = make_call(CallId::window, {0, 480});
  EXPECT_THROW(w->write(win), std::invalid_argument);
  Call u;
  u.id = CallId::unmodelled;
  u.data = {'a', ' ', 'b'};
  EXPECT_THROW(w->write(u), std::invalid_argument);
  auto b = make_binary_writer(s);
  Call ref = make_call(CallId::glVertexPointer, {3, 0x1406, 0, 0});
  ref.args[3].ref.offset = 4;  // a null pointer with an offset
  EXPECT_THROW(b->write(ref), std::invalid_argument);
}

TEST(TraceWriter, PicksTheFormByExtension) {
  TempDir dir;
  EXPECT_THROW(create_trace_writer(dir.file("a.txt")), std::invalid_argument);
  EXPECT_THROW(create_trace_writer(dir.file("no/such/folder/a.gtr")), std::runtime_error);
  for (const char* name : {"a.gtr", "a.gtrb"}) {
    auto w = create_trace_writer(dir.file(name));
    w->write(make_call(CallId::present));
    w->finish();
    const auto calls = read_all(dir.file(name));
    ASSERT_EQ(calls.size(), 1u);
    EXPECT_EQ(calls[0].id, CallId::present);
  }
  EXPECT_EQ(read_file(dir.file("a.gtr")), "gfxtrace 1\npresent\n");
  EXPECT_EQ(open_trace(dir.file("a.gtrb"))->format(), TraceFormat::Binary);
}

TEST(TraceWriter, ReportsAFailedWrite) {
  std::ofstream full("/dev/full", std::ios::binary);
  if (!full) GTEST_SKIP() << "no /dev/full here";
  for (auto make : {make_text_writer, make_binary_writer}) {
    auto w = make(full);
    w->write(make_call(CallId::present));
    EXPECT_THROW(w->finish(), std::runtime_error);
    full.clear();
  }
}

}  // namespace
}  // namespace gfx::trace::test
