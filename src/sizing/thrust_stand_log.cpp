#include "sizing/thrust_stand_log.hpp"

#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"
#include "io/text_file.hpp"

namespace momav::sizing {
namespace {

const char* const kColumns[] = {"com_ts", "esc_setp", "esc_volt", "esc_curr", "esc_rpm", "bota_fy", "bota_fz"};
constexpr int kNeeded = 7;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(trim(field));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

// Parses a field; returns false for NaN/inf/empty (a dropped line), throws on text.
bool parse_field(const std::string& s, double& x, const std::string& file, const std::string& column,
                 std::size_t line_no) {
  if (s.empty()) return false;
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0')
    throw InputError(file, column, fmt::format("line {}: '{}' is not a number", line_no, s));
  return std::isfinite(x);
}

}  // namespace

ThrustStandLog parse_thrust_stand_log(const std::string& text, const std::string& origin) {
  ThrustStandLog log;
  log.file = origin;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || trim(line).empty()) throw InputError(origin, "", "empty file (no header line)");
  const std::vector<std::string> header = split(line);
  int index[kNeeded];
  std::string missing;
  for (int k = 0; k < kNeeded; ++k) {
    index[k] = -1;
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == kColumns[k]) index[k] = int(c);
    if (index[k] < 0) missing += (missing.empty() ? "" : ", ") + std::string(kColumns[k]);
  }
  if (!missing.empty())
    throw InputError(origin, "header", "missing column(s) " + missing + " (see thrust-stand README for the format)");

  std::vector<double>* dest[kNeeded] = {&log.time_s, &log.throttle, &log.voltage_V, &log.current_A,
                                        &log.rpm,    &log.fy_N,     &log.fz_N};
  std::size_t line_no = 1, data_lines = 0;
  double values[kNeeded];
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    ++data_lines;
    const std::vector<std::string> f = split(line);
    if (f.size() != header.size())
      throw InputError(origin, fmt::format("line {}", line_no),
                       fmt::format("{} fields, the header has {}", f.size(), header.size()));
    bool ok = true;
    for (int k = 0; k < kNeeded; ++k) ok = parse_field(f[index[k]], values[k], origin, kColumns[k], line_no) && ok;
    if (!ok) {
      if (log.dropped_lines++ == 0) log.first_dropped_line = line_no;
      continue;
    }
    if (!log.time_s.empty() && values[0] < log.time_s.back())
      throw InputError(origin, "com_ts",
                       fmt::format("time goes backwards at line {} ({} s after {} s)", line_no, values[0],
                                   log.time_s.back()));
    for (int k = 0; k < kNeeded; ++k) dest[k]->push_back(values[k]);
  }
  if (data_lines == 0) throw InputError(origin, "", "no data lines after the header");
  if (log.dropped_lines * 10 > data_lines)
    throw InputError(origin, "",
                     fmt::format("{} of {} lines have NaN/inf/empty values (first at line {}): log unusable",
                                 log.dropped_lines, data_lines, log.first_dropped_line));
  return log;
}

ThrustStandLog read_thrust_stand_log(const std::string& path) {
  const std::string text = io::read_text_file(path, "thrust-stand log");
  return parse_thrust_stand_log(text, path);
}

}  // namespace momav::sizing
