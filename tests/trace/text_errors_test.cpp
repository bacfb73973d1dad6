// Every kind of bad .gtr input gives FILE:LINE:COL (the offending token's
// column) and says what was expected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "trace_io.h"
#include "trace_test_util.h"

namespace gfx::trace::test {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

class TextErrors : public ::testing::Test {
 protected:
  // The error of a file holding `bytes` exactly.
  std::string error_of_file(const std::string& bytes) {
    write_file(dir_.file("t.gtr"), bytes);
    return read_error(dir_.file("t.gtr"));
  }
  // The error of a trace whose header is followed by `body` (line 2 on).
  std::string error_of(const std::string& body) { return error_of_file("gfxtrace 1\n" + body); }
  std::string at(int line, int col) const {
    return dir_.file("t.gtr") + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
  }
  TempDir dir_;
};

TEST_F(TextErrors, Header) {
  EXPECT_THAT(error_of_file("gfxtrace\nglFlush\n"),
              StartsWith(at(1, 9) + "expected the header line 'gfxtrace 1'"));
  EXPECT_THAT(error_of_file("gfxtrace1\n"), StartsWith(at(1, 1) + "expected the header line"));
  EXPECT_THAT(error_of_file("gfxtrace one\n"), StartsWith(at(1, 10) + "expected the header line"));
  EXPECT_THAT(error_of_file("gfxtrace 1 2\n"), StartsWith(at(1, 12) + "expected the header line"));
  EXPECT_THAT(error_of_file("gfx"), StartsWith(at(1, 1) + "expected the header line"));
}

TEST_F(TextErrors, FutureVersion) {
  EXPECT_EQ(error_of_file("gfxtrace 2\nglFlush\n"),
            at(1, 10) + "unsupported trace version 2 (this gfxsim reads version 1)");
  EXPECT_THAT(error_of_file("gfxtrace 99999999999999999999999\n"),
              HasSubstr("unsupported trace version 99999999999999999999999"));
}

TEST_F(TextErrors, UnknownCall) {
  EXPECT_EQ(error_of("glFlush\n  glVertx3f 1 2 3\n"),
            at(3, 3) + "unknown call 'glVertx3f' (did you mean glVertex3f?)");
  EXPECT_EQ(error_of("fooBarBaz\n"), at(2, 1) + "unknown call 'fooBarBaz'");
  EXPECT_EQ(error_of("1 2 3\n"), at(2, 1) + "expected a call name, got '1'");
  EXPECT_EQ(error_of(std::string("glFl\0ush\n", 9)), at(2, 1) + "unknown call 'glFl\\x00ush' (did you mean glFlush?)");
}

TEST_F(TextErrors, ArgumentCounts) {
  EXPECT_EQ(error_of("glVertex3f 1 2 3 4\n"), at(2, 18) + "glVertex3f takes 3 arguments, got 4");
  EXPECT_EQ(error_of("glVertex3f 1 2 3 4 5 6\n"), at(2, 18) + "glVertex3f takes 3 arguments, got 6");
  EXPECT_EQ(error_of("glVertex3f 1 2\n"), at(2, 15) + "glVertex3f takes 3 arguments, got 2");
  EXPECT_EQ(error_of("glVertex3f 1 2"), at(2, 15) + "glVertex3f takes 3 arguments, got 2");
  EXPECT_EQ(error_of("glVertex3f 1 2 # 3\n"), at(2, 19) + "glVertex3f takes 3 arguments, got 2");
  EXPECT_EQ(error_of("glFlush now\n"), at(2, 9) + "glFlush takes 0 arguments, got 1");
  EXPECT_EQ(error_of("glEnable\n"), at(2, 9) + "glEnable takes 1 argument, got 0");
  EXPECT_EQ(error_of("glLoadMatrixf 1 2 3\n"), at(2, 20) + "glLoadMatrixf takes 16 arguments, got 3");
  EXPECT_EQ(error_of("glLightfv GL_LIGHT0\n"), at(2, 20) + "glLightfv takes at least 3 arguments, got 1");
}

TEST_F(TextErrors, Lists) {
  EXPECT_EQ(error_of("glLightfv GL_LIGHT0 GL_POSITION 1 2 3\n"),
            at(2, 38) + "glLightfv GL_POSITION takes 4 values, got 3");
  EXPECT_EQ(error_of("glLightfv GL_LIGHT0 GL_POSITION 1 2 3 4 5\n"),
            at(2, 41) + "glLightfv GL_POSITION takes 4 values, got 5");
  EXPECT_EQ(error_of("glLightfv GL_LIGHT0 GL_FOG_COLOR 1 2 3 4\n"),
            at(2, 21) + "glLightfv does not take the parameter GL_FOG_COLOR");
  EXPECT_EQ(error_of("glMaterialiv GL_FRONT 0x9999 1\n"),
            at(2, 23) + "glMaterialiv does not take the parameter 0x9999");
}

TEST_F(TextErrors, BadNumbers) {
  EXPECT_EQ(error_of("glVertex3f 1 2 x\n"),
            at(2, 16) + "glVertex3f argument 3: expected a GLfloat (a decimal number, inf, nan or nan:0xBITS), got 'x'");
  EXPECT_THAT(error_of("glVertex3f 1 1.0.0 2\n"), StartsWith(at(2, 14) + "glVertex3f argument 2: expected a GLfloat"));
  EXPECT_THAT(error_of("glVertex3f 1 0x10 2\n"), StartsWith(at(2, 14) + "glVertex3f argument 2: expected a GLfloat"));
  EXPECT_THAT(error_of("glVertex3f 1 infinity 2\n"), StartsWith(at(2, 14) + "glVertex3f argument 2: expected a GLfloat"));
  EXPECT_THAT(error_of("glVertex3f 1 --1 2\n"), StartsWith(at(2, 14) + "glVertex3f argument 2: expected a GLfloat"));
  EXPECT_THAT(error_of("glVertex3i 1 1.5 2\n"),
              StartsWith(at(2, 14) + "glVertex3i argument 2: expected a GLint (a decimal or 0x hex integer), got '1.5'"));
  EXPECT_THAT(error_of("glVertex3i 1 0x 2\n"), StartsWith(at(2, 14) + "glVertex3i argument 2: expected a GLint"));
}

TEST_F(TextErrors, NumbersThatDoNotFit) {
  EXPECT_EQ(error_of("glColor3ub 300 0 0\n"), at(2, 12) + "glColor3ub argument 1: value 300 does not fit in GLubyte");
  EXPECT_EQ(error_of("glColor3ub -1 0 0\n"), at(2, 12) + "glColor3ub argument 1: value -1 does not fit in GLubyte");
  EXPECT_EQ(error_of("glColor3b 0 -129 0\n"), at(2, 13) + "glColor3b argument 2: value -129 does not fit in GLbyte");
  EXPECT_EQ(error_of("glVertex2s 32768 0\n"), at(2, 12) + "glVertex2s argument 1: value 32768 does not fit in GLshort");
  EXPECT_EQ(error_of("glColor3us 0 0 0x10000\n"), at(2, 16) + "glColor3us argument 3: value 0x10000 does not fit in GLushort");
  EXPECT_EQ(error_of("glVertex2i 2147483648 0\n"), at(2, 12) + "glVertex2i argument 1: value 2147483648 does not fit in GLint");
  EXPECT_EQ(error_of("glVertex2i -2147483649 0\n"), at(2, 12) + "glVertex2i argument 1: value -2147483649 does not fit in GLint");
  EXPECT_EQ(error_of("glCallList 4294967296\n"), at(2, 12) + "glCallList argument 1: value 4294967296 does not fit in GLuint");
  EXPECT_EQ(error_of("glCallList 99999999999999999999999\n"),
            at(2, 12) + "glCallList argument 1: value 99999999999999999999999 does not fit in GLuint");
  EXPECT_EQ(error_of("glVertex2f 1e39 0\n"), at(2, 12) + "glVertex2f argument 1: value 1e39 does not fit in GLfloat");
  EXPECT_EQ(error_of("glVertex2f -3.5e38 0\n"), at(2, 12) + "glVertex2f argument 1: value -3.5e38 does not fit in GLfloat");
  EXPECT_EQ(error_of("glVertex2d 1e309 0\n"), at(2, 12) + "glVertex2d argument 1: value 1e309 does not fit in GLdouble");
  EXPECT_EQ(error_of("glVertex2f 1e-50 0\n"),
            at(2, 12) + "glVertex2f argument 1: value 1e-50 is too small for GLfloat (it would round to 0)");
  EXPECT_EQ(error_of("glEnable 0x100000000\n"), at(2, 10) + "glEnable argument 1: value 0x100000000 does not fit in GLenum");
  EXPECT_EQ(error_of("glDepthMask 256\n"), at(2, 13) + "glDepthMask argument 1: value 256 does not fit in GLboolean");
}

TEST_F(TextErrors, NanSpellings) {
  EXPECT_EQ(error_of("glVertex2f nan:0x3F800000 0\n"),
            at(2, 12) + "glVertex2f argument 1: 'nan:0x3F800000' is not a NaN bit pattern of GLfloat");
  EXPECT_THAT(error_of("glVertex2f nan:0x1FFC00000 0\n"),
              StartsWith(at(2, 12) + "glVertex2f argument 1: expected nan:0xBITS with at most 8 hex digits for GLfloat"));
  EXPECT_THAT(error_of("glVertex2f -nan:0x7FC00001 0\n"), StartsWith(at(2, 12) + "glVertex2f argument 1: expected a GLfloat"));
  EXPECT_THAT(error_of("glVertex2f nan:0x 0\n"), StartsWith(at(2, 12) + "glVertex2f argument 1: expected nan:0xBITS"));
}

TEST_F(TextErrors, Enums) {
  EXPECT_EQ(error_of("glEnable GL_LIGHTNIG\n"),
            at(2, 10) + "glEnable argument 1: unknown enum 'GL_LIGHTNIG' (did you mean GL_LIGHTING?)");
  EXPECT_EQ(error_of("glEnable lighting\n"),
            at(2, 10) + "glEnable argument 1: expected a GL enum name (GL_...) or a number, got 'lighting'");
  EXPECT_EQ(error_of("glClear GL_COLOR_BUFER_BIT\n"),
            at(2, 9) + "glClear argument 1: unknown bit name 'GL_COLOR_BUFER_BIT' (did you mean GL_COLOR_BUFFER_BIT?)");
  EXPECT_EQ(error_of("glClear GL_COLOR_BUFFER_BIT||GL_DEPTH_BUFFER_BIT\n"),
            at(2, 9) + "glClear argument 1: expected bit names or numbers joined by '|', got 'GL_COLOR_BUFFER_BIT||GL_DEPTH_BUFFER_BIT'");
  EXPECT_THAT(error_of("glClear GL_COLOR_BUFFER_BIT|\n"), HasSubstr("expected bit names or numbers joined by '|'"));
  EXPECT_EQ(error_of("glDepthMask yes\n"),
            at(2, 13) + "glDepthMask argument 1: expected GL_TRUE, GL_FALSE or a number 0..255, got 'yes'");
}

TEST_F(TextErrors, DataReferences) {
  const std::string pre = "glVertexPointer 3 GL_FLOAT 0 ";
  EXPECT_EQ(error_of(pre + "@0\n"), at(2, 30) + "glVertexPointer argument 4: data block id must be 1..4294967295 in '@0'");
  EXPECT_EQ(error_of(pre + "@4294967296\n"), at(2, 30) + "glVertexPointer argument 4: data block id must be 1..4294967295 in '@4294967296'");
  EXPECT_EQ(error_of(pre + "@5+4294967296\n"), at(2, 30) + "glVertexPointer argument 4: data offset must be 0..4294967295 in '@5+4294967296'");
  for (const char* bad : {"5", "@", "@x", "@5+", "@5+-1", "@-5", "NULL", "@5-1"})
    EXPECT_EQ(error_of(pre + bad + "\n"),
              at(2, 30) + "glVertexPointer argument 4: expected a data reference (@ID, @ID+OFFSET or null), got '" + bad + "'")
        << bad;
}

TEST_F(TextErrors, WindowSize) {
  EXPECT_EQ(error_of("window 0 480\n"), at(2, 8) + "window size must be 1..16384 pixels a side, got 0");
  EXPECT_EQ(error_of("window 640 16385\n"), at(2, 12) + "window size must be 1..16384 pixels a side, got 16385");
}

TEST_F(TextErrors, DataBlocks) {
  EXPECT_EQ(error_of("data\n"), at(2, 5) + "data takes 3 arguments (ID TYPE COUNT), got 0");
  EXPECT_EQ(error_of("data 1 u8\n"), at(2, 10) + "data takes 3 arguments (ID TYPE COUNT), got 2");
  EXPECT_EQ(error_of("data 1 u8 1 2\n1\n"), at(2, 13) + "data takes 3 arguments (ID TYPE COUNT), got 4");
  EXPECT_EQ(error_of("data 0 u8 1\n1\n"), at(2, 6) + "data block id must be 1..4294967295, got '0'");
  EXPECT_EQ(error_of("data 4294967296 u8 1\n1\n"), at(2, 6) + "data block id must be 1..4294967295, got '4294967296'");
  EXPECT_EQ(error_of("data 1 f16 1\n1\n"),
            at(2, 8) + "unknown data element type 'f16' (expected u8 i8 u16 i16 u32 i32 f32 f64)");
  EXPECT_EQ(error_of("data 1 u8 -1\n"), at(2, 11) + "data value count must be a number >= 0, got '-1'");
  EXPECT_EQ(error_of("data 1 f64 200000000\n"),
            at(2, 12) + "data 1: 200000000 f64 values would be over the 1 GiB block limit");
  EXPECT_EQ(error_of("data 1 u8 99999999999999999999\n"),
            at(2, 11) + "data value count must be a number >= 0, got '99999999999999999999'");
}

TEST_F(TextErrors, DataBlockValues) {
  // The file ends before COUNT values.
  EXPECT_EQ(error_of("glFlush\ndata 5 u8 9000\n1 2 3 4\n5 6 7 8\n"),
            at(6, 1) + "data 5 (line 3) expects 9000 values, got 8");
  // A call comes before COUNT values.
  EXPECT_EQ(error_of("data 5 f32 4\n1 2 3\nglFlush\n"), at(4, 1) + "data 5 (line 2) expects 4 values, got 3");
  EXPECT_EQ(error_of("data 5 u8 3\n1 2 300\n"), at(3, 5) + "data 5 value 3: value 300 does not fit in u8");
  EXPECT_EQ(error_of("data 5 i8 1\n-129\n"), at(3, 1) + "data 5 value 1: value -129 does not fit in i8");
  EXPECT_EQ(error_of("data 5 u32 1\n4294967296\n"), at(3, 1) + "data 5 value 1: value 4294967296 does not fit in u32");
  EXPECT_THAT(error_of("data 5 i32 2\n1 1.5\n"),
              StartsWith(at(3, 3) + "data 5 value 2: expected a i32 (a decimal or 0x hex integer), got '1.5'"));
  EXPECT_EQ(error_of("data 5 f32 1\n1e39\n"), at(3, 1) + "data 5 value 1: value 1e39 does not fit in f32");
  EXPECT_EQ(error_of("data 5 f32 2\n1 2 3\n"), at(3, 5) + "data 5 (line 2) has more than 2 values");
  EXPECT_EQ(error_of("data 5 f32 2\n1 2 glFlush\n"), at(3, 5) + "data 5 (line 2) has more than 2 values");
}

TEST_F(TextErrors, Unmodelled) {
  EXPECT_EQ(error_of("unmodelled\n"), at(2, 11) + "unmodelled takes 1 argument (the recorded call's name), got 0");
  EXPECT_EQ(error_of("unmodelled a b\n"), at(2, 14) + "unmodelled takes 1 argument (the recorded call's name), got 2");
  EXPECT_EQ(error_of("unmodelled " + std::string(256, 'a') + "\n"),
            at(2, 12) + "unmodelled call name must be 1..255 printable ASCII bytes, got '" + std::string(40, 'a') + "...'");
  EXPECT_THAT(error_of(std::string("unmodelled a\x01z\n")), StartsWith(at(2, 12) + "unmodelled call name must be"));
}

TEST_F(TextErrors, HugeTokensAndLines) {
  EXPECT_EQ(error_of("glFlush\nglVertex3f 1 2 " + std::string(5000, '7') + "\n"),
            at(3, 16) + "token longer than 4096 bytes");
  // A line of megabytes: the reader streams it and counts what is too many.
  std::string line = "glVertex3f";
  for (int k = 0; k < 600000; ++k) line += " 1.5";
  EXPECT_EQ(error_of(line + "\n"), at(2, 24) + "glVertex3f takes 3 arguments, got 600000");
  // A comment of megabytes is fine.
  write_file(dir_.file("c.gtr"), "gfxtrace 1\n#" + std::string(3 << 20, 'c') + "\nglFlush\n");
  const auto calls = read_all(dir_.file("c.gtr"));
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0].source_pos, 3u);
}

TEST_F(TextErrors, TruncatedText) {
  EXPECT_EQ(error_of("glVertex3f 1 2"), at(2, 15) + "glVertex3f takes 3 arguments, got 2");
  EXPECT_EQ(error_of("data 1 f32 3\n1 2"), at(3, 4) + "data 1 (line 2) expects 3 values, got 2");
  EXPECT_THAT(error_of("glLightfv GL_LIGHT0 GL_POS"), StartsWith(at(2, 21) + "glLightfv argument 2: unknown enum 'GL_POS'"));
}

}  // namespace
}  // namespace gfx::trace::test
