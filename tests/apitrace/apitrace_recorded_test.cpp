// The committed recordings (traces/recorded/NAME.trace) against what apitrace
// itself says of them (NAME.json, made by scripts/apitrace_reference.sh from
// `apitrace dump -v` and `apitrace dump-images`).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "apitrace/apitrace_gl.h"
#include "test_util.h"

namespace gfx::trace::testing {
namespace {

std::string recorded(const std::string& file) { return std::string(GFXSIM_SOURCE_DIR) + "/traces/recorded/" + file; }

nlohmann::json load_json(const std::string& name) {
  std::ifstream f(recorded(name + ".json"));
  EXPECT_TRUE(f.good()) << recorded(name + ".json");
  return nlohmann::json::parse(f);
}

class Recorded : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    meta = load_json(GetParam());
    reader = std::make_unique<ApitraceReader>(recorded(GetParam() + ".trace"));
    result = read_all(*reader);
  }
  nlohmann::json meta;
  std::unique_ptr<ApitraceReader> reader;
  ReadResult result;
};

TEST_P(Recorded, ParsesToTheEnd) {
  EXPECT_EQ(result.error, "");
  EXPECT_EQ(reader->bytes_consumed(), reader->file_size());
  EXPECT_GE(reader->version(), 6u);
}

TEST_P(Recorded, CallCountsAgreeWithApitraceDump) {
  NameCounts want;
  for (const auto& [name, n] : meta["calls"].items()) want[name] = n.get<uint64_t>();
  EXPECT_EQ(reader->calls_by_name(), want);
  EXPECT_EQ(reader->apitrace_calls(), meta["apitrace_calls"].get<uint64_t>());
}

TEST_P(Recorded, PresentsAreTheReferenceFrames) {
  EXPECT_EQ(count_id(result.calls, CallId::present), meta["frames"].get<size_t>());
}

TEST_P(Recorded, WindowIsTheReplayedDrawableSize) {
  ASSERT_FALSE(result.calls.empty());
  const Call& first = result.calls.front();
  ASSERT_EQ(first.id, CallId::window);
  EXPECT_EQ(first[0].as_int(), meta["window"][0].get<int64_t>());
  EXPECT_EQ(first[1].as_int(), meta["window"][1].get<int64_t>());
  EXPECT_EQ(count_id(result.calls, CallId::window), 1u);
}

// Every apitrace call is accounted for: a calls.def call per modelled one, a
// `present` per swap, and the rest dropped or unmodelled, by name.
TEST_P(Recorded, EveryCallIsAccountedFor) {
  std::map<CallId, uint64_t> emitted;
  NameCounts unmodelled_out;
  for (const Call& c : result.calls) {
    ++emitted[c.id];
    if (c.id == CallId::unmodelled) ++unmodelled_out[std::string(c.data.begin(), c.data.end())];
  }
  EXPECT_EQ(unmodelled_out, reader->unmodelled_by_name());
  const NameCounts dropped = reader->dropped_by_name(), unmodelled = reader->unmodelled_by_name();
  const auto get = [](const NameCounts& m, const std::string& k) { auto it = m.find(k); return it == m.end() ? 0 : it->second; };
  uint64_t swaps = 0;
  for (const auto& [name, n] : reader->calls_by_name()) {
    SCOPED_TRACE(name);
    const auto rule = apitrace::classify_gl_name(name);
    if (rule.cls == apitrace::GlClass::Modelled) {
      EXPECT_EQ(emitted[rule.id] + get(unmodelled, name), n);
    } else if (rule.cls == apitrace::GlClass::Swap) {
      swaps += n;
    } else if (rule.cls != apitrace::GlClass::MakeCurrent) {
      EXPECT_EQ(get(dropped, name) + get(unmodelled, name), n);
    }
  }
  EXPECT_EQ(emitted[CallId::present], swaps);
  EXPECT_EQ(reader->unconvertible_by_name(), NameCounts{});
}

