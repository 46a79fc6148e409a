// Landing legs on the ground: the resting height (closed form), damping of a
// drop, friction holding against a small side force, the file section.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/airframe.hpp"
#include "core/airframe_file.hpp"
#include "io/errors.hpp"
#include "plant/ground_contact.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::plant;

namespace {
struct Drop {
  GroundContactParams p;
  RigidBody body{2.5, Eigen::Vector3d(0.0214, 0.0192, 0.0208)};
  std::unique_ptr<GroundContact> g;
  Drop() {
    p = *load_ground_contact(test::geometry("momav"));
    g = std::make_unique<GroundContact>(p, 2.5, 9.80665);
  }
  void run(double seconds, const Eigen::Vector3d& extra_world_force = Eigen::Vector3d::Zero()) {
    for (int k = 0; k < int(seconds / 0.001); ++k) {
      Eigen::Vector3d f = body.state().orientation.conjugate() * extra_world_force, m = Eigen::Vector3d::Zero();
      g->add_wrench(body.state(), k * 0.001, f, m);
      body.step(f, m, 0.001);
    }
  }
};
}  // namespace

TEST(GroundContact, AirframeFileSectionAndRestingHeight) {
  const GroundContactParams p = *load_ground_contact(test::geometry("momav"));
  ASSERT_EQ(p.legs_m.size(), 3u);
  EXPECT_DOUBLE_EQ(p.legs_m[0].z(), -0.22);
  // Resting, the tips sink one static compression m g / (n k) into the ground.
  GroundContact g(p, 2.5, 9.80665);
  EXPECT_NEAR(g.ground_height_m(), -0.22 + 2.5 * 9.80665 / (3 * p.stiffness_N_m), 1e-12);
  // Airframe loader accepts the section; other geometries have none.
  EXPECT_NO_THROW(load_airframe(test::geometry("momav")));
  EXPECT_FALSE(load_ground_contact(test::geometry("hex_rot")).has_value());
}

TEST(GroundContact, DropSettlesAtRestWithoutBouncingAway) {
  Drop d;
  d.body.state().position_m = Eigen::Vector3d(0, 0, 0.05);
  d.run(3.0);
  EXPECT_NEAR(d.body.state().position_m.z(), 0.0, 1e-4);  // body origin rests at z = 0
  EXPECT_LT(d.body.state().velocity_m_s.norm(), 1e-3);
  EXPECT_EQ(d.g->legs_in_contact(), 3);
  // Touchdown speed of the first contact: free fall to the ground, 0.05 m less the compression, sqrt(2 g h).
  ASSERT_GE(d.g->events(), 1);
  EXPECT_TRUE(d.g->event(0).touchdown);
  const double h = 0.05 - 2.5 * 9.80665 / (3 * d.p.stiffness_N_m);
  EXPECT_NEAR(-d.g->event(0).vertical_speed_m_s, std::sqrt(2 * 9.80665 * h), 0.01);
  // Well damped: at most one short hop.
  EXPECT_LE(d.g->events(), 3);
  // A tilted drop comes to rest on its three legs, nearly level (the stuck feet keep a little preload).
  Drop t;
  t.body.state().position_m = Eigen::Vector3d(0, 0, 0.03);
  t.body.state().orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  t.run(3.0);
  EXPECT_LT(Eigen::AngleAxisd(t.body.state().orientation).angle(), 0.03);
  EXPECT_EQ(t.g->legs_in_contact(), 3);
  EXPECT_LT(t.body.state().velocity_m_s.norm(), 1e-3);
}

TEST(GroundContact, FrictionHoldsBelowMuTimesWeightAndSlidesAbove) {
  const double W = 2.5 * 9.80665;
  Drop hold;
  hold.run(1.0);
  const double x0 = hold.body.state().position_m.x();
  // Pushed towards -x (over the single rear leg, so it does not tip: 0.22 m lever vs 0.154 m).
  hold.run(2.0, Eigen::Vector3d(-0.3 * W, 0, 0));  // below mu W = 0.5 W
  EXPECT_LT(std::abs(hold.body.state().position_m.x() - x0), 0.005);  // the legs' tangential springs give a little
  Drop slide;
  slide.run(1.0);
  slide.run(1.0, Eigen::Vector3d(-0.6 * W, 0, 0));
  // Slides with a = (0.6 - 0.5) g: about 0.49 m after 1 s.
  EXPECT_NEAR(slide.body.state().position_m.x(), -0.5 * 0.1 * 9.80665, 0.12);
  EXPECT_EQ(slide.g->legs_in_contact(), 3);  // slid, did not tip
}

TEST(GroundContact, SectionOfTheAirframeFileReadOnce) {
  const AirframeFile f = read_airframe_file(test::geometry("momav"));
  const std::optional<GroundContactParams> p = ground_contact(f);
  ASSERT_TRUE(p.has_value());
  ASSERT_EQ(p->legs_m.size(), 3u);  // geometries/momav.yaml: three legs, tips 0.22 m below the origin
  EXPECT_DOUBLE_EQ(p->legs_m[1].x(), -0.1543);
  EXPECT_DOUBLE_EQ(p->legs_m[2].z(), -0.22);
  EXPECT_DOUBLE_EQ(p->stiffness_N_m, 5000);
  EXPECT_DOUBLE_EQ(p->damping_N_s_m, 80);
  EXPECT_FALSE(ground_contact(read_airframe_file(test::geometry("hex_rot"))).has_value());
  const AirframeFile bad = parse_airframe_file(
      "arms:\n  - {position_m: [1, 0, 0], rotation_axis: [1, 0, 0]}\n  - {position_m: [0, 1, 0], rotation_axis: [0, 1, 0]}\n"
      "  - {position_m: [-1, 0, 0], rotation_axis: [-1, 0, 0]}\n  - {position_m: [0, -1, 0], rotation_axis: [0, -1, 0]}\n"
      "ground_contact: {legs_m: [[0,0,-0.2],[0,1,-0.2],[1,0,-0.2]], friction: -1}\n",
      "legs.yaml");
  try {
    ground_contact(bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "legs.yaml");
    EXPECT_EQ(e.field(), "ground_contact.friction");
  }
}

