// The format layer on exact bytes: headers of every version, every value type,
// chunk boundaries anywhere, and broken streams with the offset they broke at.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <regex>

#include "test_util.h"

namespace gfx::trace::testing {
namespace {

using ::testing::HasSubstr;

constexpr uint32_t kGL_LIGHTING = 0x0B50;

std::string expect_error(const std::string& bytes, const std::string& what) {
  const std::string path = write_temp(bytes);
  std::string message;
  try {
    ReadResult r = read_all(path);
    message = r.error;
  } catch (const TraceError& e) {
    message = e.what();  // thrown while opening
  }
  EXPECT_THAT(message, HasSubstr(what));
  EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
  return message;
}

uint64_t offset_in(const std::string& message) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(message, m, std::regex(": offset ([0-9]+): error: "))) << message;
  return m.empty() ? 0 : std::stoull(m[1]);
}

TEST(ApitraceFormat, HeaderOnlyIsAnEmptyTrace) {
  TraceBuilder b(6, {{"process.name", "/usr/bin/glxgears"}, {"gl.version", "4.5"}});
  ApitraceReader r(write_temp(b.file_bytes()));
  Call c;
  EXPECT_FALSE(r.next(c));
  EXPECT_EQ(r.version(), 6u);
  EXPECT_EQ(r.properties().at("process.name"), "/usr/bin/glxgears");
  EXPECT_EQ(r.properties().at("gl.version"), "4.5");
  EXPECT_EQ(r.apitrace_calls(), 0u);
}

TEST(ApitraceFormat, EveryValueTypeParses) {
  TraceBuilder b;
  const std::vector<V> args = {
      Null(), Bool(false), Bool(true), I(-5), I(7), F(1.5f), D(2.25), Str("hello"),
      Blob("\x01\x02\x03", 3), E(0x1406), Bits(3), Arr({I(1), Arr({F(2), F(3)}), Str("x")}), Ptr(0xdeadbeef),
      Repr(Str("GL_FLOAT"), E(0x1406)), WStr(U"wide\u00e9"), Struct({I(1), D(2), Str("m")}),
  };
  b.call("glFancyEXT", args);
  b.call("glFancyEXT", args);  // every signature now by id only
  ApitraceReader r(write_temp(b.file_bytes()));
  ReadResult res = read_all(r);
  ASSERT_EQ(res.error, "");
  ASSERT_EQ(res.calls.size(), 2u);
  EXPECT_EQ(res.calls[0].id, CallId::unmodelled);
  EXPECT_EQ(std::string(res.calls[0].data.begin(), res.calls[0].data.end()), "glFancyEXT");
  EXPECT_EQ(r.calls_by_name().at("glFancyEXT"), 2u);
  EXPECT_EQ(r.unmodelled_by_name().at("glFancyEXT"), 2u);
}

// Versions 0-5 differ in enums (one name per signature before 3), thread ids
// (a call detail before 4) and the header (no properties before 6).
TEST(ApitraceFormat, OlderVersionsGiveTheSameCalls) {
  for (uint64_t version = 0; version <= 6; ++version) {
    SCOPED_TRACE(version);
    TraceBuilder b(version);
    b.call("glEnable", {E(kGL_LIGHTING)});
    b.enter("glVertex3f", {F(1), F(2), F(3)}, false, /*thread=*/3);
    b.leave(1);
    b.call("glEnable", {E(kGL_LIGHTING)});
    b.call("glEnable", {E(0x0B71)});
    ReadResult res = read_all(write_temp(b.file_bytes()));
    ASSERT_EQ(res.error, "");
    ASSERT_EQ(res.calls.size(), 4u);
    EXPECT_EQ(res.calls[0], make_call(CallId::glEnable, {kGL_LIGHTING}));
    EXPECT_EQ(res.calls[1], make_call(CallId::glVertex3f, {1, 2, 3}));
    EXPECT_EQ(res.calls[2], make_call(CallId::glEnable, {kGL_LIGHTING}));
    EXPECT_EQ(res.calls[3], make_call(CallId::glEnable, {0x0B71}));
  }
}

