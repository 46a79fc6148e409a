#pragma once
// Ground contact for the simulated drone on a flat, level ground: the whole
// frame as contact points (core/ground_geometry.hpp): the landing legs' tips,
// the hull points, each motor (the arm's position_m) and the lowest point of
// each propeller's disc (radius propeller_radius_m about the motor, normal to
// the arm's thrust direction at its present angle). Per point (body frame r_i,
// world p_i = x + R r_i, velocity v_i): penetration d = ground - p_i.z; when
// d > 0 the normal force is max(0, k d - c v_i.z); friction is a stick-slip
// spring from the point where it touched down (stiffness k, damping c / 2),
// limited to mu F_n (beyond it the point slides with mu F_n). Any point but a
// leg tip touching is recorded (frame_contact()): with the motors running that
// is a crash (simulation/sim_flight.hpp's ground truth). From the airframe
// file's `ground_contact:` section (docs/airframe-format.md):
//   ground_contact:
//     legs_m: [[x, y, z], ...]   # leg tips, body frame
//     propeller_radius_m: 0.105  # optional
//     hull_m: [[x, y, z], ...]   # optional, body points
//     stiffness_N_m: 5000        # per point
//     damping_N_s_m: 80          # per point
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
struct Airframe;
}

namespace momav::plant {

struct GroundContactParams {
  std::vector<Eigen::Vector3d> legs_m;
  double propeller_radius_m = 0;
  std::vector<Eigen::Vector3d> hull_m;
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
  bool touchdown = false;  // false: lift-off (the last point left the ground)
  double vertical_speed_m_s = 0;  // body origin, world z (negative when descending)
};

enum class ContactPart { Leg, Hull, Motor, Propeller };
const char* to_string(ContactPart p);

// A point other than a leg tip began touching the ground.
struct FrameContactEvent {
  double t_s = 0;
  ContactPart part = ContactPart::Hull;
  int index = 0;                   // hull point or arm
  double vertical_speed_m_s = 0;   // of that point, world z (negative when descending)
};

class GroundContact {
 public:
  static constexpr int kMaxEvents = 256;
  static constexpr int kMaxPoints = 16 + 16 + 2 * 12;  // legs, hull, motors and propellers of 12 arms
  // Legs and hull only (no motors).
  GroundContact(const GroundContactParams& p, double mass_kg, double gravity_m_s2);
  // The whole frame: also each arm's motor and, with a propeller radius, its propeller.
  GroundContact(const GroundContactParams& p, const core::Airframe& airframe);
  // The propeller of `arm` turns with the arm: its disc is normal to the thrust direction (body frame).
  void set_propeller_normal(int arm, const Eigen::Vector3d& n_b);
  // Adds the contact force and torque (body frame, about the body origin) to f_b, m_b.
  void add_wrench(const RigidBodyState& s, double t_s, Eigen::Vector3d& f_b, Eigen::Vector3d& m_b);
  double ground_height_m() const { return ground_z_; }
  int legs_in_contact() const { return legs_in_contact_; }
  int points_in_contact() const { return in_contact_; }  // any part
  int frame_points_in_contact() const { return in_contact_ < 0 ? 0 : in_contact_ - legs_in_contact_; }
  // Touch-downs and lift-offs of the whole drone (any point).
  int events() const { return n_events_; }
  const ContactEvent& event(int k) const { return events_[std::size_t(k)]; }
  // Frame (not leg) contacts, in order; frame_contacts() counts all, the first kMaxEvents are kept.
  int frame_contacts() const { return n_frame_; }
  const FrameContactEvent& frame_contact(int k) const { return frame_events_[std::size_t(k)]; }
  const GroundContactParams& params() const { return p_; }

 private:
  struct Point {
    Eigen::Vector3d r_b = Eigen::Vector3d::Zero();  // motors and legs; a propeller: its motor
    ContactPart part = ContactPart::Leg;
    int index = 0;
  };
  void add_point(const Eigen::Vector3d& r, ContactPart part, int index);
  GroundContactParams p_;
  double ground_z_ = 0;
  int in_contact_ = -1;  // -1: not evaluated yet
  int legs_in_contact_ = 0;
  std::array<Point, kMaxPoints> points_{};
  int n_points_ = 0;
  std::array<Eigen::Vector3d, 12> prop_normal_{};
  std::array<ContactEvent, kMaxEvents> events_{};
  std::array<FrameContactEvent, kMaxEvents> frame_events_{};
  std::array<Eigen::Vector2d, kMaxPoints> anchor_{};
  std::array<bool, kMaxPoints> touching_{};
  int n_events_ = 0, n_frame_ = 0;
};

}  // namespace momav::plant
