#include "design/flight_defaults.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fmt/format.h>

#include "io/errors.hpp"
#include "io/text_file.hpp"

namespace momav::design {
using namespace momav::core;
namespace {

// sum_i (|r_i|^2 1 - r_i r_i^T) over the arms (unit point masses), diagonal.
Eigen::Vector3d point_mass_diagonal(const Airframe& a) {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (const Arm& arm : a.arms) {
    const Eigen::Vector3d& r = arm.position_m;
    d += Eigen::Vector3d(r.y() * r.y() + r.z() * r.z(), r.x() * r.x() + r.z() * r.z(), r.x() * r.x() + r.y() * r.y());
  }
  return d;
}

double reach_m(const Airframe& a) {
  double r = 0;
  for (const Arm& arm : a.arms) r = std::max(r, arm.position_m.norm());
  return r;
}

// Four significant digits, as a YAML scalar.
std::string short_number(double v) { return fmt::format("{:.4g}", v); }

// Multiplies the numeric entries named in `keys` of map `n` by `k`.
void scale(YAML::Node n, std::initializer_list<const char*> keys, double k) {
  for (const char* key : keys)
    if (n[key]) n[key] = short_number(n[key].as<double>() * k);
}

}  // namespace

FlightDefaults complete_for_flight(Airframe& af, const std::string& ref_path) {
  const std::string text = io::read_text_file(ref_path, "reference airframe");
  const Airframe ref = parse_airframe(text, ref_path);
  if (!ref.mass_kg) throw InputError(ref_path, "mass_kg", "missing (the reference for flight defaults)");
  if (!ref.inertia_kg_m2) throw InputError(ref_path, "inertia_kg_m2", "missing (the reference for flight defaults)");
  const YAML::Node root = YAML::Load(text);
  FlightDefaults out;
  const int n = af.arm_count(), n_ref = ref.arm_count();
  const std::string from = fmt::format("the reference airframe {}", ref_path);

  if (!af.motor.has_thrust()) {
    af.motor = ref.motor;
    for (Arm& arm : af.arms)
      if (!std::isfinite(arm.max_thrust_N) && !ref.arms.empty()) arm.max_thrust_N = ref.arms[0].max_thrust_N;
    out.notes.push_back(fmt::format("motor: {}'s (thrust constant {:.4g} N, torque constant {:.4g} N m{}{})", from,
                                    ref.motor.thrust_constant_N, ref.motor.torque_constant_Nm,
                                    ref.motor.model.empty() ? "" : ", model ", ref.motor.model));
  }
  bool spun = false;
  for (int i = 0; i < n; ++i)
    if (af.arms[std::size_t(i)].spin == 0) af.arms[std::size_t(i)].spin = i % 2 == 0 ? -1 : 1, spun = true;
  if (spun) out.notes.push_back("spin: alternating -1, +1 by arm index (arms without one)");

  if (!af.mass_kg) {
    af.mass_kg = *ref.mass_kg * double(n) / double(n_ref);
    out.notes.push_back(fmt::format("mass_kg: {:.4g} = {:.4g} kg x {} / {} arms ({}'s mass per arm)", *af.mass_kg,
                                    *ref.mass_kg, n, n_ref, from));
  }
  const double m = *af.mass_kg, mr = m / *ref.mass_kg;
  if (!af.inertia_kg_m2) {
    const Eigen::Vector3d ref_sum = point_mass_diagonal(ref) * (*ref.mass_kg / n_ref);
    const double k = ref.inertia_kg_m2->sum() / ref_sum.sum();
    af.inertia_kg_m2 = k * (m / n) * point_mass_diagonal(af);
    out.notes.push_back(fmt::format("inertia_kg_m2: [{:.4g}, {:.4g}, {:.4g}] = {:.3f} x the arms as point masses of "
                                    "m/N at the motors ({:.3f}: {}'s inertia over its point-mass sum)",
                                    (*af.inertia_kg_m2)[0], (*af.inertia_kg_m2)[1], (*af.inertia_kg_m2)[2], k, k, from));
  }
  const double jr = af.inertia_kg_m2->mean() / ref.inertia_kg_m2->mean();

  YAML::Node sections(YAML::NodeType::Map);
  if (const YAML::Node pc = root["pose_controller"]) {
    YAML::Node g = YAML::Clone(pc);
    if (g["position"]) scale(g["position"], {"P", "I", "D", "integral_limit_N"}, mr);
    if (g["orientation"]) scale(g["orientation"], {"P", "I", "D", "integral_limit_Nm"}, jr);
    scale(g, {"max_force_N"}, mr);
    scale(g, {"max_torque_Nm"}, jr);
    sections["pose_controller"] = g;
    out.notes.push_back(fmt::format("pose_controller: {}'s gains, position x {:.3f} (mass ratio), orientation x {:.3f} "
                                    "(mean inertia ratio)",
                                    from, mr, jr));
  }
  const YAML::Node gc = root["ground_contact"];
  if (!gc || !gc["legs_m"] || !gc["legs_m"].IsSequence() || gc["legs_m"].size() == 0)
    throw InputError(ref_path, "ground_contact.legs_m", "missing (the reference for flight defaults)");
  {
    double radius = 0, depth = 0;
    for (const auto& leg : gc["legs_m"]) {
      radius += std::hypot(leg[0].as<double>(), leg[1].as<double>());
      depth += leg[2].as<double>();
    }
    const double legs = double(gc["legs_m"].size()), lr = reach_m(af) / reach_m(ref);
    radius = radius / legs * lr;
    depth = depth / legs * lr;
    YAML::Node g = YAML::Clone(gc);
    YAML::Node tips(YAML::NodeType::Sequence);
    for (int k = 0; k < 3; ++k) {
      const double az = 2 * M_PI * k / 3;
      YAML::Node tip(YAML::NodeType::Sequence);
      tip.SetStyle(YAML::EmitterStyle::Flow);
      for (double v : {radius * std::cos(az), radius * std::sin(az), depth}) tip.push_back(short_number(std::abs(v) < 1e-9 ? 0.0 : v));
      tips.push_back(tip);
    }
    g["legs_m"] = tips;
    if (gc["hull_m"] && gc["hull_m"].IsSequence()) {  // the hull scales with the frame, the propellers stay
      YAML::Node hull(YAML::NodeType::Sequence);
      for (const auto& pt : gc["hull_m"]) {
        YAML::Node q(YAML::NodeType::Sequence);
        q.SetStyle(YAML::EmitterStyle::Flow);
        for (int k = 0; k < 3; ++k) q.push_back(short_number(pt[k].as<double>() * lr));
        hull.push_back(q);
      }
      g["hull_m"] = hull;
    }
    scale(g, {"stiffness_N_m", "damping_N_s_m"}, mr);
    sections["ground_contact"] = g;
    out.notes.push_back(fmt::format("ground_contact: 3 legs at radius {:.3f} m, tips {:.3f} m below the body origin "
                                    "({}'s legs x {:.3f}, the motor distance ratio), stiffness and damping x {:.3f}",
                                    radius, -depth, from, lr, mr));
  }
  for (const char* s : {"allocator", "flight"})
    if (root[s]) {
      sections[s] = YAML::Clone(root[s]);
      out.notes.push_back(fmt::format("{}: {}'s section", s, from));
    }
  YAML::Emitter e;
  e << sections;
  out.sections_yaml = std::string(e.c_str()) + "\n";
  return out;
}

}  // namespace momav::design
