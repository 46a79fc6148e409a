#include "monitor/airframe_json.hpp"

namespace momav::monitor {
using namespace momav::core;

namespace {
nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
}  // namespace

nlohmann::json airframe_json(const Airframe& a) {
  nlohmann::json arms = nlohmann::json::array();
  double reach = 0;
  for (const Arm& arm : a.arms) {
    arms.push_back({{"kind", arm.kind == ArmKind::Rotating ? "rotating" : "fixed"},
                    {"position_m", vec(arm.position_m)},
                    {"rotation_axis", vec(arm.rotation_axis)},
                    {"thrust_at_zero", vec(arm.thrust_at_zero)},
                    {"thrust_direction", vec(arm.thrust_direction)},
                    {"spin", arm.spin}});
    reach = std::max(reach, arm.position_m.norm());
  }
  return {{"name", a.name},
          {"title", a.title.empty() ? a.name : a.title},
          {"arm_count", a.arm_count()},
          {"arms", arms},
          {"reach_m", reach},
          {"mass_kg", a.mass_kg ? nlohmann::json(*a.mass_kg) : nlohmann::json(nullptr)}};
}

}  // namespace momav::monitor
