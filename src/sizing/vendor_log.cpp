#include "sizing/vendor_log.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <map>
#include <sstream>

#include "io/errors.hpp"
#include "io/text_file.hpp"

namespace momav::sizing {
namespace {

constexpr double kGramForce_N = 9.80665e-3;
constexpr double kSupplySagFraction = 0.08;  // steps more than 8 % below the lowest step's voltage

// ---- text ------------------------------------------------------------------

std::string utf8_of(unsigned cp) {
  std::string s;
  if (cp < 0x80) {
    s += char(cp);
  } else if (cp < 0x800) {
    s += char(0xC0 | (cp >> 6));
    s += char(0x80 | (cp & 0x3F));
  } else {
    s += char(0xE0 | (cp >> 12));
    s += char(0x80 | ((cp >> 6) & 0x3F));
    s += char(0x80 | (cp & 0x3F));
  }
  return s;
}

std::string from_utf16(const std::string& t, bool little_endian) {
  std::string out;
  for (std::size_t i = 2; i + 1 < t.size(); i += 2) {
    const unsigned a = static_cast<unsigned char>(t[i]), b = static_cast<unsigned char>(t[i + 1]);
    const unsigned cp = little_endian ? a | (b << 8) : (a << 8) | b;
    if (cp >= 0xD800 && cp < 0xE000) out += '?';  // surrogate halves: not in any header we read
    else out += utf8_of(cp);
  }
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split_fields(const std::string& line, char delim) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') field += '"', ++i;
      else quoted = !quoted;
    } else if (c == delim && !quoted) {
      out.push_back(trim(field));
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(trim(field));
  return out;
}

char guess_delimiter(const std::string& header) {
  const auto count = [&](char c) { return std::count(header.begin(), header.end(), c); };
  if (count(',') >= count(';') && count(',') >= count('\t') && count(',') > 0) return ',';
  if (count(';') >= count('\t') && count(';') > 0) return ';';
  if (count('\t') > 0) return '\t';
  return ',';
}

// ---- header ----------------------------------------------------------------

struct Column {
  std::string raw;   // as in the file
  std::string name;  // lower case, words separated by one space, unit removed
  std::string unit;  // lower case, ASCII letters, '/', '%' only ("" = none)
  bool unit_had_non_ascii = false;  // e.g. a mangled µ
};

// Unit text -> compact ASCII key: "N·m" -> "nm", "µs" -> "s" (non-ASCII flagged), "rad/s" -> "rad/s".
std::string unit_key(const std::string& u, bool& non_ascii) {
  std::string k;
  non_ascii = false;
  for (unsigned char c : u) {
    if (c >= 0x80) non_ascii = true;
    else if (std::isalpha(c) || c == '/' || c == '%') k += char(std::tolower(c));
  }
  return k;
}

const char* const kUnitWords[] = {"gf", "kgf", "g", "kg", "n", "lbf", "ozf", "v", "mv", "a", "ma", "s", "ms", "us",
                                  "rpm", "hz", "nm", "pct"};

Column parse_column(const std::string& raw) {
  Column c;
  c.raw = raw;
  std::string s = raw;
  // Unit in the last (...) or [...].
  for (const auto& [open, close] : {std::pair{'(', ')'}, std::pair{'[', ']'}}) {
    const auto e = s.rfind(close), b = s.rfind(open);
    if (e != std::string::npos && b != std::string::npos && b < e && trim(s.substr(e + 1)).empty()) {
      c.unit = unit_key(s.substr(b + 1, e - b - 1), c.unit_had_non_ascii);
      s = s.substr(0, b);
      break;
    }
  }
  std::string name;
  for (char ch : lower(s)) {
    const bool word = std::isalnum(static_cast<unsigned char>(ch));
    if (word) name += ch;
    else if (!name.empty() && name.back() != ' ') name += ' ';
  }
  c.name = trim(name);
  // Unit as a last word: "thrust_kgf", "voltage v".
  if (c.unit.empty() && !c.unit_had_non_ascii) {
    const auto sp = c.name.rfind(' ');
    if (sp != std::string::npos)
      for (const char* u : kUnitWords)
        if (c.name.substr(sp + 1) == u) {
          c.unit = u;
          c.name = c.name.substr(0, sp);
          break;
        }
  }
  return c;
}

bool name_in(const std::string& n, std::initializer_list<const char*> names) {
  for (const char* x : names)
    if (n == x) return true;
  return false;
}

enum Role { kEsc, kThrust, kVoltage, kCurrent, kTime, kRpmElectrical, kRpmOptical, kRpmOther, kTorque, kRoles };

int role_of(const Column& c) {
  const std::string& n = c.name;
  if (name_in(n, {"esc signal", "esc", "esc pwm", "esc command", "esc input", "pwm", "throttle", "esc throttle",
                  "throttle signal", "esc signal pwm"}))
    return kEsc;
  if (name_in(n, {"thrust", "thrust force", "force", "load cell thrust"})) return kThrust;
  if (name_in(n, {"voltage", "esc voltage", "battery voltage", "supply voltage", "power supply voltage", "bus voltage",
                  "input voltage"}))
    return kVoltage;
  if (name_in(n, {"current", "esc current", "battery current", "supply current", "power supply current",
                  "bus current", "input current"}))
    return kCurrent;
  if (name_in(n, {"time", "timestamp", "time elapsed", "elapsed time"})) return kTime;
  if (name_in(n, {"motor electrical speed", "electrical speed", "motor electrical rpm", "electrical rpm"}))
    return kRpmElectrical;
  if (name_in(n, {"motor optical speed", "optical speed", "motor optical rpm", "optical rpm"})) return kRpmOptical;
  if (name_in(n, {"rpm", "motor speed", "speed", "rotation speed", "motor rpm", "rotational speed"})) return kRpmOther;
  if (name_in(n, {"torque", "motor torque", "reaction torque"})) return kTorque;
  return -1;
}

const char* const kVendorNeeded = "ESC signal (µs), Thrust (gf|kgf|N), Voltage (V), Current (A)";
const char* const kSeedNeeded = "com_ts, esc_setp, esc_volt, esc_curr, esc_rpm, bota_fy, bota_fz";

struct Header {
  std::vector<Column> columns;
  int index[kRoles];
  char delim = ',';
};

std::string first_line(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (!trim(line).empty()) return line;
  return "";
}

constexpr int kHeaderSearchLines = 30;  // exports may start with a few lines of metadata

Header parse_header(const std::string& line) {
  Header h;
  h.delim = guess_delimiter(line);
  for (const auto& f : split_fields(line, h.delim)) h.columns.push_back(parse_column(f));
  std::fill(std::begin(h.index), std::end(h.index), -1);
  for (std::size_t i = 0; i < h.columns.size(); ++i) {
    const int r = role_of(h.columns[i]);
    if (r >= 0 && h.index[r] < 0) h.index[r] = int(i);
  }
  return h;
}

std::string missing_vendor_columns(const Header& h) {
  std::string m;
  const std::pair<int, const char*> need[] = {
      {kEsc, "ESC signal (µs)"}, {kThrust, "Thrust (gf|kgf|N)"}, {kVoltage, "Voltage (V)"}, {kCurrent, "Current (A)"}};
  for (const auto& [r, label] : need)
    if (h.index[r] < 0) m += (m.empty() ? "" : ", ") + std::string(label);
  return m;
}

// The header line of an export: the first of the first kHeaderSearchLines
// non-empty lines that names every needed column; 0-based line index, or -1.
long find_vendor_header(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  long index = -1;
  for (int seen = 0; std::getline(in, line) && seen < kHeaderSearchLines;) {
    ++index;
    if (trim(line).empty()) continue;
    ++seen;
    if (missing_vendor_columns(parse_header(line)).empty()) return index;
  }
  return -1;
}

std::string missing_seed_columns(const std::string& line) {
  const std::vector<std::string> f = split_fields(line, ',');
  std::string m;
  for (const char* c : {"com_ts", "esc_setp", "esc_volt", "esc_curr", "esc_rpm", "bota_fy", "bota_fz"})
    if (std::find(f.begin(), f.end(), c) == f.end()) m += (m.empty() ? "" : ", ") + std::string(c);
  return m;
}

// Scale of a unit to SI, or nullopt when the unit is not one of `accepted`.
std::optional<double> unit_scale(const std::string& unit, std::initializer_list<std::pair<const char*, double>> accepted) {
  for (const auto& [u, s] : accepted)
    if (unit == u) return s;
  return std::nullopt;
}

std::string accepted_list(std::initializer_list<std::pair<const char*, double>> accepted) {
  std::string s;
  for (const auto& [u, f] : accepted) s += (s.empty() ? "" : ", ") + std::string(u);
  return s;
}

const std::initializer_list<std::pair<const char*, double>> kThrustUnits = {
    {"gf", kGramForce_N}, {"g", kGramForce_N}, {"kgf", 1000 * kGramForce_N}, {"kg", 1000 * kGramForce_N},
    {"n", 1.0}, {"newton", 1.0}, {"lbf", 4.4482216152605}, {"lb", 4.4482216152605}, {"ozf", 0.27801385095378},
    {"oz", 0.27801385095378}};
const std::initializer_list<std::pair<const char*, double>> kTorqueUnits = {
    {"nm", 1.0}, {"nmm", 1e-3}, {"kgfcm", 1000 * kGramForce_N * 0.01}, {"gfcm", kGramForce_N * 0.01},
    {"lbfin", 4.4482216152605 * 0.0254}, {"ozfin", 0.27801385095378 * 0.0254}};
const std::initializer_list<std::pair<const char*, double>> kVoltageUnits = {{"v", 1.0}, {"mv", 1e-3}};
const std::initializer_list<std::pair<const char*, double>> kCurrentUnits = {{"a", 1.0}, {"ma", 1e-3}};
const std::initializer_list<std::pair<const char*, double>> kTimeUnits = {{"s", 1.0}, {"ms", 1e-3}, {"", 1.0}};
const std::initializer_list<std::pair<const char*, double>> kRpmUnits = {
    {"rpm", 1.0}, {"", 1.0}, {"hz", 60.0}, {"rad/s", 60.0 / (2 * M_PI)}, {"rads", 60.0 / (2 * M_PI)}};

double scale_or_throw(const std::string& origin, const Column& c, std::initializer_list<std::pair<const char*, double>> u,
                      const char* what) {
  const auto s = unit_scale(c.unit, u);
  if (!s)
    throw InputError(origin, c.raw,
                     fmt::format("{} unit '{}' not recognised (accepted: {})", what,
                                 c.unit.empty() ? "none" : c.unit, accepted_list(u)));
  return *s;
}

// Parses a number; false for an empty field; throws on text.
bool number_field(const std::string& s, double& x, bool decimal_comma, const std::string& origin,
                  const std::string& column, std::size_t line_no) {
  if (s.empty()) return false;
  std::string t = s;
  if (decimal_comma) std::replace(t.begin(), t.end(), ',', '.');
  char* end = nullptr;
  x = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0' || !std::isfinite(x))
    throw InputError(origin, column, fmt::format("line {}: '{}' is not a number", line_no, s));
  return true;
}

}  // namespace

std::string normalize_csv_text(const std::string& text) {
  std::string t = text;
  if (t.size() >= 2 && static_cast<unsigned char>(t[0]) == 0xFF && static_cast<unsigned char>(t[1]) == 0xFE)
    t = from_utf16(t, true);
  else if (t.size() >= 2 && static_cast<unsigned char>(t[0]) == 0xFE && static_cast<unsigned char>(t[1]) == 0xFF)
    t = from_utf16(t, false);
  else if (t.rfind("\xEF\xBB\xBF", 0) == 0)
    t = t.substr(3);
  std::string out;
  out.reserve(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '\r') {
      out += '\n';
      if (i + 1 < t.size() && t[i + 1] == '\n') ++i;
    } else {
      out += t[i];
    }
  }
  return out;
}

