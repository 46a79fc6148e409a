// The `allocator:` section of an airframe file (flight/allocation/allocator_settings.hpp).
#include "flight/allocation/allocator_settings.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "core/airframe_file.hpp"
#include "io/errors.hpp"
#include "io/yaml_keys.hpp"
#include "io/text_file.hpp"

namespace momav::flight {
using namespace momav::core;

const char* to_string(SqpVariant v) { return v == SqpVariant::Paper ? "paper" : "guarded"; }

SqpVariant parse_sqp_variant(const std::string& name, const std::string& field, const std::string& file) {
  for (const SqpVariant v : {SqpVariant::Paper, SqpVariant::Guarded})
    if (name == to_string(v)) return v;
  throw InputError(file, field, "expected paper or guarded, got '" + name + "'");
}

namespace {

double number(const std::string& file, const YAML::Node& node, const std::string& key) {
  double x;
  try {
    x = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file, "allocator." + key, "not a number");
  }
  if (!std::isfinite(x)) throw InputError(file, "allocator." + key, "not finite");
  return x;
}

int integer(const std::string& file, const YAML::Node& node, const std::string& key) {
  const double x = number(file, node, key);
  if (x != std::floor(x) || std::abs(x) > 1e6) throw InputError(file, "allocator." + key, "not an integer");
  return int(x);
}

}  // namespace

void validate_allocator_settings(const AllocatorSettings& s, const std::string& origin) {
  auto bad = [&](const char* key, const std::string& why) { throw InputError(origin, std::string("allocator.") + key, why); };
  auto nonneg = [&](double v, const char* key) {
    if (!(v >= 0) || !std::isfinite(v)) bad(key, fmt::format("must be >= 0, got {}", v));
  };
  auto pos = [&](double v, const char* key) {
    if (!(v > 0) || !std::isfinite(v)) bad(key, fmt::format("must be > 0, got {}", v));
  };
  pos(s.uw, "uw");
  nonneg(s.upw, "upw");
  if (!(s.upl >= 0 && s.upl < 1)) bad("upl", fmt::format("must be in [0, 1), got {}", s.upl));
  if (!(s.uph > 0 && s.uph <= 1)) bad("uph", fmt::format("must be in (0, 1], got {}", s.uph));
  if (!(s.upl < s.uph)) bad("upl", fmt::format("must be below uph ({} >= {})", s.upl, s.uph));
  nonneg(s.aw, "aw");
  nonneg(s.apw, "apw");
  pos(s.aph_rad_s, "aph_rad_s");
  pos(s.du_max, "du_max");
  pos(s.da_max_rad, "da_max_rad");
  pos(s.tol_G, "tol_G");
  pos(s.tol_O, "tol_O");
  if (s.max_iter < 1) bad("max_iter", fmt::format("must be >= 1, got {}", s.max_iter));
  if (s.max_fail < 1) bad("max_fail", fmt::format("must be >= 1, got {}", s.max_fail));
}

AllocatorSettings parse_allocator_section(const YAML::Node& node, const std::string& origin) {
  AllocatorSettings s;
  if (!node) return s;
  if (!node.IsMap()) throw InputError(origin, "allocator", "expected a mapping of settings");
  for (const auto& kv : node) {
    const std::string key = io::yaml_key(kv.first, origin, "allocator");
    const YAML::Node& v = kv.second;
    if (key == "uw") s.uw = number(origin, v, key);
    else if (key == "upw") s.upw = number(origin, v, key);
    else if (key == "upl") s.upl = number(origin, v, key);
    else if (key == "uph") s.uph = number(origin, v, key);
    else if (key == "aw") s.aw = number(origin, v, key);
    else if (key == "apw") s.apw = number(origin, v, key);
    else if (key == "aph_rad_s") s.aph_rad_s = number(origin, v, key);
    else if (key == "du_max") s.du_max = number(origin, v, key);
    else if (key == "da_max_rad") s.da_max_rad = number(origin, v, key);
    else if (key == "tol_G") s.tol_G = number(origin, v, key);
    else if (key == "tol_O") s.tol_O = number(origin, v, key);
    else if (key == "max_iter") s.max_iter = integer(origin, v, key);
    else if (key == "max_fail") s.max_fail = integer(origin, v, key);
    else if (key == "lower_band_penalty") {
      try {
        s.lower_band_penalty = v.as<bool>();
      } catch (const YAML::Exception&) {
        throw InputError(origin, "allocator." + key, "expected true or false");
      }
    } else if (key == "variant") {
      s.variant = parse_sqp_variant(v.IsScalar() ? v.as<std::string>() : "", "allocator.variant", origin);
    } else {
      throw InputError(origin, "allocator." + key, "unknown field");
    }
  }
  validate_allocator_settings(s, origin);
  return s;
}

AllocatorSettings parse_allocator_settings(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin, "", fmt::format("YAML syntax error at line {}: {}", e.mark.line + 1, e.msg));
  }
  if (!root.IsMap()) return AllocatorSettings{};
  const YAML::Node& doc = root;
  return parse_allocator_section(doc["allocator"], origin);
}

AllocatorSettings allocator_settings(const AirframeFile& file) {
  return parse_allocator_section(file.section("allocator"), file.origin);
}

AllocatorSettings load_allocator_settings(const std::string& path) {
  const std::string text = io::read_text_file(path, "airframe file");
  return parse_allocator_settings(text, path);
}

}  // namespace momav::flight
