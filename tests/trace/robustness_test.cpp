// Whatever the bytes, a reader returns calls or throws TraceError: never a
// crash, a hang or another exception. Seeded, so failures reproduce. Run
// under -DGFXSIM_SANITIZE=ON to catch memory errors too.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "trace_io.h"
#include "trace_test_util.h"

namespace gfx::trace::test {
namespace {

using ::testing::HasSubstr;

// Reads to the end; true if the trace was valid, false on a TraceError.
bool read_through(const std::string& path, std::string* message = nullptr) {
  try {
    auto r = open_trace(path);
    Call c;
    size_t n = 0;
    while (r->next(c)) ++n;
    return true;
  } catch (const TraceError& e) {
    if (message) *message = e.what();
    return false;
  }
}

std::string random_bytes(std::mt19937& rng, size_t n) {
  std::string s(n, '\0');
  for (auto& ch : s) ch = static_cast<char>(rng() & 0xFF);
  return s;
}

TEST(TraceRobustness, RandomBytes) {
  TempDir dir;
  std::mt19937 rng(1234);
  const std::string path = dir.file("r");
  for (int k = 0; k < 300; ++k) {
    const size_t n = rng() % 4000;
    std::string prefix;
    if (k % 3 == 1) prefix = "gfxtrace 1\n";
    if (k % 3 == 2) prefix = std::string("GTRB\x01\x00\x00\x00", 8);
    write_file(path, prefix + random_bytes(rng, n));
    std::string message;
    if (!read_through(path, &message)) {
      EXPECT_THAT(message, HasSubstr(path)) << "case " << k;
    }
  }
}

// Random text made of trace-like words, so the parser gets deep.
TEST(TraceRobustness, RandomWords) {
  TempDir dir;
  std::mt19937 rng(99);
  const std::string words[] = {"glVertex3f", "glBegin", "data", "1", "-1", "0x10", "1e39", "nan", "nan:0x7FC00001",
                         "@1", "@1+2", "null", "GL_TRIANGLES", "GL_LIGHT0", "GL_POSITION", "glLightfv",
                         "u8", "f32", "unmodelled", "#", "\n", "\n", " ", "\t", "\r", "window", "300",
                         "GL_COLOR_BUFFER_BIT|", "present", "glLoadMatrixd", "99999999999999999999",
                           std::string(1, '\0')};
  const std::string path = dir.file("w.gtr");
  for (int k = 0; k < 500; ++k) {
    std::string text = "gfxtrace 1\n";
    const size_t n = rng() % 200;
    for (size_t w = 0; w < n; ++w) {
      text += words[rng() % std::size(words)];
      text += ' ';
    }
    write_file(path, text);
    std::string message;
    if (!read_through(path, &message)) {
      EXPECT_THAT(message, HasSubstr(path + ":")) << "case " << k;
    }
  }
}

// A valid trace with random bytes changed: decodes or fails cleanly.
TEST(TraceRobustness, MutatedTraces) {
  TempDir dir;
  std::mt19937 rng(7);
  std::vector<Call> calls;
  for (const auto& c : every_call_trace())
    if (calls.size() < 600) calls.push_back(c);
  const std::string forms[] = {to_text(calls), to_binary(calls)};
  const std::string path = dir.file("m");
  for (int k = 0; k < 400; ++k) {
    std::string bytes = forms[k % 2];
    const int flips = 1 + static_cast<int>(rng() % 8);
    for (int f = 0; f < flips; ++f) bytes[8 + rng() % (bytes.size() - 8)] = static_cast<char>(rng() & 0xFF);
    write_file(path, bytes);
    std::string message;
    if (!read_through(path, &message)) {
      EXPECT_THAT(message, HasSubstr(path)) << "case " << k;
    }
  }
}

TEST(TraceRobustness, TextCutAtEveryByte) {
  TempDir dir;
  std::vector<Call> calls;
  for (const auto& c : every_call_trace())
    if (calls.size() < 150) calls.push_back(c);
  const std::string text = to_text(calls);
  const std::string path = dir.file("cut.gtr");
  size_t errors = 0;
  for (size_t n = 1; n < text.size(); ++n) {
    write_file(path, text.substr(0, n));
    std::string message;
    if (!read_through(path, &message)) {
      ++errors;
      ASSERT_THAT(message, HasSubstr(path + ":")) << "cut at " << n;
    }
  }
  EXPECT_GT(errors, 0u);  // most cuts fall inside a call or a data block
}

TEST(TraceRobustness, HugeDeclaredCountsDoNotAllocate) {
  TempDir dir;
  // 1 GiB of u8 declared, a few values given: the reader must fail fast.
  write_file(dir.file("h.gtr"), "gfxtrace 1\ndata 1 u8 1073741824\n1 2 3\n");
  std::string message;
  EXPECT_FALSE(read_through(dir.file("h.gtr"), &message));
  EXPECT_THAT(message, HasSubstr("expects 1073741824 values, got 3"));
  // GTRB v1, a data record: id 1, u8, count 2^30, then 3 bytes.
  const std::string bin = std::string("GTRB\x01\x00\x00\x00", 8) + std::string("\x02\x00", 2) +
                          std::string("\x01\x00\x00\x00", 4) + std::string(1, '\0') +
                          std::string("\x00\x00\x00\x40\x00\x00\x00\x00", 8) + "abc";
  write_file(dir.file("h.gtrb"), bin);
  EXPECT_FALSE(read_through(dir.file("h.gtrb"), &message));
  EXPECT_THAT(message, HasSubstr("truncated data 1: expected 1073741824 more bytes, the file has 3"));
}

}  // namespace
}  // namespace gfx::trace::test