TEST(ApitraceFormat, ValuesSplitAcrossChunksReadTheSame) {
  TraceBuilder b;
  std::vector<uint8_t> blob(5000);
  for (size_t k = 0; k < blob.size(); ++k) blob[k] = static_cast<uint8_t>(k * 7);
  for (int k = 0; k < 50; ++k) {
    b.call("glVertex3f", {F(static_cast<float>(k)), F(0.5f), F(-1e30f)});
    b.call("glLightfv", {E(0x4000), E(0x1203), Arr({F(1), F(2), F(3), F(4)})});
    b.call("glTexImage2D", {E(0x0DE1), I(0), I(0x1908), I(25), I(50), I(0), E(0x1908), E(0x1401),
                            Blob(blob.data(), blob.size())});
  }
  const ReadResult whole = read_all(write_temp(b.file_bytes()));
  ASSERT_EQ(whole.error, "");
  ASSERT_EQ(whole.calls.size(), 200u);
  for (size_t chunk : {1u, 2u, 7u, 4096u}) {
    SCOPED_TRACE(chunk);
    const ReadResult cut = read_all(write_temp(b.file_bytes(chunk), "." + std::to_string(chunk) + ".trace"));
    ASSERT_EQ(cut.error, "");
    ASSERT_EQ(cut.calls.size(), whole.calls.size());
    for (size_t k = 0; k < cut.calls.size(); ++k) EXPECT_EQ(cut.calls[k], whole.calls[k]) << k;
  }
}

TEST(ApitraceFormat, CallsComeOutInLeaveOrder) {
  TraceBuilder b;
  const uint64_t a = b.enter("glVertex2f", {F(1), F(1)}, false, 1);
  const uint64_t c = b.enter("glVertex2f", {F(2), F(2)}, false, 2);
  b.leave(c);
  b.leave(a);
  ReadResult res = read_all(write_temp(b.file_bytes()));
  ASSERT_EQ(res.error, "");
  ASSERT_EQ(res.calls.size(), 2u);
  EXPECT_EQ(res.calls[0], make_call(CallId::glVertex2f, {2, 2}));
  EXPECT_EQ(res.calls[1], make_call(CallId::glVertex2f, {1, 1}));
}

TEST(ApitraceFormat, CallEnteredButNotLeftIsYieldedAsIncomplete) {
  TraceBuilder b;
  b.call("glVertex2f", {F(1), F(1)});
  b.enter("glVertex2f", {F(2), F(2)});
  ApitraceReader r(write_temp(b.file_bytes()));
  ReadResult res = read_all(r);
  EXPECT_EQ(res.error, "");
  ASSERT_EQ(res.calls.size(), 2u);
  EXPECT_EQ(r.incomplete_calls(), 1u);
}

TEST(ApitraceFormat, FutureVersionIsRejected) {
  TraceBuilder b(7);
  expect_error(b.file_bytes(), "unsupported apitrace format version 7");
}

TEST(ApitraceFormat, BadContainers) {
  expect_error("", "not an apitrace snappy trace");
  expect_error("xy12345", "not an apitrace snappy trace");
  expect_error("at", "empty trace stream");
  expect_error(std::string("at\x05\x00", 4), "truncated snappy chunk header");
  expect_error(std::string("at\x00\x00\x00\x00", 6), "snappy chunk of length 0");
  expect_error(std::string("at\x10\x00\x00\x00\x01", 7), "file truncated in the snappy chunk at file offset 2");
  expect_error(std::string("at\x03\x00\x00\x00\xff\xff\xff", 9), "corrupt snappy chunk");
  expect_error(std::string("\x1f\x8b\x08\x00", 4), "a gzip-compressed apitrace trace");
  expect_error(std::string("\x28\xb5\x2f\xfd", 4), "a zstd-compressed apitrace trace");
}

