#pragma once
// Ground contact for the simulated drone: landing legs as contact points on a
// flat, level ground. Per leg tip (body frame r_i, world p_i = x + R r_i,
// velocity v_i): penetration d = ground - p_i.z; when d > 0 the normal force
// is max(0, k d - c v_i.z); friction is a stick-slip spring from the point
// where the tip touched down (stiffness k, damping c / 2), limited to
// mu F_n (beyond it the tip slides with mu F_n). From the airframe
// file's `ground_contact:` section (docs/airframe-format.md):
//   ground_contact:
//     legs_m: [[x, y, z], ...]   # leg tips, body frame
//     stiffness_N_m: 5000        # per leg
//     damping_N_s_m: 80          # per leg
//     friction: 0.5              # Coulomb coefficient
// The ground is placed so that the drone, level, rests with its body origin
// at world z = 0 (as the lab's motion capture was zeroed on the drone at
// rest): ground = min_i r_i.z + m g / (n k) (the tips sink in by the static
// compression). No allocation after construction.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "plant/rigid_body.hpp"

namespace YAML {
class Node;
}

namespace momav::core {
struct AirframeFile;
}

namespace momav::plant {

struct GroundContactParams {
  std::vector<Eigen::Vector3d> legs_m;
  double stiffness_N_m = 5000, damping_N_s_m = 80, friction = 0.5;
};

// The `ground_contact:` section of an airframe file (nullopt when absent);
// unknown fields and bad values are InputErrors naming the file and field.
// From the section node (undefined when absent):
std::optional<GroundContactParams> parse_ground_contact_section(const YAML::Node& node, const std::string& filename);
// From an airframe file already read (core/airframe_file.hpp):
std::optional<GroundContactParams> ground_contact(const core::AirframeFile& file);
// From YAML text (fuzz_ground_contact) or a file read for nothing else:
std::optional<GroundContactParams> load_ground_contact(const std::string& airframe_path);
std::optional<GroundContactParams> parse_ground_contact(const std::string& yaml_text, const std::string& filename);

struct ContactEvent {
  double t_s = 0;
  bool touchdown = false;  // false: lift-off (the last leg left the ground)
  double vertical_speed_m_s = 0;  // body origin, world z (negative when descending)
};

class GroundContact {
 public:
  static constexpr int kMaxEvents = 256;
  GroundContact(const GroundContactParams& p, double mass_kg, double gravity_m_s2);
  // Adds the contact force and torque (body frame, about the body origin) to f_b, m_b.
  void add_wrench(const RigidBodyState& s, double t_s, Eigen::Vector3d& f_b, Eigen::Vector3d& m_b);
  double ground_height_m() const { return ground_z_; }
  int legs_in_contact() const { return in_contact_; }
  int events() const { return n_events_; }
  const ContactEvent& event(int k) const { return events_[std::size_t(k)]; }
  const GroundContactParams& params() const { return p_; }

 private:
  GroundContactParams p_;
  double ground_z_ = 0;
  int in_contact_ = -1;  // -1: not evaluated yet
  std::array<ContactEvent, kMaxEvents> events_{};
  std::array<Eigen::Vector2d, 16> anchor_{};
  std::array<bool, 16> touching_{};
  int n_events_ = 0;
};

}  // namespace momav::plant
