#include "io/text_file.hpp"

#include <cstdio>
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

namespace momav::io {

void report_cut_last_line(const std::string& path, long line_no, const std::string& what) {
  std::fprintf(stderr, "momav: warning: %s: line %ld is cut short (the %s ends inside a row, as when the "
               "process writing it was killed): that row is dropped\n", path.c_str(), line_no, what.c_str());
}

}  // namespace momav::io