TEST(GroundContact, BadSectionIsInputErrorNamingTheField) {
  for (const char* bad : {"ground_contact: {legs_m: [[0,0,-0.2],[0,1,-0.2],[1,0,-0.2]], spring: 3}\n",
                          "ground_contact: {legs_m: [[0,0,-0.2]]}\n",
                          "ground_contact: {legs_m: [[0,0,-0.2],[0,1,-0.2],[1,0,-0.2]], stiffness_N_m: -5}\n"}) {
    EXPECT_THROW(parse_ground_contact(bad, "a.yaml"), InputError) << bad;
  }
  try {
    parse_ground_contact("ground_contact: {legs_m: [[0,0,-0.2],[0,1,-0.2],[1,0,-0.2]], spring: 3}\n", "a.yaml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "ground_contact.spring");
  }
}

namespace {
// The whole frame (legs, hull, motors, propellers at the arms' rest angle) with the airframe.
struct FrameDrop {
  Airframe af = load_airframe(test::geometry("momav"));
  GroundContactParams p = *load_ground_contact(test::geometry("momav"));
  RigidBody body{2.5, Eigen::Vector3d(0.0214, 0.0192, 0.0208)};
  GroundContact g{p, af};
  void run(double seconds) {
    for (int k = 0; k < int(seconds / 0.001); ++k) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
      g.add_wrench(body.state(), k * 0.001, f, m);
      body.step(f, m, 0.001);
    }
  }
  double tilt_deg() const {
    return std::acos(std::clamp((body.state().orientation * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0)) * 180 / M_PI;
  }
};
}  // namespace

// Dropped upside down, the drone rests on the three upper propellers (arms 0, 2, 4 at z = 0.1091 m,
// discs normal to the thrust at angle 0, whose z component is 1/sqrt(3)): each disc reaches
// 0.1091 + 0.105 sqrt(1 - 1/3) = 0.1948 m from the body plane, so the origin rests that far over the
// ground less one static compression: z = -0.22 + d + 0.1948 - d = -0.0252 m (d = m g / (3 k), the
// same on the legs and the discs). Leg tips only, it sank to -0.44 m.
TEST(GroundContact, InvertedDropRestsOnThePropellersAndIsAFrameContact) {
  FrameDrop d;
  d.body.state().position_m = Eigen::Vector3d(0, 0, 0.05);
  d.body.state().orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  d.run(3.0);
  const double disc = 0.1091 + 0.105 * std::sqrt(1.0 - 1.0 / 3.0);
  EXPECT_NEAR(d.body.state().position_m.z(), -0.22 + disc, 0.003);
  EXPECT_GT(d.body.state().position_m.z(), -0.05);
  EXPECT_LT(d.body.state().velocity_m_s.norm(), 1e-3);
  EXPECT_EQ(d.g.legs_in_contact(), 0);
  EXPECT_EQ(d.g.frame_points_in_contact(), 3);
  ASSERT_GE(d.g.frame_contacts(), 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(d.g.frame_contact(k).part, ContactPart::Propeller);
    EXPECT_EQ(d.g.frame_contact(k).index % 2, 0);  // the upper arms 0, 2, 4
  }
  // Legs only (the old model): nothing holds the inverted body up.
  Drop legs;
  legs.p.hull_m.clear();
  legs.g = std::make_unique<GroundContact>(legs.p, 2.5, 9.80665);
  legs.body.state().position_m = Eigen::Vector3d(0, 0, 0.05);
  legs.body.state().orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  legs.run(1.0);
  EXPECT_LT(legs.body.state().position_m.z(), -0.3);
}

// Touching down tilted beyond the legs' tip-over angle over an edge (19.3 deg: the two front legs
// at x = 0.0772 m, 0.22 m deep) it falls over on to a motor or propeller; within it (10 deg) it
// settles on its three legs and nothing else touches.
TEST(GroundContact, TiltedTouchBeyondTheTipOverAngleFallsOnToTheFrame) {
  FrameDrop over;
  over.body.state().position_m = Eigen::Vector3d(0, 0, 0.01);
  over.body.state().orientation = Eigen::Quaterniond(Eigen::AngleAxisd(35 * M_PI / 180, Eigen::Vector3d::UnitY()));
  over.run(3.0);
  EXPECT_GT(over.g.frame_contacts(), 0);
  EXPECT_GT(over.tilt_deg(), 40.0);
  EXPECT_LT(over.g.legs_in_contact(), 3);
  FrameDrop stand;
  stand.body.state().position_m = Eigen::Vector3d(0, 0, 0.01);
  stand.body.state().orientation = Eigen::Quaterniond(Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitY()));
  stand.run(3.0);
  EXPECT_EQ(stand.g.frame_contacts(), 0);
  EXPECT_EQ(stand.g.legs_in_contact(), 3);
  EXPECT_LT(stand.tilt_deg(), 2.0);
}
