#include "io/data_paths.hpp"

#include <filesystem>

namespace momav::io {

std::string source_dir() {
#ifdef MOMAV_SOURCE_DIR
  return MOMAV_SOURCE_DIR;
#else
  return ".";
#endif
}

std::string resolve_data_file(const std::string& arg, const std::string& subdir, const std::string& ext) {
  namespace fs = std::filesystem;
  // A path (has a '/' or the extension) is used as given; the loader reports it if missing.
  if (arg.find('/') != std::string::npos || fs::path(arg).extension() == ext) {
    if (fs::exists(arg)) return arg;
    // A relative path of the project's own (a default such as configs/remote/taranis.yaml)
    // also works from outside the source tree.
    if (fs::path(arg).is_relative() && fs::exists(fs::path(source_dir()) / arg))
      return (fs::path(source_dir()) / arg).string();
    if (arg.find('/') != std::string::npos) return arg;
  }
  const std::string file = (fs::path(arg).extension() == ext) ? arg : arg + ext;
  for (const std::string& base : {std::string("."), source_dir()}) {
    const fs::path p = fs::path(base) / subdir / file;
    if (fs::exists(p)) return p.string();
  }
  return arg;
}

}  // namespace momav::io