StandLogFormat detect_stand_log_format(const std::string& raw_text, const std::string& origin) {
  const std::string line = first_line(normalize_csv_text(raw_text));
  if (line.empty()) throw InputError(origin, "", "empty file (no header line)");
  const std::string seed_missing = missing_seed_columns(line);
  if (seed_missing.empty()) return StandLogFormat::Seed;
  if (find_vendor_header(normalize_csv_text(raw_text)) >= 0) return StandLogFormat::Vendor;
  const std::string vendor_missing = missing_vendor_columns(parse_header(line));
  throw InputError(origin, "header",
                   fmt::format("neither thrust-stand format: RCbenchmark/Tyto export misses {}; MOMAV stand log "
                               "misses {}",
                               vendor_missing, seed_missing));
}

VendorLog parse_vendor_log(const std::string& raw_text, const std::string& origin, const VendorLogOptions& opt) {
  if (!(std::isfinite(opt.esc_min_us) && std::isfinite(opt.esc_max_us) && opt.esc_max_us > opt.esc_min_us))
    throw InputError(origin, "VendorLogOptions.esc_min_us/esc_max_us", "the ESC end points must be finite with min < max");
  const std::string text = normalize_csv_text(raw_text);
  std::istringstream in(text);
  std::string line;
  std::size_t line_no = 0;
  const long header_at = find_vendor_header(text);
  while (std::getline(in, line)) {
    ++line_no;
    if (header_at >= 0 ? long(line_no) == header_at + 1 : !trim(line).empty()) break;
  }
  if (trim(line).empty()) throw InputError(origin, "", "empty file (no header line)");
  const Header h = parse_header(line);
  const std::string missing = missing_vendor_columns(h);
  if (!missing.empty())
    throw InputError(origin, "header", "RCbenchmark/Tyto export misses column(s) " + missing);
  const bool decimal_comma = h.delim == ';';
  const Column& esc = h.columns[h.index[kEsc]];
  const Column& thrust = h.columns[h.index[kThrust]];

  VendorLog log;
  log.file = origin;
  // ESC unit: µs (also written us, mangled µ, or none) or % of throttle.
  if (esc.unit == "%" || esc.unit == "pct") log.esc_unit = "%";
  else if (esc.unit == "us" || esc.unit == "" || esc.unit == "microseconds" || (esc.unit == "s" && esc.unit_had_non_ascii))
    log.esc_unit = "us";
  else
    throw InputError(origin, esc.raw, fmt::format("ESC signal unit '{}' not recognised (accepted: µs, us, %)", esc.unit));
  const double thrust_scale = scale_or_throw(origin, thrust, kThrustUnits, "thrust");
  const double volt_scale = scale_or_throw(origin, h.columns[h.index[kVoltage]], kVoltageUnits, "voltage");
  const double curr_scale = scale_or_throw(origin, h.columns[h.index[kCurrent]], kCurrentUnits, "current");
  const double time_scale = h.index[kTime] >= 0 ? scale_or_throw(origin, h.columns[h.index[kTime]], kTimeUnits, "time") : 1;
  const double torque_scale =
      h.index[kTorque] >= 0 ? scale_or_throw(origin, h.columns[h.index[kTorque]], kTorqueUnits, "torque") : 1;
  int rpm_cols[3] = {h.index[kRpmElectrical], h.index[kRpmOptical], h.index[kRpmOther]};
  double rpm_scale[3] = {1, 1, 1};
  for (int k = 0; k < 3; ++k)
    if (rpm_cols[k] >= 0) rpm_scale[k] = scale_or_throw(origin, h.columns[rpm_cols[k]], kRpmUnits, "rpm");

  // Rows.
  std::vector<double> rpm_raw[3], torque_raw, time_raw;
  const int needed[4] = {h.index[kEsc], h.index[kThrust], h.index[kVoltage], h.index[kCurrent]};
  int last_needed = *std::max_element(std::begin(needed), std::end(needed));
  std::size_t data_lines = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> f = split_fields(line, h.delim);
    ++data_lines;
    if (int(f.size()) <= last_needed)
      throw InputError(origin, fmt::format("line {}", line_no),
                       fmt::format("{} fields, too few for column '{}' (field {})", f.size(),
                                   h.columns[last_needed].raw, last_needed + 1));
    if (f.size() > h.columns.size() &&
        std::any_of(f.begin() + long(h.columns.size()), f.end(), [](const std::string& s) { return !s.empty(); }))
      throw InputError(origin, fmt::format("line {}", line_no),
                       fmt::format("{} fields, the header has {}", f.size(), h.columns.size()));
    double v[4];
    bool ok = true;
    for (int k = 0; k < 4; ++k)
      ok = number_field(f[needed[k]], v[k], decimal_comma, origin, h.columns[needed[k]].raw, line_no) && ok;
    if (!ok) {
      ++log.dropped_lines;
      continue;
    }
    // Optional columns (time, rpm, torque): a field that is not a number is "no reading".
    auto optional_field = [&](int col, double scale) {
      double x = 0;
      try {
        if (col >= 0 && col < int(f.size()) && number_field(f[col], x, decimal_comma, origin, h.columns[col].raw, line_no))
          return x * scale;
      } catch (const InputError&) {
      }
      return 0.0;
    };
    log.esc_signal.push_back(v[0]);
    log.thrust_N.push_back(v[1] * thrust_scale);
    log.voltage_V.push_back(v[2] * volt_scale);
    log.current_A.push_back(v[3] * curr_scale);
    time_raw.push_back(optional_field(h.index[kTime], time_scale));
    for (int k = 0; k < 3; ++k) rpm_raw[k].push_back(std::abs(optional_field(rpm_cols[k], rpm_scale[k])));
    torque_raw.push_back(optional_field(h.index[kTorque], torque_scale));
  }
  if (log.esc_signal.empty())
    throw InputError(origin, "", data_lines == 0 ? "no data lines after the header"
                                                 : "no row has all of ESC signal, thrust, voltage and current");
  auto all_zero = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return x == 0; });
  };
  for (const auto& [role, label] : {std::pair{kThrust, "thrust"}, std::pair{kVoltage, "voltage"},
                                    std::pair{kCurrent, "current"}}) {
    const std::vector<double>& v = role == kThrust ? log.thrust_N : role == kVoltage ? log.voltage_V : log.current_A;
    if (all_zero(v)) throw InputError(origin, h.columns[h.index[role]].raw, fmt::format("the {} column is all zero", label));
  }

  // Throttle from the ESC signal.
  const double span = opt.esc_max_us - opt.esc_min_us;
  for (std::size_t i = 0; i < log.esc_signal.size(); ++i) {
    const double s = log.esc_signal[i];
    double u;
    if (log.esc_unit == "%") {
      if (s < 0 || s > 100)
        throw InputError(origin, esc.raw, fmt::format("{} % is outside 0..100", s));
      u = s / 100;
    } else {
      if (s != 0 && (s < opt.esc_min_us - 0.5 * span || s > opt.esc_max_us + 1e-9))
        throw InputError(origin, esc.raw,
                         fmt::format("{} µs is outside the ESC end points {}..{} µs (give the ESC's calibrated end "
                                     "points with --esc-min-us/--esc-max-us)",
                                     s, opt.esc_min_us, opt.esc_max_us));
      u = std::max(0.0, (s - opt.esc_min_us) / span);
    }
    log.throttle.push_back(u);
  }

  // Thrust and torque as magnitudes.
  double sum_thrust = 0;
  for (double t : log.thrust_N) sum_thrust += t;
  const bool flip = sum_thrust < 0;
  if (flip)
    for (double& t : log.thrust_N) t = -t;

  log.thrust_column = thrust.raw;
  if (!all_zero(time_raw)) log.time_s = time_raw;
  for (int k = 0; k < 3 && log.rpm.empty(); ++k)
    if (rpm_cols[k] >= 0 && !all_zero(rpm_raw[k])) {
      log.rpm = rpm_raw[k];
      log.rpm_column = h.columns[rpm_cols[k]].raw;
    }
  if (h.index[kTorque] >= 0 && !all_zero(torque_raw)) {
    log.torque_Nm = torque_raw;
    for (double& q : log.torque_Nm) q = std::abs(q);
    log.torque_column = h.columns[h.index[kTorque]].raw;
  }

  auto& as = log.assumptions;
  as.push_back("format: RCbenchmark/Tyto CSV export (one row per logged sample; rows of equal ESC signal averaged "
               "into one step)");
  as.push_back(fmt::format("thrust: column '{}', x {:.8g} -> N{}", thrust.raw, thrust_scale,
                           flip ? " (logged negative: sign flipped)" : ""));
  if (log.esc_unit == "%") as.push_back(fmt::format("throttle: column '{}' in % / 100", esc.raw));
  else
    as.push_back(fmt::format("throttle: (ESC signal - {:g} us) / ({:g} us - {:g} us), column '{}'", opt.esc_min_us,
                             opt.esc_max_us, opt.esc_min_us, esc.raw));
  as.push_back(fmt::format("voltage: column '{}' (V at the stand, per step); current: column '{}' (ESC input, A)",
                           h.columns[h.index[kVoltage]].raw, h.columns[h.index[kCurrent]].raw));
  if (!log.rpm.empty()) as.push_back(fmt::format("rpm: column '{}' (mechanical rpm as the stand writes it; 0 = no "
                                                 "reading)",
                                                 log.rpm_column));
  else as.push_back("rpm: absent (no speed column with a non-zero value): the rpm checks are skipped");
  if (!log.torque_Nm.empty()) as.push_back(fmt::format("torque: column '{}' -> N·m (magnitude)", log.torque_column));
  else as.push_back("torque: absent");
  if (log.dropped_lines > 0)
    as.push_back(fmt::format("{} rows without all needed values were skipped", log.dropped_lines));
  return log;
}

