// Configuration: defaults, TOML file, --set, and every kind of bad value.
#include <gtest/gtest.h>

#include "config.h"
#include "test_util.h"

namespace gfx {
namespace {

using test::temp_dir;
using test::write_file;

std::string load_error(const std::string& toml, const std::vector<std::string>& sets = {}) {
  const auto dir = temp_dir("config");
  std::string path;
  if (!toml.empty()) {
    path = (dir / "c.toml").string();
    write_file(path, toml);
  }
  try {
    Config::load(path, sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsAreTheDocumentedOnes) {
  Config c = Config::load("", {});
  EXPECT_EQ(c.raster.fill_convention, "bottom_left");
  EXPECT_EQ(c.clip.guard_band, 1.0);
}

TEST(Config, FileThenSetOverrides) {
  const auto dir = temp_dir("config");
  write_file(dir / "c.toml", "[raster]\nfill_convention = \"top_left\"\n[clip]\nguard_band = 4.0\n");
  Config c = Config::load((dir / "c.toml").string(), {"clip.guard_band=2"});
  EXPECT_EQ(c.raster.fill_convention, "top_left");
  EXPECT_EQ(c.clip.guard_band, 2.0);
}

TEST(Config, UnknownKeyInFileNamesFileLineAndKey) {
  const std::string e = load_error("[raster]\nfill_convention = \"top_left\"\nspeed = 3\n");
  EXPECT_NE(e.find("c.toml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown configuration key 'raster.speed'"), std::string::npos) << e;
  EXPECT_NE(e.find("raster.fill_convention"), std::string::npos) << e;  // lists the known keys
}

TEST(Config, UnknownKeyInSetIsAnError) {
  const std::string e = load_error("", {"bus.width=4"});
  EXPECT_NE(e.find("--set bus.width=4"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown configuration key 'bus.width'"), std::string::npos) << e;
}

TEST(Config, WrongTypeAndRangeAreErrorsNamingWhatWasExpected) {
  std::string e = load_error("[clip]\nguard_band = \"wide\"\n");
  EXPECT_NE(e.find("c.toml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("clip.guard_band: expected a number in 1..1000000"), std::string::npos) << e;
  e = load_error("", {"clip.guard_band=0.5"});
  EXPECT_NE(e.find("expected a number in 1..1000000, got 0.5"), std::string::npos) << e;
  e = load_error("", {"clip.guard_band=abc"});
  EXPECT_NE(e.find("got abc"), std::string::npos) << e;
  e = load_error("", {"raster.fill_convention=diagonal"});
  EXPECT_NE(e.find("expected one of bottom_left top_left"), std::string::npos) << e;
}

TEST(Config, MalformedTomlAndMissingFileAndFolder) {
  std::string e = load_error("[raster\nfill_convention = 1\n");
  EXPECT_NE(e.find("c.toml:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("error:"), std::string::npos) << e;
  try {
    Config::load("/nonexistent/x.toml", {});
    FAIL();
  } catch (const ConfigError& ex) {
    EXPECT_NE(std::string(ex.what()).find("no such configuration file"), std::string::npos);
  }
  const auto dir = temp_dir("config");
  try {
    Config::load(dir.string(), {});
    FAIL();
  } catch (const ConfigError& ex) {
    EXPECT_NE(std::string(ex.what()).find("is a folder"), std::string::npos);
  }
}

TEST(Config, SetWithoutEqualsIsAnError) {
  EXPECT_NE(load_error("", {"raster.fill_convention"}).find("expected unit.key=value"), std::string::npos);
  EXPECT_NE(load_error("", {"=3"}).find("expected unit.key=value"), std::string::npos);
}

TEST(Config, DescribeListsEveryKeyWithDefaultAndDescription) {
  const std::string d = Config::describe();
  EXPECT_NE(d.find("raster.fill_convention"), std::string::npos);
  EXPECT_NE(d.find("bottom_left|top_left"), std::string::npos);
  EXPECT_NE(d.find("clip.guard_band"), std::string::npos);
  Config c;
  const auto j = c.to_json();
  EXPECT_EQ(j["raster"]["fill_convention"], "bottom_left");
}

}  // namespace
}  // namespace gfx
