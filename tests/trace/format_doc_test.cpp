// FORMAT.md's table of list lengths says what list_length() does: parse the
// table and compare it, for every list call and every known enum.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "call.h"
#include "trace_test_util.h"

namespace gfx::trace::test {
namespace {

constexpr uint32_t kEnumValues[] = {
#define GFX_ENUM(name, value) value,
#include "gl_enums.def"
#undef GFX_ENUM
};

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

std::map<std::pair<CallId, uint32_t>, size_t> documented_lengths() {
  const std::string doc = read_file(std::string(GFXSIM_SOURCE_DIR) + "/traces/FORMAT.md");
  const size_t begin = doc.find("<!-- lists:begin -->"), end = doc.find("<!-- lists:end -->");
  EXPECT_NE(begin, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  std::map<std::pair<CallId, uint32_t>, size_t> table;
  std::istringstream lines(doc.substr(begin, end - begin));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("| gl", 0) != 0) continue;  // header, rule and markers
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    for (std::string cell; std::getline(row, cell, '|');) cells.push_back(cell);
    EXPECT_GE(cells.size(), 3u) << line;
    if (cells.size() < 3) continue;
    const size_t n = std::stoul(cells[2]);
    for (const auto& call : words(cells[0])) {
      const auto id = call_from_name(call);
      EXPECT_TRUE(id) << call;
      for (const auto& pname : words(cells[1])) {
        const auto value = enum_from_name(pname);
        EXPECT_TRUE(value) << pname;
        if (id && value) table[{*id, *value}] = n;
      }
    }
  }
  return table;
}

TEST(FormatDoc, ListLengthsMatchTheCode) {
  const auto table = documented_lengths();
  EXPECT_FALSE(table.empty());
  for (size_t k = 0; k < kCallCount; ++k) {
    const auto id = static_cast<CallId>(k);
    const std::string_view sig = call_info(id).signature;
    if (sig.find_first_of("FI") == std::string_view::npos) continue;
    for (uint32_t pname : kEnumValues) {
      const auto it = table.find({id, pname});
      const std::optional<size_t> doc = it == table.end() ? std::nullopt : std::optional(it->second);
      EXPECT_EQ(list_length(id, pname), doc)
          << call_info(id).name << " " << enum_name(pname) << " (0x" << std::hex << pname << ")";
    }
  }
}

}  // namespace
}  // namespace gfx::trace::test
