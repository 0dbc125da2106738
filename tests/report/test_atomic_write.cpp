// write_file_atomic: the target holds the old or the new text, never a part; failures throw
// naming the path and leave no temporary behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "snarc/report/report.hpp"
#include "synthetic_run.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t entries(const fs::path& d) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

}  // namespace

// New file, then replacement of an existing one; only the target remains in the folder.
TEST(AtomicWrite, CreatesAndReplaces) {
  const fs::path d = snarc::test::fresh_dir("atomic_ok");
  const fs::path p = d / "out.json";
  snarc::report::write_file_atomic(p.string(), "old text\n");
  EXPECT_EQ(slurp(p), "old text\n");
  const std::string big(1 << 20, 'x');
  snarc::report::write_file_atomic(p.string(), big);
  EXPECT_EQ(slurp(p), big);
  snarc::report::write_file_atomic(p.string(), "");
  EXPECT_EQ(slurp(p), "");
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

// A missing folder: throws with the path, creates nothing.
TEST(AtomicWrite, MissingFolderThrows) {
  const fs::path d = snarc::test::fresh_dir("atomic_missing");
  const fs::path p = d / "no_such_dir" / "out.csv";
  try {
    snarc::report::write_file_atomic(p.string(), "data");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(d), 0u);
  fs::remove_all(d);
}

// The rename fails (the target is a non-empty folder): the target is untouched and the
// temporary is removed.
TEST(AtomicWrite, FailedRenameLeavesTargetAndNoTemporary) {
  const fs::path d = snarc::test::fresh_dir("atomic_rename");
  const fs::path p = d / "target";
  fs::create_directory(p);
  snarc::report::write_file_atomic((p / "inner.txt").string(), "keep");
  EXPECT_THROW(snarc::report::write_file_atomic(p.string(), "new"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(p));
  EXPECT_EQ(slurp(p / "inner.txt"), "keep");
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}
