// The one atomic file writer (src/io/atomic_file.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "impnav/core/error.hpp"
#include "impnav/io/atomic_file.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / "atomic_file";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path f = dir / "a.txt";
  writeFileAtomically(f, "first");
  writeFileAtomically(f, std::string(100000, 'x'));
  EXPECT_EQ(slurp(f), std::string(100000, 'x'));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1);  // no .a.txt.tmp-PID left behind
}

TEST(AtomicFile, AFolderThatCannotTakeItThrowsAndKeepsNothing) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / "atomic_file_missing" / "no" / "such";
  EXPECT_THROW(writeFileAtomically(dir / "a.txt", "x"), Error);
  // A file in the way of the rename (a folder of that name): the old one stays, no temporary.
  const fs::path d2 = fs::path(IMPNAV_TEST_TMP) / "atomic_file_blocked";
  fs::remove_all(d2);
  fs::create_directories(d2 / "a.txt" / "inside");
  EXPECT_THROW(writeFileAtomically(d2 / "a.txt", "x"), Error);
  EXPECT_TRUE(fs::is_directory(d2 / "a.txt" / "inside"));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d2)) ++entries;
  EXPECT_EQ(entries, 1);
}

}  // namespace
}  // namespace impnav
