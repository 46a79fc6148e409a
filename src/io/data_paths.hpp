#pragma once
// Locating the project's data files (geometries/, configs/): an argument with
// a '/' or the extension is a path, used as given; a bare name such as
// "oct_rot" is looked up as <subdir>/<name><ext> under the current directory,
// then under the source tree the binary was built from. A relative path that
// does not exist under the current directory is also tried under the source
// tree (so the defaults, e.g. configs/hardware/momav.yaml, work from anywhere).
#include <string>

namespace momav::io {

std::string resolve_data_file(const std::string& arg, const std::string& subdir, const std::string& ext);
// The project's source directory (compiled in), for finding data files.
std::string source_dir();

}  // namespace momav::io