TEST_P(Recorded, DataReferencesPointToTheLatestBlockOfTheRightSize) {
  std::map<uint32_t, const Call*> blocks;
  for (const Call& c : result.calls) {
    if (c.id == CallId::data) {
      blocks[c.data_id] = &c;  // a block replaces the previous one of its id
      continue;
    }
    for (size_t k = 0; k < c.argc; ++k) {
      if (c[k].kind != ArgKind::DataRef || c[k].ref.is_null()) continue;
      ASSERT_EQ(blocks.count(c[k].ref.id), 1u) << call_info(c.id).name;
      const Call& block = *blocks[c[k].ref.id];
      if (c.id == CallId::glDrawElements) {
        EXPECT_EQ(block.data_count(), static_cast<size_t>(c[1].as_int()));
        EXPECT_EQ(block.data_type, c[2].as_enum() == 0x1403 ? ElemType::U16 : c[2].as_enum() == 0x1405 ? ElemType::U32 : ElemType::U8);
      }
      if (c.id == CallId::glVertexPointer && c[1].as_enum() == 0x1406) {
        EXPECT_EQ(block.data_type, ElemType::F32);
      }
    }
  }
}

// open_trace() tells the recording by its first bytes and hands out this reader.
TEST_P(Recorded, OpenTraceReadsItTheSame) {
  const std::string path = recorded(GetParam() + ".trace");
  std::ifstream f(path, std::ios::binary);
  uint8_t head[16] = {};
  f.read(reinterpret_cast<char*>(head), sizeof head);
  EXPECT_TRUE(is_apitrace(head, static_cast<size_t>(f.gcount())));
  auto generic = open_trace(path);
  EXPECT_EQ(generic->format(), TraceFormat::Apitrace);
  ASSERT_NE(dynamic_cast<ApitraceReader*>(generic.get()), nullptr);
  Call c;
  size_t k = 0;
  while (generic->next(c)) {
    ASSERT_LT(k, result.calls.size());
    EXPECT_EQ(c, result.calls[k]) << k;
    ++k;
  }
  EXPECT_EQ(k, result.calls.size());
}

INSTANTIATE_TEST_SUITE_P(Traces, Recorded, ::testing::Values("gears", "demo", "bunny", "piglit_tri"));

TEST(RecordedContent, PiglitCallsAreAllConverted) {
  ApitraceReader reader(recorded("piglit_tri.trace"));
  const ReadResult r = read_all(reader);
  const nlohmann::json meta = load_json("piglit_tri");
  EXPECT_EQ(reader.unmodelled_by_name(), NameCounts{});
  // glDrawPixels with its pixels as a data block; glReadPixels without its output buffer.
  size_t draw_pixels = 0, read_pixels = 0;
  for (const Call& c : r.calls) {
    if (c.id == CallId::glDrawPixels) {
      ++draw_pixels;
      EXPECT_FALSE(c[4].ref.is_null());
    }
    if (c.id == CallId::glReadPixels) {
      ++read_pixels;
      EXPECT_EQ(c.argc, 6u);
    }
  }
  EXPECT_EQ(draw_pixels, meta["calls"]["glDrawPixels"].get<uint64_t>());
  EXPECT_EQ(read_pixels, meta["calls"]["glReadPixels"].get<uint64_t>());
}

TEST(RecordedContent, BunnyDrawsItsMeshFromClientArraysEveryFrame) {
  const ReadResult r = read_all(recorded("bunny.trace"));
  size_t draws = 0;
  std::map<uint32_t, const Call*> blocks;
  uint64_t vertex_floats = 0;
  for (const Call& c : r.calls) {
    if (c.id == CallId::data) blocks[c.data_id] = &c;
    if (c.id == CallId::glVertexPointer) vertex_floats = blocks.at(c[3].ref.id)->data_count();
    if (c.id != CallId::glDrawElements) continue;
    ++draws;
    const Call& idx = *blocks.at(c[3].ref.id);
    ASSERT_EQ(idx.data_type, ElemType::U16);
    uint16_t max_index = 0;
    for (size_t k = 0; k < idx.data_count(); ++k) {
      uint16_t v;
      std::memcpy(&v, idx.data.data() + 2 * k, 2);
      max_index = std::max(max_index, v);
    }
    // apitrace stores the vertices up to the largest index used.
    EXPECT_EQ(vertex_floats, 3u * (max_index + 1u));
  }
  EXPECT_EQ(draws, count_id(r.calls, CallId::present));
}

}  // namespace
}  // namespace gfx::trace::testing
