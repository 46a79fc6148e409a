// The touchdown speed a flight reports from its own log: motion capture at
// 120 Hz held in 250 Hz rows, with millimetre noise, against the true speed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "flight/flight_log.hpp"
#include "flight/flight_outcome.hpp"

using namespace momav::flight;

namespace {

// Rows of a descent at constant speed v_m_s onto z = 0: each 250 Hz row holds
// the latest 120 Hz frame (noise sigma_m); returns the rows and sets k to the
// first row within 0.02 m of the ground, as flight_outcome finds touchdown.
std::vector<FlightLogRow> descent(double v_m_s, double sigma_m, unsigned seed, std::size_t& k) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  std::vector<FlightLogRow> rows;
  double frame_z = 0.3, next_frame_t = 0;
  const double phase = std::uniform_real_distribution<double>(0, 1.0 / 120)(rng);
  next_frame_t = phase;
  k = 0;
  for (int i = 0; i < 1000; ++i) {
    const double t = i / 250.0;
    while (next_frame_t <= t) {
      frame_z = std::max(0.0, 0.3 - v_m_s * next_frame_t) + noise(rng);
      next_frame_t += 1.0 / 120;
    }
    FlightLogRow r{};
    r.t_s = t;
    r.position_m[2] = float(frame_z);
    rows.push_back(r);
    if (k == 0 && frame_z < 0.02) k = rows.size() - 1;
  }
  return rows;
}

}  // namespace

TEST(TouchdownSpeed, LineFitOverFramesGivesTheTrueSpeedWithinNoiseAndFrameTiming) {
  for (double v : {0.15, 0.38, 0.8, 2.0}) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
      std::size_t k = 0;
      const std::vector<FlightLogRow> rows = descent(v, 0.001, seed, k);
      ASSERT_GT(k, 10u);
      const std::optional<double> est = descent_speed_before(rows, k);
      ASSERT_TRUE(est.has_value());
      // 1 mm noise over ~12 frames: ~0.01 m/s; a frame is seen up to one 4 ms row late: ~1.2 % of v (1 sigma).
      EXPECT_NEAR(*est, v, 0.03 + 0.05 * v) << "v " << v << " seed " << seed;
    }
  }
}

TEST(TouchdownSpeed, AFewRowsGiveTheDifferenceAndNoRowsNoSpeed) {
  std::vector<FlightLogRow> rows(2);
  rows[0].t_s = 0.0, rows[0].position_m[2] = 0.10f;
  rows[1].t_s = 0.004, rows[1].position_m[2] = 0.098f;
  const std::optional<double> est = descent_speed_before(rows, 1);
  ASSERT_TRUE(est.has_value());
  EXPECT_NEAR(*est, 0.002 / 0.004, 1e-4);
  EXPECT_FALSE(descent_speed_before({}, 0).has_value());
}
