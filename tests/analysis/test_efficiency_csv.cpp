// Reading orientation-map CSVs: round trip through write_efficiency_csv with
// known values, grid detection, and one clear error (file, line, column) for
// every kind of malformed input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "analysis/efficiency.hpp"
#include "analysis/efficiency_csv.hpp"
#include "core/rotation.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::analysis;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_orientation_csv(text, "maps/bad.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A synthetic map on a grid with X1 = 0.5 + roll/1000 + pitch/2000, X2 = 0.25; every
// point with roll > 90 infeasible.
EfficiencyMap synthetic_map(double step) {
  EfficiencyMap m;
  m.name = "synthetic";
  m.grid = roll_pitch_grid(step);
  for (const Orientation& o : m.grid.points) {
    EfficiencyPoint p;
    if (o.roll_deg > 90) {
      p.status = HoverStatus::Infeasible;
    } else {
      p.status = HoverStatus::Optimal;
      p.X1 = 0.5 + o.roll_deg / 1000 + o.pitch_deg / 2000;
      p.X2 = 0.25;
      p.thrust = ArmVector::Constant(3, 0.125);
    }
    m.points.push_back(p);
  }
  return m;
}

}  // namespace

TEST(EfficiencyCsv, RoundTripThroughTheWriterKeepsValuesStatusAndGrid) {
  const EfficiencyMap src = synthetic_map(10);
  const std::string dir = test::temp_dir("csvread");
  const std::string path = dir + "/efficiency_synthetic_unidirectional.csv";
  write_efficiency_csv(src, path);
  const OrientationMap m = read_orientation_csv(path);
  EXPECT_EQ(m.name, "synthetic");
  ASSERT_EQ(m.samples.size(), 37u * 37u);
  ASSERT_TRUE(m.is_grid);
  ASSERT_EQ(m.roll_values.size(), 37u);
  EXPECT_DOUBLE_EQ(m.roll_values.front(), -180);
  EXPECT_DOUBLE_EQ(m.pitch_values.back(), 180);
  ASSERT_TRUE(m.has_metric("X1"));
  ASSERT_TRUE(m.has_metric("X2"));
  EXPECT_TRUE(m.has_metric("thrust_per_weight_2"));
  const auto& x1 = m.metric("X1");
  for (std::size_t k = 0; k < m.samples.size(); ++k) {
    const MapSample& s = m.samples[k];
    EXPECT_NEAR((s.up_body - up_in_body(deg2rad(s.roll_deg), deg2rad(s.pitch_deg))).norm(), 0, 1e-8);
    if (s.roll_deg > 90) {
      EXPECT_EQ(s.status, PointStatus::Infeasible);
      EXPECT_TRUE(std::isnan(x1[k]));
    } else {
      EXPECT_EQ(s.status, PointStatus::Feasible);
      EXPECT_NEAR(x1[k], 0.5 + s.roll_deg / 1000 + s.pitch_deg / 2000, 1e-9);
    }
  }
  EXPECT_EQ(m.count(PointStatus::Infeasible), 9u * 37u);  // roll 100..180
}

TEST(EfficiencyCsv, InMemoryConversionMatchesTheFile) {
  const EfficiencyMap src = synthetic_map(30);
  const OrientationMap m = orientation_map_from(src);
  EXPECT_TRUE(m.is_grid);
  EXPECT_EQ(m.samples.size(), 13u * 13u);
  EXPECT_EQ(m.count(PointStatus::Infeasible), 3u * 13u);
  EXPECT_NEAR(m.metric("X1")[0], 0.5 - 0.18 - 0.09, 1e-12);
}

