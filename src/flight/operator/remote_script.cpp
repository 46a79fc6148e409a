#include "flight/operator/remote_script.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"
#include "io/text_file.hpp"

namespace momav::flight {
namespace {

std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

bool parse_double(const std::string& s, double& x) {
  if (s.empty()) return false;
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return end && *end == 0 && std::isfinite(x);
}

}  // namespace

RemoteScript parse_remote_script(const std::string& text, const std::string& file) {
  RemoteScript s;
  s.source_file = file;
  std::stringstream in(text);
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto cells = split(t);
    if (!header) {
      if (cells.size() != 18 || cells[0] != "t_s" || cells[17] != "link")
        throw InputError(file, fmt::format("line {}", lineno), "expected the header t_s,ch0,ch1,...,ch15,link");
      for (int k = 0; k < 16; ++k)
        if (cells[std::size_t(k + 1)] != fmt::format("ch{}", k))
          throw InputError(file, fmt::format("line {}", lineno),
                           fmt::format("header column {} must be ch{}, got '{}'", k + 2, k, cells[std::size_t(k + 1)]));
      header = true;
      continue;
    }
    if (cells.size() != 18)
      throw InputError(file, fmt::format("line {}", lineno), fmt::format("expected 18 columns, got {}", cells.size()));
    RemoteScriptRow r;
    if (!parse_double(cells[0], r.t_s) || r.t_s < 0)
      throw InputError(file, fmt::format("line {}: t_s", lineno), "not a finite number >= 0");
    if (!s.rows.empty() && !(r.t_s > s.rows.back().t_s))
      throw InputError(file, fmt::format("line {}: t_s", lineno),
                       fmt::format("{} does not increase (previous row {})", r.t_s, s.rows.back().t_s));
    for (int k = 0; k < 16; ++k) {
      double v;
      if (!parse_double(cells[std::size_t(k + 1)], v) || v < 0 || v > 1)
        throw InputError(file, fmt::format("line {}: ch{}", lineno, k),
                         fmt::format("'{}' is not a value in [0, 1]", cells[std::size_t(k + 1)]));
      r.ch[std::size_t(k)] = v;
    }
    if (cells[17] == "1") r.link = true;
    else if (cells[17] == "0") r.link = false;
    else throw InputError(file, fmt::format("line {}: link", lineno), "must be 0 or 1, got '" + cells[17] + "'");
    s.rows.push_back(r);
    if (s.rows.size() > 10000000) throw InputError(file, "", "more than 10 million rows");
  }
  if (!header) throw InputError(file, "", "empty: expected the header t_s,ch0,ch1,...,ch15,link");
  if (s.rows.empty()) throw InputError(file, "", "no rows after the header");
  return s;
}

RemoteScript load_remote_script(const std::string& path) {
  const std::string text = io::read_text_file(path, "remote script");
  return parse_remote_script(text, path);
}

void ScriptedRadio::poll(double now, RemoteInput& in) {
  const auto& rows = s_.rows;
  if (rows.empty() || now < rows.front().t_s) return;
  while (row_ + 1 < rows.size() && rows[row_ + 1].t_s <= now + 1e-9) ++row_;
  const RemoteScriptRow& r = rows[row_];
  if (!r.link) {
    next_frame_t_ = -1e9;
    return;
  }
  if (now + 1e-9 < next_frame_t_) return;
  RadioFrame f;
  f.value = r.ch;
  in.on_frame(now, f);
  next_frame_t_ = (next_frame_t_ < now - period_) ? now + period_ : next_frame_t_ + period_;
}

}  // namespace momav::flight