TEST(ApitraceFormat, BrokenEventsNameTheirOffset) {
  TraceBuilder good;
  good.call("glVertex2f", {F(1), F(1)});
  const size_t clean = good.stream().size();

  TraceBuilder unknown_event = good;
  unknown_event.byte(7);
  EXPECT_EQ(offset_in(expect_error(unknown_event.file_bytes(), "unknown event type 7")), clean);

  TraceBuilder orphan_leave = good;
  orphan_leave.leave(42);
  EXPECT_EQ(offset_in(expect_error(orphan_leave.file_bytes(), "leave event for call 42, which was not entered")),
            clean);

  TraceBuilder bad_detail = good;
  bad_detail.byte(0);
  bad_detail.uint(0);
  bad_detail.signature("glVertex2f", 2);
  bad_detail.byte(9);
  expect_error(bad_detail.file_bytes(), "unknown call detail 9 in glVertex2f");

  TraceBuilder bad_type = good;
  bad_type.byte(0);
  bad_type.uint(0);
  bad_type.signature("glVertex2f", 2);
  bad_type.byte(1);
  bad_type.uint(0);
  bad_type.byte(0x20);
  EXPECT_EQ(offset_in(expect_error(bad_type.file_bytes(), "unknown value type 32")), bad_type.stream().size() - 1);

  TraceBuilder bad_arg = good;
  bad_arg.byte(0);
  bad_arg.uint(0);
  bad_arg.signature("glVertex2f", 2);
  bad_arg.byte(1);
  bad_arg.uint(5);
  expect_error(bad_arg.file_bytes(), "argument 5 of glVertex2f, which has 2 arguments");

  TraceBuilder long_int = good;
  long_int.byte(1);
  for (int k = 0; k < 11; ++k) long_int.byte(0xff);
  long_int.byte(0);
  expect_error(long_int.file_bytes(), "variable-length integer longer than 64 bits");

  TraceBuilder huge_id = good;
  huge_id.byte(0);
  huge_id.uint(0);
  huge_id.uint(1ull << 40);
  expect_error(huge_id.file_bytes(), "function signature id 1099511627776 is too large");

  TraceBuilder cut = good;
  cut.byte(0);
  cut.uint(0);
  cut.signature("glVertex3f", 3);
  cut.byte(1);
  cut.uint(0);
  cut.byte(5);  // a float, with only two of its four bytes
  cut.byte(0);
  cut.byte(0);
  EXPECT_EQ(offset_in(expect_error(cut.file_bytes(), "unexpected end of the trace")), cut.stream().size());
}

TEST(ApitraceFormat, CallsBeforeABreakAreYielded) {
  TraceBuilder b;
  b.call("glVertex2f", {F(1), F(1)});
  b.call("glXSwapBuffers", {Ptr(1), I(2)});
  b.byte(0x42);
  const ReadResult res = read_all(write_temp(b.file_bytes()));
  EXPECT_THAT(res.error, HasSubstr("unknown event type 66"));
  // The swap before any make-current gets glretrace's default window.
  ASSERT_EQ(res.calls.size(), 3u);
  EXPECT_EQ(res.calls[1], make_call(CallId::window, {32, 32}));
  EXPECT_EQ(res.calls[2].id, CallId::present);
}

TEST(ApitraceFormat, DeepNestingIsAnErrorNotACrash) {
  TraceBuilder b;
  b.byte(0);
  b.uint(0);
  b.signature("glFoo", 1);
  b.byte(1);
  b.uint(0);
  for (int k = 0; k < 100000; ++k) {
    b.byte(0x0b);
    b.uint(1);
  }
  expect_error(b.file_bytes(), "values nested more than 64 deep");
}

TEST(ApitraceFormat, IsApitraceLooksAtTheMagic) {
  const std::string good = TraceBuilder().file_bytes();
  EXPECT_TRUE(is_apitrace(reinterpret_cast<const uint8_t*>(good.data()), good.size()));
  const uint8_t text[] = "gfxtrace 1\n";
  EXPECT_FALSE(is_apitrace(text, sizeof text - 1));
  const uint8_t zero_chunk[] = {'a', 't', 0, 0, 0, 0};
  EXPECT_FALSE(is_apitrace(zero_chunk, 6));
  EXPECT_FALSE(is_apitrace(text, 0));
}

}  // namespace
}  // namespace gfx::trace::testing
