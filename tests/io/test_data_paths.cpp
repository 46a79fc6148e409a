// Data-file lookup: bare names and the project's own relative paths (the CLI
// defaults such as configs/remote/taranis.yaml) resolve from any directory;
// anything else is returned as given, for the loader to report.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/data_paths.hpp"

namespace fs = std::filesystem;
using momav::io::resolve_data_file;

TEST(DataPaths, ProjectFilesResolveFromOutsideTheSourceTree) {
  const fs::path here = fs::current_path();
  const fs::path tmp = fs::temp_directory_path() / ("momav_paths_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  fs::current_path(tmp);
  const std::string remote = resolve_data_file("configs/remote/taranis.yaml", "configs/remote", ".yaml");
  const std::string hardware = resolve_data_file("configs/hardware/momav.yaml", "configs/hardware", ".yaml");
  const std::string bare = resolve_data_file("oct_rot", "geometries", ".yaml");
  const std::string missing = resolve_data_file("nope/none.yaml", "geometries", ".yaml");
  const std::string missing_bare = resolve_data_file("no_such_airframe", "geometries", ".yaml");
  fs::current_path(here);
  fs::remove_all(tmp);
  EXPECT_TRUE(fs::exists(remote)) << remote;
  EXPECT_TRUE(fs::equivalent(remote, fs::path(momav::io::source_dir()) / "configs/remote/taranis.yaml"));
  EXPECT_TRUE(fs::exists(hardware)) << hardware;
  EXPECT_TRUE(fs::exists(bare)) << bare;
  EXPECT_EQ(fs::path(bare).filename(), "oct_rot.yaml");
  EXPECT_EQ(missing, "nope/none.yaml");
  EXPECT_EQ(missing_bare, "no_such_airframe");
}

TEST(DataPaths, AFileInTheCurrentDirectoryWins) {
  const fs::path here = fs::current_path();
  const fs::path tmp = fs::temp_directory_path() / ("momav_paths_cwd_" + std::to_string(::getpid()));
  fs::create_directories(tmp / "configs/remote");
  { std::ofstream(tmp / "configs/remote/taranis.yaml") << "# mine\n"; }
  fs::current_path(tmp);
  const std::string r = resolve_data_file("configs/remote/taranis.yaml", "configs/remote", ".yaml");
  fs::current_path(here);
  EXPECT_EQ(r, "configs/remote/taranis.yaml");
  fs::remove_all(tmp);
}
