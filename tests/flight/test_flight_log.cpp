#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "flight/arming_state.hpp"
#include "flight/flight_log.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;

TEST(ErrorStats, MeanSigmaP90ClosedForm) {
  // 1..10: mean 5.5, population sigma sqrt(8.25), P90 at rank 8.1 -> 9.1
  std::vector<double> v;
  for (int k = 10; k >= 1; --k) v.push_back(k);
  const ErrorStats s = error_stats(v);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  EXPECT_NEAR(s.sigma, std::sqrt(8.25), 1e-12);
  EXPECT_NEAR(s.p90, 9.1, 1e-12);
  EXPECT_DOUBLE_EQ(s.max, 10);
  EXPECT_EQ(s.samples, 10);
  EXPECT_EQ(error_stats({}).samples, 0);
}

TEST(FlightLog, StatisticsOnlyOverArmedRowsAndCapacityIsNeverExceeded) {
  FlightLog log;
  log.reserve(4);
  const std::size_t cap = log.rows().capacity();
  for (int k = 0; k < int(cap) + 3; ++k) {
    FlightLogRow r;
    r.t_s = k * 0.004;
    r.state = std::uint8_t(k % 2 ? ArmState::Armed : ArmState::Disarmed);
    r.position_error_mm = float(k);
    log.append(r);
  }
  EXPECT_EQ(log.rows().size(), cap);
  EXPECT_EQ(log.rows().capacity(), cap);
  EXPECT_EQ(log.dropped_rows(), 3);
  double sum = 0;
  int n = 0;
  for (int k = 1; k < int(cap); k += 2) sum += k, ++n;
  EXPECT_DOUBLE_EQ(log.position_error().mean, sum / n);
}

TEST(FlightLog, SingularityPeaksTakeTheMaxErrorAroundEachInstance) {
  FlightLog log;
  log.reserve(1000);
  for (int k = 0; k < 1000; ++k) {
    FlightLogRow r;
    r.t_s = k * 0.01;
    r.state = std::uint8_t(ArmState::Armed);
    const bool near1 = k >= 200 && k < 210, near2 = k >= 700 && k < 705;
    r.max_axis_vertical = near1 || near2 ? 0.995f : 0.5f;
    r.position_error_mm = k == 230 ? 12.0f : (k == 690 ? 4.0f : 1.0f);
    log.append(r);
  }
  const SingularityPeaks p = log.singularity_peaks(0.98, 0.5);
  EXPECT_EQ(p.count, 2);
  EXPECT_DOUBLE_EQ(p.mean_peak_mm, (12.0 + 4.0) / 2);
}

TEST(FlightLog, CsvHasAHeaderAndOneLinePerTick) {
  FlightLog log;
  log.reserve(3);
  for (int k = 0; k < 3; ++k) {
    FlightLogRow r;
    r.t_s = k;
    r.throttle[2] = 0.25f;
    log.append(r);
  }
  const std::string path = test::temp_dir("flightlog") + "/log.csv";
  log.write_csv(path);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t_s,state,x_m", 0), 0u);
  EXPECT_NE(header.find("throttle_5"), std::string::npos);
  EXPECT_NE(header.find("current_A_0"), std::string::npos);
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_NE(line.find(",disarmed,"), std::string::npos);
  }
  EXPECT_EQ(lines, 3);
}
