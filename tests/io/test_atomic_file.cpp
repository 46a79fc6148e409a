// Result files appear whole or not at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

TEST(AtomicFile, NothingUntilCommit) {
  const std::string dir = momav::test::temp_dir("atomic");
  const std::string path = dir + "/r.csv";
  {
    momav::io::AtomicFile f(path);
    f.stream() << "a,b\n1,2\n";
    EXPECT_FALSE(fs::exists(path));  // still a temporary
  }  // destroyed without commit: as if interrupted
  EXPECT_TRUE(fs::is_empty(dir));
  {
    momav::io::AtomicFile f(path);
    f.stream() << "a,b\n1,2\n";
    f.commit();
  }
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "a,b\n1,2\n");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path(), fs::path(path));
  }
  EXPECT_EQ(files, 1);
}

TEST(AtomicFile, ReplacesAnOldFileOnlyOnCommit) {
  const std::string dir = momav::test::temp_dir("atomic2");
  const std::string path = dir + "/r.csv";
  momav::io::write_file_atomic(path, "old\n");
  {
    momav::io::AtomicFile f(path);
    f.stream() << "new, partial";
  }
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(s, "old\n");
}
