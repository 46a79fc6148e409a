#include "sizing/motor_catalog.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <set>
#include <sstream>

#include "io/errors.hpp"
#include "io/text_file.hpp"
#include "sizing/vendor_log.hpp"

namespace momav::sizing {
namespace fs = std::filesystem;

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n\"");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n\"");
  return s.substr(b, e - b + 1);
}

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\', q += c;
    else if (c == '\n') q += "\\n";
    else q += c;
  }
  return q + "\"";
}

bool decompose(const std::string& stem, std::size_t at, const std::vector<const NameKeyEntry*>& codes,
               std::set<std::string>& used, std::vector<const NameKeyEntry*>& out) {
  if (at == stem.size()) return true;
  for (const NameKeyEntry* e : codes) {
    if (used.count(e->kind) || stem.compare(at, e->code.size(), e->code) != 0) continue;
    used.insert(e->kind);
    out.push_back(e);
    if (decompose(stem, at + e->code.size(), codes, used, out)) return true;
    out.pop_back();
    used.erase(e->kind);
  }
  return false;
}

}  // namespace

std::string slug(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c)) out += char(std::tolower(c));
    else if (c == '.') out += '.';
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && (out.back() == '-' || out.back() == '.')) out.pop_back();
  return out.empty() ? "motor" : out;
}

std::vector<NameKeyEntry> parse_name_key(const std::string& raw, const std::string& origin) {
  std::istringstream in(normalize_csv_text(raw));
  std::string line;
  std::vector<NameKeyEntry> key;
  std::size_t line_no = 0;
  std::set<std::string> codes;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const auto c1 = line.find(','), c2 = c1 == std::string::npos ? c1 : line.find(',', c1 + 1);
    if (c2 == std::string::npos)
      throw InputError(origin, fmt::format("line {}", line_no), "expected code,kind,name");
    NameKeyEntry e{trim(line.substr(0, c1)), trim(line.substr(c1 + 1, c2 - c1 - 1)), trim(line.substr(c2 + 1))};
    for (auto& ch : e.kind) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    if (key.empty() && e.code == "code" && e.kind == "kind") continue;  // header line
    if (e.code.empty() || e.kind.empty() || e.name.empty())
      throw InputError(origin, fmt::format("line {}", line_no), "code, kind and name must not be empty");
    if (!codes.insert(e.kind + "\n" + e.code).second)
      throw InputError(origin, fmt::format("line {}", line_no), fmt::format("code '{}' given twice for {}", e.code, e.kind));
    key.push_back(e);
  }
  if (key.empty()) throw InputError(origin, "", "no entries (expected lines code,kind,name)");
  return key;
}

std::vector<NameKeyEntry> load_name_key(const std::string& path) {
  return parse_name_key(io::read_text_file(path, "name key"), path);
}

LogName name_from_key(const std::string& stem, const std::vector<NameKeyEntry>& key) {
  std::vector<const NameKeyEntry*> codes;
  for (const auto& e : key) codes.push_back(&e);
  std::stable_sort(codes.begin(), codes.end(), [](auto* a, auto* b) { return a->code.size() > b->code.size(); });
  std::set<std::string> used;
  std::vector<const NameKeyEntry*> parts;
  LogName n;
  if (!decompose(stem, 0, codes, used, parts)) {
    n.motor = stem;
    return n;
  }
  n.from_key = true;
  std::vector<std::string> extra;
  for (const NameKeyEntry* e : parts) {
    if (e->kind == "motor") n.motor = e->name;
    else if (e->kind == "propeller" || e->kind == "prop") n.propeller = e->name;
    else if (e->kind == "supply" || e->kind == "voltage" || e->kind == "battery") n.supply = e->name;
    else extra.push_back(e->name);
  }
  for (const auto& x : extra) n.motor += (n.motor.empty() ? "" : " ") + x;
  if (n.motor.empty()) n.motor = stem;
  return n;
}

