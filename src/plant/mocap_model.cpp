// Motion-capture model (plant/mocap_model.hpp).
#include "plant/mocap_model.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "io/errors.hpp"
#include "io/text_file.hpp"

namespace momav::plant {

Eigen::Quaterniond small_rotation(const Eigen::Vector3d& r) {
  const double a = r.norm();
  if (a < 1e-15) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, r / a));
}

namespace {
void check(double v, bool ok, const std::string& source, const std::string& field, const char* what) {
  if (!std::isfinite(v) || !ok) throw InputError(source, field, std::string("must be ") + what);
}
}  // namespace

void validate(const MocapOptions& o, const std::string& src) {
  check(o.rate_hz, o.rate_hz > 0 && o.rate_hz <= 10000, src, "rate_hz", "a finite number in (0, 10000]");
  check(o.latency_s, o.latency_s >= 0 && o.latency_s <= 1.0, src, "latency", "finite, >= 0 and at most 1 s");
  check(o.jitter_s, o.jitter_s >= 0 && o.jitter_s <= 0.1, src, "jitter", "finite, >= 0 and at most 100 ms");
  check(o.noise_position_m, o.noise_position_m >= 0, src, "noise_position", "finite and >= 0");
  check(o.noise_angle_rad, o.noise_angle_rad >= 0, src, "noise_orientation", "finite and >= 0");
  check(o.drift_position_m, o.drift_position_m >= 0, src, "drift_position", "finite and >= 0");
  check(o.drift_angle_rad, o.drift_angle_rad >= 0, src, "drift_orientation", "finite and >= 0");
  check(o.drift_time_constant_s, o.drift_time_constant_s > 0, src, "drift_time_constant_s", "finite and > 0");
  check(o.drop_fraction, o.drop_fraction >= 0 && o.drop_fraction < 1, src, "drop_fraction", "finite, in [0, 1)");
  check(o.occlusion_s, o.occlusion_s >= 0, src, "occlusion", "finite and >= 0");
  check(o.occlusion_start_s, true, src, "occlusion_start_s", "finite");
}

MocapOptions parse_mocap_yaml(const std::string& text, const std::string& src, const MocapOptions& defaults) {
  MocapOptions o = defaults;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(src, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root || root.IsNull()) return o;
  if (!root.IsMap()) throw InputError(src, "", "expected a map of mocap settings");
  struct Field {
    const char* name;
    double* into;
    double scale;
  };
  double seed = double(o.seed);
  const Field fields[] = {
      {"rate_hz", &o.rate_hz, 1.0},
      {"latency_ms", &o.latency_s, 1e-3},
      {"jitter_ms", &o.jitter_s, 1e-3},
      {"noise_position_mm", &o.noise_position_m, 1e-3},
      {"noise_orientation_deg", &o.noise_angle_rad, M_PI / 180.0},
      {"drift_position_mm", &o.drift_position_m, 1e-3},
      {"drift_orientation_deg", &o.drift_angle_rad, M_PI / 180.0},
      {"drift_time_constant_s", &o.drift_time_constant_s, 1.0},
      {"drop_fraction", &o.drop_fraction, 1.0},
      {"occlusion_ms", &o.occlusion_s, 1e-3},
      {"occlusion_start_s", &o.occlusion_start_s, 1.0},
      {"seed", &seed, 1.0},
  };
  for (const auto& kv : root) {
    std::string key;
    try {
      key = kv.first.as<std::string>();
    } catch (const YAML::Exception&) {
      throw InputError(src, "", "a key that is not a string");
    }
    const Field* f = nullptr;
    for (const Field& c : fields)
      if (key == c.name) f = &c;
    if (!f) throw InputError(src, key, "unknown field");
    double v = 0;
    try {
      if (!kv.second.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
      v = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(src, key, "not a number");
    }
    if (!std::isfinite(v)) throw InputError(src, key, "must be finite");
    // Each field's own range (named as in the file).
    const bool nonneg = key != "occlusion_start_s";
    if (nonneg && v < 0) throw InputError(src, key, "must be >= 0");
    if (key == "rate_hz" && !(v > 0 && v <= 10000)) throw InputError(src, key, "must be in (0, 10000]");
    if (key == "latency_ms" && v > 1000) throw InputError(src, key, "at most 1000 ms");
    if (key == "jitter_ms" && v > 100) throw InputError(src, key, "at most 100 ms");
    if (key == "drop_fraction" && !(v < 1)) throw InputError(src, key, "must be in [0, 1)");
    if (key == "drift_time_constant_s" && !(v > 0)) throw InputError(src, key, "must be > 0");
    if (key == "seed" && (v != std::floor(v) || v > 4294967295.0)) throw InputError(src, key, "must be an integer >= 0");
    *f->into = v * f->scale;
  }
  o.seed = unsigned(seed);
  validate(o, src);
  return o;
}

MocapOptions load_mocap_file(const std::string& path, const MocapOptions& defaults) {
  const std::string text = io::read_text_file(path, "mocap file");
  return parse_mocap_yaml(text, path, defaults);
}

MocapModel::MocapModel(const MocapOptions& o) : o_(o), rng_(o.seed) {
  phase_ = uniform_(rng_) / o_.rate_hz;  // phase of the camera clock
  t_next_ = phase_;
  // The bias starts from its stationary distribution.
  bias_p_ = o_.drift_position_m * Eigen::Vector3d(normal_(rng_), normal_(rng_), normal_(rng_));
  bias_r_ = o_.drift_angle_rad * Eigen::Vector3d(normal_(rng_), normal_(rng_), normal_(rng_));
}

MocapFrame MocapModel::capture(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  const double period = 1.0 / o_.rate_hz;
  MocapFrame f;
  f.frame_number = ++frame_;
  f.exposure_s = t_next_;
  t_next_ = phase_ + double(frame_) * period;  // exact camera clock, no accumulated rounding
  // Draws happen in the same order for every frame (reproducible whatever is enabled).
  const Eigen::Vector3d np(normal_(rng_), normal_(rng_), normal_(rng_));
  const Eigen::Vector3d nr(normal_(rng_), normal_(rng_), normal_(rng_));
  const Eigen::Vector3d dp(normal_(rng_), normal_(rng_), normal_(rng_));
  const Eigen::Vector3d dr(normal_(rng_), normal_(rng_), normal_(rng_));
  const double jitter = std::abs(normal_(rng_));
  const double drop = uniform_(rng_);
  // Gauss-Markov bias: b += -b dt / T + sigma sqrt(2 dt / T) n (stationary sigma).
  const double a = period / o_.drift_time_constant_s;
  const double k = std::sqrt(std::max(0.0, 1.0 - std::exp(-2.0 * a)));
  const double e = std::exp(-a);
  bias_p_ = e * bias_p_ + o_.drift_position_m * k * dp;
  bias_r_ = e * bias_r_ + o_.drift_angle_rad * k * dr;

  f.position_m = p + bias_p_ + o_.noise_position_m * np;
  f.orientation = (small_rotation(bias_r_ + o_.noise_angle_rad * nr) * q).normalized();
  f.arrival_s = std::max(last_arrival_, f.exposure_s + o_.latency_s + o_.jitter_s * jitter);
  last_arrival_ = f.arrival_s;
  f.dropped = drop < o_.drop_fraction;
  f.tracking_valid =
      !(o_.occlusion_s > 0 && f.exposure_s >= o_.occlusion_start_s && f.exposure_s < o_.occlusion_start_s + o_.occlusion_s);
  return f;
}

}  // namespace momav::plant