TEST(EfficiencyCsv, FeasibilityCsvWithoutUpColumnsOrMetrics) {
  const OrientationMap m = parse_orientation_csv(
      "roll_deg,pitch_deg,status\n0,0,feasible\n0,90,infeasible\n90,0,feasible\n90,90,failed\n", "feasibility_x.csv");
  EXPECT_EQ(m.name, "x");
  ASSERT_EQ(m.samples.size(), 4u);
  EXPECT_TRUE(m.is_grid);
  EXPECT_TRUE(m.metric_names.empty());
  EXPECT_NEAR((m.samples[1].up_body - Eigen::Vector3d(-1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_EQ(m.samples[3].status, PointStatus::Failed);
}

TEST(EfficiencyCsv, ScatteredSphereRowsAreNotAGrid) {
  const OrientationMap m =
      parse_orientation_csv("roll_deg,pitch_deg,status,X1\n0,0,optimal,1\n10,5,optimal,0.9\n-30,20,optimal,0.8\n"
                            "45,-10,optimal,0.7\n",
                            "sphere.csv");
  EXPECT_FALSE(m.is_grid);
}

TEST(EfficiencyCsv, MalformedInputNamesFileLineAndColumn) {
  std::string e = error_of("");
  EXPECT_NE(e.find("maps/bad.csv"), std::string::npos) << e;
  EXPECT_NE(e.find("empty"), std::string::npos) << e;

  e = error_of("roll_deg,status,X1\n0,optimal,1\n");
  EXPECT_NE(e.find("line 1"), std::string::npos) << e;
  EXPECT_NE(e.find("pitch_deg"), std::string::npos) << e;

  e = error_of("roll_deg,pitch_deg,status,X1\n0,0,optimal,1\n0,2,optimal,0.x5\n");
  EXPECT_NE(e.find("maps/bad.csv: line 3, column 4 (X1)"), std::string::npos) << e;

  e = error_of("roll_deg,pitch_deg,status,X1\n0,0,optimal,1\n0,2,optimal\n");
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("3 cells"), std::string::npos) << e;

  e = error_of("roll_deg,pitch_deg,status,X1\n0,0,maybe,1\n");
  EXPECT_NE(e.find("line 2, column 3 (status)"), std::string::npos) << e;

  e = error_of("roll_deg,pitch_deg,status,X1\n,0,optimal,1\n");
  EXPECT_NE(e.find("line 2, column 1 (roll_deg)"), std::string::npos) << e;

  e = error_of("roll_deg,pitch_deg,status,X1\n0,nan,optimal,1\n");
  EXPECT_NE(e.find("line 2, column 2 (pitch_deg)"), std::string::npos) << e;

  e = error_of("roll_deg,pitch_deg,status,up_x,up_y,up_z\n0,0,optimal,0,0,2\n");
  EXPECT_NE(e.find("unit vector"), std::string::npos) << e;

  e = error_of("roll_deg,pitch_deg,status,X1\n");
  EXPECT_NE(e.find("no data rows"), std::string::npos) << e;

  e = error_of("roll_deg,pitch_deg,status,X1,X1\n0,0,optimal,1,1\n");
  EXPECT_NE(e.find("duplicate"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
}

TEST(EfficiencyCsv, MissingFileAndMissingMetric) {
  try {
    read_orientation_csv("/nonexistent/efficiency_x.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/efficiency_x.csv: no such file"), std::string::npos) << e.what();
  }
  const OrientationMap m = parse_orientation_csv("roll_deg,pitch_deg,status,X1\n0,0,optimal,1\n", "a.csv");
  try {
    m.metric("X2");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.csv: X2: no such column"), std::string::npos) << e.what();
  }
}

TEST(EfficiencyCsv, NamesFromEfficiencyFileNames) {
  EXPECT_EQ(map_name_from_path("results/efficiency_oct_rot.csv"), "oct_rot");
  EXPECT_EQ(map_name_from_path("efficiency_odar_fix_unidirectional.csv"), "odar_fix");
  EXPECT_EQ(map_name_from_path("efficiency_momav_max13N.csv"), "momav");
  EXPECT_EQ(map_name_from_path("efficiency_momav_unidirectional_max6.5N.csv"), "momav");
  EXPECT_EQ(map_name_from_path("feasibility_hex_fix.csv"), "hex_fix");
  EXPECT_EQ(map_name_from_path("results/feasibility_momav_m2.5kg_max13N.csv"), "momav");
  EXPECT_EQ(map_name_from_path("feasibility_oct_fix_unidirectional_m2kg_max6.5N_minmax.csv"), "oct_fix");
  EXPECT_EQ(map_name_from_path("mine.csv"), "mine");
}

TEST(EfficiencyCsv, FeasibilityCsvColumnsAreMetricsToo) {
  // The columns write_feasibility_csv writes: margins are plottable metrics.
  const OrientationMap m = parse_orientation_csv(
      "roll_deg,pitch_deg,yaw_deg,up_x,up_y,up_z,status,X1,X2,force_margin_N,torque_margin_Nm,"
      "force_margin_outer_N,torque_margin_outer_Nm,thrust_N_0\n"
      "0,0,0,0,0,1,optimal,0.9,0.7,3.5,0.2,3.6,0.25,5\n"
      "0,90,0,-1,0,0,infeasible,,,,,,,\n",
      "feasibility_momav_m2.5kg_max13N.csv");
  EXPECT_EQ(m.name, "momav");
  ASSERT_TRUE(m.has_metric("force_margin_N"));
  EXPECT_DOUBLE_EQ(m.metric("force_margin_N")[0], 3.5);
  EXPECT_TRUE(std::isnan(m.metric("X1")[1]));
  EXPECT_EQ(m.samples[1].status, PointStatus::Infeasible);
}
