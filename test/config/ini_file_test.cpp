#include "pe_rrtstar/config/ini_file.h"

#include "pe_rrtstar/common/error.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <sstream>

namespace pe_rrtstar {
namespace {

IniFile parse(const std::string& text) {
  std::istringstream in(text);
  return IniFile::parse(in, "test.cfg");
}

TEST(IniFile, EntriesKnowTheirLine) {
  const IniFile f = parse("# comment\n[problem]\nstart.x = 1.5\n; other comment\nmap=map.pcd\n\n[estimator]\nh_crit = 0.3\n");
  ASSERT_EQ(f.entries().size(), 3u);
  const IniEntry* e = f.find("problem", "start.x");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->value, "1.5");
  EXPECT_EQ(e->origin, "test.cfg:3");
  EXPECT_EQ(f.find("estimator", "h_crit")->origin, "test.cfg:8");
  EXPECT_EQ(f.find("problem", "h_crit"), nullptr);
  EXPECT_EQ(f.section("problem").size(), 2u);
}

TEST(IniFile, SyntaxErrorsAndRepeatsNameTheLine) {
  try {
    parse("[a]\nx = 1\nthis line has no equals sign\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.cfg:3"), std::string::npos) << e.what();
  }
  try {
    parse("[a]\nx = 1\nx = 2\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.cfg:3"), std::string::npos) << e.what();
  }
}

TEST(IniFile, OverridesReplaceOrAdd) {
  IniFile f = parse("[estimator]\nbase_height = 0.15\n");
  f.override("estimator.base_height=0.2");
  f.override("problem.start.x = 3");
  EXPECT_EQ(f.find("estimator", "base_height")->value, "0.2");
  EXPECT_EQ(f.find("estimator", "base_height")->origin, "--set");
  EXPECT_EQ(f.find("problem", "start.x")->value, "3");
  EXPECT_THROW(f.override("no_section=1"), InputError);
  EXPECT_THROW(f.override("estimator.base_height"), InputError);
  EXPECT_THROW(f.override(".x=1"), InputError);
}

TEST(IniFile, ABareOverrideTakesTheDefaultSection) {
  IniFile f = parse("[estimator]\nbase_height = 0.15\n");
  f.override("base_height=0.25", "estimator");  // the value's dot is not a section's
  f.override("problem.threshold=0.5", "estimator");  // an explicit section still wins
  EXPECT_EQ(f.find("estimator", "base_height")->value, "0.25");
  EXPECT_EQ(f.find("problem", "threshold")->value, "0.5");
  EXPECT_THROW(f.override("=1", "estimator"), InputError);
  EXPECT_THROW(f.override("base_height", "estimator"), InputError);
}

TEST(IniFile, MissingFileIsAClearError) {
  try {
    IniFile::read("/nonexistent/x.cfg");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.cfg"), std::string::npos);
  }
}

TEST(IniFile, EntryErrorsNameOriginKeyAndValue) {
  const IniFile f = parse("[estimator]\nh_crit = tall\n");
  try {
    throwEntryError(*f.find("estimator", "h_crit"), "not a number");
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "test.cfg:2: estimator.h_crit = 'tall': not a number");
  }
}

}  // namespace
}  // namespace pe_rrtstar
