#include "io/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"

namespace momav::io {

std::string read_text_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory, not a file (" + what + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open " + what);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read " + what);
  return ss.str();
}

}  // namespace momav::io
