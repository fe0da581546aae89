// The one summary.json reader (src/io/summary_reader.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "impnav/core/error.hpp"
#include "impnav/io/summary_reader.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

fs::path runDir(const std::string& name, const std::string* summary) {
  const fs::path d = fs::path(IMPNAV_TEST_TMP) / "summary_reader" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  if (summary) std::ofstream(d / "summary.json") << *summary;
  return d;
}

TEST(SummaryReader, AbsentIsNulloptAnObjectIsRead) {
  EXPECT_FALSE(readSummary(runDir("none", nullptr)).has_value());
  const std::string ok = R"({"scenario": "s", "reached": true})";
  const auto j = readSummary(runDir("ok", &ok));
  ASSERT_TRUE(j.has_value());
  EXPECT_EQ((*j)["scenario"], "s");
  EXPECT_EQ((*j)["reached"], true);
}

TEST(SummaryReader, NotJsonOrNotAnObjectNamesTheFile) {
  const std::string broken = "{\"a\": ";
  const fs::path d = runDir("broken", &broken);
  try {
    readSummary(d);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find((d / "summary.json").string() + ": not valid JSON"),
              std::string::npos);
  }
  EXPECT_THROW(parseSummary("[1, 2]", "x.json"), Error);
}

}  // namespace
}  // namespace impnav
