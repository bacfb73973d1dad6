// Truncated and corrupted recordings: never a crash or a hang, always either
// a clean end or a TraceError "FILE: offset N: error: ...", and the calls
// yielded before a break are exactly the first calls of the intact file.
// (Built with -DGFXSIM_SANITIZE=ON these also check memory safety.)
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include "test_util.h"

namespace gfx::trace::testing {
namespace {

std::string recorded(const std::string& file) { return std::string(GFXSIM_SOURCE_DIR) + "/traces/recorded/" + file; }

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// File offsets where a snappy chunk ends (a cut there may end cleanly).
std::set<size_t> chunk_ends(const std::string& file) {
  std::set<size_t> ends;
  size_t pos = 2;
  while (pos + 4 <= file.size()) {
    uint32_t n = 0;
    for (int k = 0; k < 4; ++k) n |= static_cast<uint32_t>(static_cast<uint8_t>(file[pos + k])) << (8 * k);
    pos += 4 + n;
    ends.insert(pos);
  }
  return ends;
}

// The uncompressed stream of a recording.
std::string stream_of(const std::string& file) {
  std::string out;
  size_t pos = 2;
  while (pos + 4 <= file.size()) {
    uint32_t n = 0;
    for (int k = 0; k < 4; ++k) n |= static_cast<uint32_t>(static_cast<uint8_t>(file[pos + k])) << (8 * k);
    std::string plain;
    EXPECT_TRUE(snappy::Uncompress(file.data() + pos + 4, n, &plain));
    out += plain;
    pos += 4 + n;
  }
  return out;
}

// Reads `bytes` as a trace; checks the outcome's form and that the calls are
// a prefix of `full`. Returns the number of calls yielded.
size_t check_prefix(const std::string& bytes, const std::vector<Call>& full, bool may_end_cleanly,
                    bool must_be_prefix = true) {
  const std::string path = write_temp(bytes);
  ReadResult r;
  try {
    r = read_all(path);
  } catch (const TraceError& e) {
    r.error = e.what();  // at open: the header itself is broken
  }
  if (!may_end_cleanly) {
    EXPECT_NE(r.error, "") << "a damaged file read as a clean one";
  }
  if (!r.error.empty()) {
    EXPECT_THAT(r.error, ::testing::StartsWith(path + ": "));
    EXPECT_TRUE(std::regex_search(r.error, std::regex(": offset [0-9]+: error: "))) << r.error;
  }
  if (must_be_prefix) {
    EXPECT_LE(r.calls.size(), full.size());
    for (size_t k = 0; k < std::min(r.calls.size(), full.size()); ++k)
      if (!(r.calls[k] == full[k])) {
        ADD_FAILURE() << "call " << k << " differs from the intact file's";
        break;
      }
  }
  return r.calls.size();
}

class Damaged : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    file = slurp(recorded(GetParam() + ".trace"));
    full = read_all(recorded(GetParam() + ".trace"));
    ASSERT_EQ(full.error, "");
  }
  std::string file;
  ReadResult full;
};

TEST_P(Damaged, TruncationKeepsTheCallsBeforeTheCut) {
  const std::set<size_t> ends = chunk_ends(file);
  std::vector<size_t> cuts;
  for (size_t k = 0; k < 48 && k < file.size(); ++k) cuts.push_back(k);
  for (size_t k = 1; k < 200; ++k) cuts.push_back(file.size() * k / 200);
  for (size_t k = 1; k <= 16; ++k) cuts.push_back(file.size() - k);
  std::sort(cuts.begin(), cuts.end());
  size_t last = 0, at_10 = 0, at_90 = 0;
  for (size_t cut : cuts) {
    SCOPED_TRACE(cut);
    const size_t n = check_prefix(file.substr(0, cut), full.calls, ends.count(cut) > 0);
    EXPECT_GE(n, last) << "a longer file gave fewer calls";
    last = n;
    if (cut <= file.size() / 10) at_10 = n;
    if (cut <= file.size() * 9 / 10) at_90 = n;
  }
  // What snappy can still decompress of the cut chunk is kept (each of these
  // recordings is a single chunk: without that, every cut would give none).
  EXPECT_GT(at_90, at_10);
}

TEST_P(Damaged, CorruptCompressedBytesNeverCrash) {
  std::mt19937 rng(12345);
  for (int trial = 0; trial < 150; ++trial) {
    std::string bad = file;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k) bad[2 + rng() % (bad.size() - 2)] ^= static_cast<char>(1 + rng() % 255);
    check_prefix(bad, full.calls, true, /*must_be_prefix=*/false);
  }
}

// Snappy rejects most damage to compressed bytes; damage to the stream
// itself, compressed again, reaches the parser.
TEST_P(Damaged, CorruptStreamNeverCrashes) {
  const std::string stream = stream_of(file);
  std::mt19937 rng(777);
  int errors = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::string bad = stream;
    const int flips = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < flips; ++k) {
      const size_t at = rng() % bad.size();
      bad[at] = trial % 3 == 0 ? static_cast<char>(rng()) : static_cast<char>(bad[at] ^ (1 << (rng() % 8)));
    }
    if (trial % 10 == 0) bad.resize(rng() % bad.size());
    const std::string path = write_temp(TraceBuilder::container(bad, 4096 + rng() % 100000));
    try {
      ReadResult r = read_all(path);
      errors += !r.error.empty();
      if (!r.error.empty()) {
        EXPECT_THAT(r.error, ::testing::StartsWith(path + ": "));
      }
    } catch (const TraceError& e) {
      ++errors;
      EXPECT_THAT(std::string(e.what()), ::testing::StartsWith(path + ": "));
    }
  }
  EXPECT_GT(errors, 0);
}

TEST_P(Damaged, RandomStreamsAfterAGoodHeaderNeverCrash) {
  std::mt19937 rng(99);
  const std::string head = TraceBuilder().stream();
  for (int trial = 0; trial < 200; ++trial) {
    std::string s = head;
    const size_t n = rng() % 2000;
    for (size_t k = 0; k < n; ++k) s.push_back(static_cast<char>(rng() % (trial % 2 ? 16 : 256)));
    const std::string path = write_temp(TraceBuilder::container(s));
    try {
      read_all(path);
    } catch (const TraceError&) {
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Traces, Damaged, ::testing::Values("gears", "bunny", "piglit_tri"));

}  // namespace
}  // namespace gfx::trace::testing