Catalog build_catalog(const std::vector<std::string>& logs, const std::vector<NameKeyEntry>* key,
                      const MotorFitOptions& opt, const std::function<void(std::size_t, std::size_t)>& progress) {
  Catalog cat;
  // Read and check every log on its own; group the usable ones by motor and propeller.
  struct Named {
    StandRun run;
    LogName name;
  };
  std::map<std::pair<std::string, std::string>, std::vector<Named>> groups;
  std::vector<std::pair<std::string, std::string>> order;
  std::size_t done = 0;
  for (const auto& log : logs) {
    try {
      StandRun run = read_stand_run(log, opt);
      MotorFitOptions one = opt;
      fit_motor_model(run.steps, one);  // enough reliable, increasing steps?
      const std::string stem = fs::path(log).stem().string();
      LogName name = key ? name_from_key(stem, *key) : LogName{stem, "", "", false};
      const auto id = std::make_pair(name.motor, name.propeller);
      if (!groups.count(id)) order.push_back(id);
      groups[id].push_back({std::move(run), name});
    } catch (const InputError& e) {
      cat.rejected.push_back({log, e.what()});
    }
    if (progress) progress(++done, logs.size());
  }
  std::set<std::string> files;
  for (const auto& id : order) {
    const std::vector<Named>& g = groups[id];
    std::vector<StandRun> runs;
    for (const auto& n : g) runs.push_back(n.run);
    std::vector<MotorModel> models;
    MotorFitOptions gopt = opt;
    gopt.name = id.second.empty() ? id.first : id.first + " + " + id.second;
    try {
      models = fit_motor_models(runs, gopt);
    } catch (const InputError& e) {
      // The voltage fit failed: each log on its own, with the proportional voltage assumption.
      cat.notes.push_back(fmt::format("{}: voltage dependence not fitted ({}); each voltage stands alone", gopt.name,
                                      e.what()));
      models.clear();
      for (const auto& r : runs) models.push_back(fit_motor_models({r}, gopt).front());
    }
    for (MotorModel& m : models) {
      // Names and supply from the key entries of the logs the model came from.
      const Named* src = &g.front();
      for (const auto& n : g)
        if (!m.fitted_from.empty() && n.run.file == m.fitted_from.front()) src = &n;
      m.motor = src->name.motor;
      m.propeller = src->name.propeller;
      m.supply = src->name.supply;
      std::set<std::string> supplies;
      for (const auto& n : g)
        if (std::find(m.fitted_from.begin(), m.fitted_from.end(), n.run.file) != m.fitted_from.end())
          supplies.insert(n.name.supply);
      if (supplies.size() > 1)
        cat.notes.push_back(fmt::format("{}: logs named for different supplies measured the same voltage "
                                        "({:.2f} V, within {:.0f} %): averaged into one model",
                                        gopt.name, m.reference_voltage_V(), 100 * opt.voltage_group_tolerance));
      const std::string name = gopt.name + fmt::format(" @ {:.1f} V", m.reference_voltage_V());
      MotorModel named(name, m.reference_voltage_V(), m.table_throttle(), m.table_thrust_N(), m.table_current_A());
      named.description = m.supply.empty() ? "" : "supply " + m.supply;
      named.fitted_from = m.fitted_from;
      named.steps = m.steps;
      named.fit_rms_thrust_N = m.fit_rms_thrust_N;
      named.fit_rms_current_A = m.fit_rms_current_A;
      named.motor = m.motor;
      named.propeller = m.propeller;
      named.supply = m.supply;
      named.log_format = m.log_format;
      named.assumptions = m.assumptions;
      if (m.voltage_dependence().fitted) named.set_voltage_dependence(m.voltage_dependence());
      std::string base = slug(m.motor) + (m.propeller.empty() ? "" : "_" + slug(m.propeller)) +
                         fmt::format("_{:.1f}V", m.reference_voltage_V());
      std::string file = base + ".yaml";
      for (int k = 2; files.count(file); ++k) file = fmt::format("{}_{}.yaml", base, k);
      files.insert(file);
      CatalogModel cm{file, named, named.steps.size(), 0};
      for (const auto& s : named.steps) cm.reliable_steps += s.reliable;
      cat.models.push_back(std::move(cm));
    }
  }
  return cat;
}