VendorLog read_vendor_log(const std::string& path, const VendorLogOptions& opt) {
  return parse_vendor_log(io::read_text_file(path, "thrust-stand export"), path, opt);
}

std::vector<StepAverage> vendor_steps(const VendorLog& log) {
  // Rows grouped by ESC signal (to 0.5 us / 0.05 %), over the whole log.
  const double quantum = log.esc_unit == "%" ? 0.05 : 0.5;
  std::map<long, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log.throttle[i] > 1e-9) groups[std::lround(log.esc_signal[i] / quantum)].push_back(i);
  std::vector<StepAverage> out;
  for (const auto& [key, rows] : groups) {
    StepAverage a;
    a.log = log.file;
    double sT = 0, sT2 = 0, sI = 0, sV = 0, sP = 0, sR = 0, sQ = 0, su = 0;
    std::size_t nR = 0, nQ = 0;
    double min_rpm = 1e300;
    for (std::size_t i : rows) {
      su += log.throttle[i];
      sT += log.thrust_N[i];
      sT2 += log.thrust_N[i] * log.thrust_N[i];
      sI += log.current_A[i];
      sV += log.voltage_V[i];
      sP += log.current_A[i] * log.voltage_V[i];
      if (!log.rpm.empty() && log.rpm[i] > 0) sR += log.rpm[i], ++nR, min_rpm = std::min(min_rpm, log.rpm[i]);
      if (!log.torque_Nm.empty() && log.torque_Nm[i] > 0) sQ += log.torque_Nm[i], ++nQ;
    }
    const double n = double(rows.size());
    a.throttle = su / n;
    a.thrust_N = sT / n;
    a.thrust_ripple_N = std::sqrt(std::max(0.0, sT2 / n - a.thrust_N * a.thrust_N));
    a.current_A = sI / n;
    a.voltage_V = sV / n;
    a.power_W = sP / n;
    a.efficiency_N_per_W = a.power_W > 0 ? a.thrust_N / a.power_W : 0;
    a.rpm_known = nR > 0;
    a.rpm = nR > 0 ? sR / double(nR) : 0;
    a.min_rpm = nR > 0 ? min_rpm : 0;
    a.has_torque = nQ > 0;
    a.torque_Nm = nQ > 0 ? sQ / double(nQ) : 0;
    if (!log.time_s.empty()) a.duration_s = log.time_s[rows.back()] - log.time_s[rows.front()];
    if (!(a.thrust_N > 0)) a.reliable = false, a.reason = "no thrust";
    else if (!(a.current_A > 0)) a.reliable = false, a.reason = "no current";
    out.push_back(a);
  }
  if (out.empty())
    throw InputError(log.file, "ESC signal", "no throttle steps (every row is at or below the ESC's low end point)");
  // A supply that sags far below its voltage at the lowest step (a current-limited
  // bench supply) is no longer the run's voltage: such steps are not fitted.
  const double v0 = out.front().voltage_V;
  for (StepAverage& a : out)
    if (a.reliable && a.voltage_V < (1 - kSupplySagFraction) * v0) {
      a.reliable = false;
      a.reason = fmt::format("supply sagged to {:.2f} V ({:.2f} V at the lowest step)", a.voltage_V, v0);
    }
  return out;
}

}  // namespace momav::sizing
