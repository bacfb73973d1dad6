// open_trace tells the forms apart by their first bytes and gives a clear
// error naming the file for anything that is not a trace.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "trace_io.h"
#include "trace_test_util.h"

namespace gfx::trace::test {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

std::string open_error(const std::string& path) {
  try {
    open_trace(path);
  } catch (const TraceError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << " opened";
  return "";
}

TEST(OpenTrace, MissingFile) {
  TempDir dir;
  EXPECT_EQ(open_error(dir.file("nope.gtr")), dir.file("nope.gtr") + ": error: cannot open: No such file or directory");
}

TEST(OpenTrace, Folder) {
  TempDir dir;
  EXPECT_EQ(open_error(dir.path().string()), dir.path().string() + ": error: is a folder, not a trace file");
}

TEST(OpenTrace, EmptyFile) {
  TempDir dir;
  write_file(dir.file("empty.gtr"), "");
  EXPECT_EQ(open_error(dir.file("empty.gtr")),
            dir.file("empty.gtr") + ": error: empty file (expected a gfxsim trace: text starting with "
                                     "'gfxtrace 1' or binary starting with 'GTRB')");
}

TEST(OpenTrace, UnknownMagic) {
  TempDir dir;
  write_file(dir.file("x.gtr"), std::string("\x89PNG\r\n\x1a\n\0\0", 10));
  EXPECT_EQ(open_error(dir.file("x.gtr")),
            dir.file("x.gtr") + ": error: not a gfxsim trace: it starts with '\\x89PNG\\x0D\\x0A\\x1A\\x0A' "
                                 "(expected 'gfxtrace 1' for the text form or 'GTRB' for the binary form)");
}

TEST(OpenTrace, ApitraceIsRecognised) {
  TempDir dir;
  write_file(dir.file("a.trace"), std::string("at\0\0\0\0", 6));
  EXPECT_THAT(open_error(dir.file("a.trace")), HasSubstr("apitrace"));
}

TEST(OpenTrace, FormIsToldByContentNotName) {
  TempDir dir;
  const std::vector<Call> calls{make_call(CallId::glFlush)};
  write_file(dir.file("binary.gtr"), to_binary(calls));
  write_file(dir.file("text.gtrb"), to_text(calls));
  write_file(dir.file("noext"), to_text(calls));
  EXPECT_EQ(open_trace(dir.file("binary.gtr"))->format(), TraceFormat::Binary);
  EXPECT_EQ(open_trace(dir.file("text.gtrb"))->format(), TraceFormat::Text);
  EXPECT_EQ(read_all(dir.file("noext")).size(), 1u);
}

TEST(OpenTrace, ReportsSizeAndProgress) {
  TempDir dir;
  const std::string text = to_text(every_call_trace());
  write_file(dir.file("a.gtr"), text);
  auto r = open_trace(dir.file("a.gtr"));
  EXPECT_EQ(r->path(), dir.file("a.gtr"));
  EXPECT_EQ(r->file_size(), text.size());
  Call c;
  uint64_t last = 0;
  while (r->next(c)) {
    EXPECT_GE(r->bytes_consumed(), last);
    last = r->bytes_consumed();
  }
  EXPECT_EQ(r->bytes_consumed(), text.size());
  EXPECT_FALSE(r->next(c));  // stays at the end
}

}  // namespace
}  // namespace gfx::trace::test
