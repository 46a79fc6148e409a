// Mocap settings from a file and flags (simulation/mocap_settings.hpp).
#include "simulation/mocap_settings.hpp"

#include <cmath>

#include "io/data_paths.hpp"
#include "io/errors.hpp"

namespace momav::simulation {

plant::MocapOptions mocap_options_from_cli(const std::string& file, const std::vector<MocapFlag>& flags,
                                         bool seed_given, unsigned seed) {
  plant::MocapOptions o;
  if (!file.empty()) o = plant::load_mocap_file(io::resolve_data_file(file, "configs/mocap", ".yaml"));
  for (const MocapFlag& f : flags) {
    if (!f.given) continue;
    const double v = f.value;
    if (!std::isfinite(v) || v < 0) throw InputError("", f.flag, "must be a finite number >= 0");
    if (f.flag == "--mocap-rate-hz") {
      if (!(v > 0) || v > 10000) throw InputError("", f.flag, "must be in (0, 10000] Hz");
      o.rate_hz = v;
    } else if (f.flag == "--pose-latency-ms") {
      if (v > 1000) throw InputError("", f.flag, "at most 1000 ms");
      o.latency_s = v * 1e-3;
    } else if (f.flag == "--pose-jitter-ms") {
      if (v > 100) throw InputError("", f.flag, "at most 100 ms");
      o.jitter_s = v * 1e-3;
    } else if (f.flag == "--pose-noise-mm") {
      o.noise_position_m = v * 1e-3;
    } else if (f.flag == "--pose-noise-deg") {
      o.noise_angle_rad = v * M_PI / 180.0;
    } else if (f.flag == "--pose-drop-fraction") {
      if (!(v < 1)) throw InputError("", f.flag, "must be in [0, 1)");
      o.drop_fraction = v;
    } else if (f.flag == "--pose-occlusion-ms") {
      o.occlusion_s = v * 1e-3;
    } else {
      throw InputError("", f.flag, "unknown motion-capture flag");
    }
  }
  if (seed_given) o.seed = seed;
  plant::validate(o, file);
  return o;
}

}  // namespace momav::simulation
