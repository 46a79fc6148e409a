#include <gtest/gtest.h>

#include <fstream>

#include "core/rotation.hpp"
#include "flight/setpoint_source.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::flight;

namespace {
std::string write(const std::string& text) {
  static int n = 0;
  const std::string p = test::temp_dir("setpoints") + "/sp" + std::to_string(n++) + ".csv";
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(SetpointFile, InterpolatesPositionAndOrientation) {
  const SetpointFile f(write("t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,1,0,0,0\n2,1,0,1,0,0,90\n"));
  EXPECT_DOUBLE_EQ(f.duration_s(), 2.0);
  const Setpoint s = f.at(1.0);
  EXPECT_NEAR((s.position_m - Eigen::Vector3d(0.5, 0, 1)).norm(), 0, 1e-12);
  EXPECT_NEAR(s.rpy_deg.z(), 45.0, 1e-9);
  EXPECT_NEAR(s.velocity_m_s.x(), 0.5, 1e-12);
  EXPECT_NEAR(s.angular_velocity_rad_s.z(), deg2rad(45.0), 1e-9);
  EXPECT_NEAR(f.at(5.0).position_m.x(), 1.0, 1e-12);  // held after the end
  EXPECT_NEAR(f.at(-1.0).position_m.x(), 0.0, 1e-12);
}

TEST(SetpointFile, BadFilesNameTheRow) {
  try {
    SetpointFile f(write("0,0,0,1,0,0,0\n1,0,x,1,0,0,0\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "row 2");
  }
  EXPECT_THROW(SetpointFile(write("0,0,0,1,0,0,0\n0,0,0,1,0,0,0\n")), InputError);  // time not increasing
  EXPECT_THROW(SetpointFile(write("0,0,0,1,0,0\n")), InputError);
  EXPECT_THROW(SetpointFile(write("")), InputError);
  EXPECT_THROW(SetpointFile("/nonexistent/sp.csv"), InputError);
}

TEST(SetpointFile, FromTextReadsTheSameAsTheFile) {
  const std::string text = "t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,1,0,0,0\n# c\n2,1,0,1,0,0,90\n";
  const SetpointFile a(write(text));
  const SetpointFile b = SetpointFile::from_text(text, "mem.csv");
  EXPECT_DOUBLE_EQ(b.duration_s(), 2.0);
  for (double t : {-1.0, 0.0, 0.7, 1.5, 3.0}) {
    EXPECT_EQ(a.at(t).position_m, b.at(t).position_m);
    EXPECT_EQ(a.at(t).orientation.coeffs(), b.at(t).orientation.coeffs());
  }
  try {
    SetpointFile::from_text("0,0,0,1,0,0,0\n1,0,x,1,0,0,0\n", "mem.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "mem.csv");
    EXPECT_EQ(e.field(), "row 2");
  }
}