std::string catalog_yaml(const Catalog& c, const MotorFitOptions& opt) {
  std::ostringstream o;
  o << "# Motor catalog (momav motor catalog; docs/sizing.md): one motor file per motor, propeller and voltage.\n"
    << "# fit_rms: leave-one-out error of each table; voltage_model: exponents fitted across the voltages of one\n"
    << "# motor and propeller, with the relative error of the other voltages' steps (rms_rel) and with both\n"
    << "# exponents 1 (rms_rel_proportional).\n";
  o << "name_key: " << (c.name_key.empty() ? "null" : quote(c.name_key)) << "\n";
  o << fmt::format("esc_signal_us: [{:g}, {:g}]   # throttle 0 and 1 of vendor exports\n", opt.vendor.esc_min_us,
                   opt.vendor.esc_max_us);
  o << "models:\n";
  if (c.models.empty()) o << "  []\n";
  for (const auto& cm : c.models) {
    const MotorModel& m = cm.model;
    const Interval t = m.at_voltage(m.reference_voltage_V()).thrust_range();
    o << "  - file: " << quote(cm.file) << "\n";
    o << "    motor: " << quote(m.motor) << "\n";
    o << "    propeller: " << quote(m.propeller) << "\n";
    o << "    supply: " << quote(m.supply) << "\n";
    o << fmt::format("    voltage_V: {:.4g}\n", m.reference_voltage_V());
    o << "    fitted_from: [";
    for (std::size_t k = 0; k < m.fitted_from.size(); ++k) o << (k ? ", " : "") << quote(m.fitted_from[k]);
    o << "]\n";
    o << fmt::format("    steps: {}\n    reliable_steps: {}\n", cm.steps, cm.reliable_steps);
    bool any = false;
    for (const auto& s : m.steps)
      if (!s.reliable) {
        if (!any) o << "    not_fitted:\n";
        any = true;
        o << "      - " << quote(fmt::format("throttle {:.3f}: {}", s.throttle, s.reason)) << "\n";
      }
    o << fmt::format("    thrust_range_N: [{:.4g}, {:.4g}]\n", t.min, t.max);
    o << fmt::format("    fit_rms: {{thrust_N: {:.4g}, current_A: {:.4g}}}\n", m.fit_rms_thrust_N, m.fit_rms_current_A);
    if (const VoltageDependence& d = m.voltage_dependence(); d.fitted) {
      std::string volts;
      for (double v : d.measured_V) volts += fmt::format("{}{:.4g}", volts.empty() ? "" : ", ", v);
      o << fmt::format("    voltage_model: {{thrust_exponent: {:.4g}, current_exponent: {:.4g}, reference_V: {:.4g}, "
                       "measured_V: [{}], points: {}, rms_rel: {{thrust: {:.4g}, current: {:.4g}}}, "
                       "rms_rel_proportional: {{thrust: {:.4g}, current: {:.4g}}}}}\n",
                       d.thrust_exponent, d.current_exponent, d.reference_V, volts, d.current_points,
                       d.rms_thrust_rel, d.rms_current_rel, d.rms_thrust_rel_proportional,
                       d.rms_current_rel_proportional);
    }
  }
  o << "rejected:\n";
  if (c.rejected.empty()) o << "  []\n";
  for (const auto& r : c.rejected) o << "  - {log: " << quote(r.log) << ", reason: " << quote(r.reason) << "}\n";
  o << "notes:\n";
  if (c.notes.empty()) o << "  []\n";
  for (const auto& n : c.notes) o << "  - " << quote(n) << "\n";
  return o.str();
}

std::vector<MotorModel> load_motor_catalog(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "motor catalog", "not a folder");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if ((ext == ".yaml" || ext == ".yml") && e.path().filename() != "catalog.yaml" && e.is_regular_file())
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw InputError(dir, "motor catalog", "no motor files (*.yaml besides catalog.yaml; made by momav motor catalog)");
  std::vector<MotorModel> out;
  for (const auto& f : files) {
    MotorModel m = load_motor_model(f);
    if (m.motor.empty()) m.motor = m.name();
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace momav::sizing
