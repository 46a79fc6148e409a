// Ranking a hand-made catalog (sizing/catalog_sizing.hpp) whose answer is known by hand.
// Airframe: MOMAV, whose exact worst case is X2 = 2/3 (the paper), so the worst
// hover thrust per motor is m g / (6 x 2/3) = m g / 4. Motors: linear tables at 10 V,
//   M1: T = 10 u N, I = 0.5 T A;  M2: T = 10 u, I = 0.4 T;  M3: T = 4 u, I = 0.3 T,
// so the electrical power per motor is P = 10 I = k T (k = 5, 4, 3 W/N) at every thrust
// (also on the line to 0 W at 0 N below the table), and the hover power at every
// orientation is k x (sum of the motor thrusts) = k W S with S the same for all.
// Batteries at 10 V (2 cells x 5 V): A 1000 mAh, 0.2 kg; B 2000 mAh, 0.5 kg
// (usable 0.8: 8 Wh, 16 Wh); C 4 cells (20 V: outside the measured 10 V +-15 %).
// Flight time = E / (k W S): with mass 1 kg without battery,
//   M2+B: 16/(4 x 1.5) ; M1+B: 16/(5 x 1.5) ; M2+A: 8/(4 x 1.2) ; M1+A: 8/(5 x 1.2),
// ratios M2+B / M1+B = 1.25, M2+B / M2+A = 1.6, M2+A / M1+A = 1.25.
// M3: max thrust 4 N; margin 4 / (W/4) = 1.36 (A) and 1.09 (B) < 1.5: rejected.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/airframe.hpp"
#include "sizing/catalog_sizing.hpp"
#include "sizing/motor_catalog.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::sizing;
using namespace momav::core;
using ::testing::HasSubstr;

namespace {

constexpr double kG = 9.80665;

MotorModel linear_motor(const std::string& name, double t_per_u, double amps_per_N) {
  std::vector<double> u, T, I;
  for (int k = 1; k <= 10; ++k) {
    u.push_back(0.1 * k);
    T.push_back(t_per_u * u.back());
    I.push_back(amps_per_N * T.back());
  }
  MotorModel m(name, 10.0, u, T, I);
  m.motor = name;
  m.propeller = "prop";
  return m;
}

Battery battery(const std::string& name, int cells, double mAh, double kg) {
  Battery b;
  b.name = name;
  b.cells_series = cells;
  b.cell_voltage_V = 5.0;
  b.capacity_mAh = mAh;
  b.usable_fraction = 0.8;
  b.mass_kg = kg;
  return b;
}

struct Fixture {
  Airframe af = load_airframe(test::geometry("momav"));
  HoverEnvelope env;
  std::vector<MotorModel> catalog{linear_motor("M1", 10, 0.5), linear_motor("M2", 10, 0.4), linear_motor("M3", 4, 0.3)};
  CatalogSizingInput in;
  Fixture() {
    EnvelopeOptions eo;
    eo.progress = false;
    eo.sphere_points = 500;
    env = hover_envelope(af, eo);
    in.mass_kg = 1.0;
    in.batteries = {battery("A", 2, 1000, 0.2), battery("B", 2, 2000, 0.5), battery("C", 4, 1000, 0.3)};
  }
};

const Candidate& find(const CatalogRanking& r, const std::string& motor, const std::string& bat) {
  for (const auto& c : r.candidates)
    if (c.motor == motor && c.battery == bat) return c;
  throw std::runtime_error("no candidate " + motor + "+" + bat);
}

}  // namespace

TEST(CatalogSizing, RankingOfAHandMadeCatalog) {
  Fixture f;
  const CatalogRanking r = rank_catalog(f.af, f.env, f.catalog, f.in);
  ASSERT_EQ(r.candidates.size(), 9u);  // 3 motors x 3 batteries
  const std::vector<std::pair<std::string, std::string>> order = {{"M2", "B"}, {"M1", "B"}, {"M2", "A"}, {"M1", "A"}};
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(r.candidates[k].motor, order[k].first) << k;
    EXPECT_EQ(r.candidates[k].battery, order[k].second) << k;
    EXPECT_TRUE(r.candidates[k].feasible) << r.candidates[k].reason;
  }
  ASSERT_TRUE(r.chosen);
  EXPECT_EQ(*r.chosen, 0u);
  for (std::size_t k = 4; k < 9; ++k) EXPECT_FALSE(r.candidates[k].feasible);
  const double t_M2B = *find(r, "M2", "B").flight_time_min, t_M1B = *find(r, "M1", "B").flight_time_min,
               t_M2A = *find(r, "M2", "A").flight_time_min, t_M1A = *find(r, "M1", "A").flight_time_min;
  EXPECT_NEAR(t_M2B / t_M1B, 1.25, 1e-9);
  EXPECT_NEAR(t_M2B / t_M2A, 1.6, 1e-9);
  EXPECT_NEAR(t_M2A / t_M1A, 1.25, 1e-9);

  // Worst hover thrust per motor m g / 4, throttle T/10, current 0.4 T, margin 10 N / (m g / 4).
  const Candidate& best = r.candidates[0];
  const double worst_B = 1.5 * kG / 4;
  EXPECT_NEAR(best.takeoff_mass_kg, 1.5, 1e-12);
  EXPECT_NEAR(best.voltage_V, 10.0, 1e-12);
  EXPECT_NEAR(best.hover_thrust_worst_N / worst_B, 1, 1e-4);
  EXPECT_NEAR(*best.hover_throttle_worst / (worst_B / 10), 1, 1e-4);
  EXPECT_NEAR(*best.current_A / (0.4 * worst_B), 1, 1e-4);
  EXPECT_NEAR(best.margin / (10 / worst_B), 1, 1e-4);
  EXPECT_LE(best.hover_thrust_mean_N, best.hover_thrust_worst_N);
  // Total current = hover power / voltage; power = 4 W/N x the thrust sum, at least 6 x the mean's share.
  EXPECT_NEAR(*best.current_total_A * 10.0, *best.hover_power_W, 1e-9);

  // Rejections with their reasons, by hand.
  const Candidate& m3a = find(r, "M3", "A");
  EXPECT_NEAR(m3a.margin / (4 / (1.2 * kG / 4)), 1, 1e-4);
  EXPECT_THAT(m3a.reason, HasSubstr("margin 1.359 < 1.5:"));
  EXPECT_THAT(find(r, "M3", "B").reason, HasSubstr("margin 1.087 < 1.5:"));
  for (const char* m : {"M1", "M2", "M3"}) EXPECT_THAT(find(r, m, "C").reason, HasSubstr("outside the measured"));
  // Rejected ones sorted by margin, largest first.
  for (std::size_t k = 5; k < 9; ++k) EXPECT_GE(r.candidates[k - 1].margin, r.candidates[k].margin);
}

TEST(CatalogSizing, WithoutBatteriesRankedByHoverPower) {
  Fixture f;
  f.in.batteries.clear();
  f.in.mass_kg = 1.0;
  const CatalogRanking r = rank_catalog(f.af, f.env, f.catalog, f.in);
  ASSERT_EQ(r.candidates.size(), 3u);
  // At 1 kg M3 has margin 4 / (m g / 4) = 1.63 >= 1.5: feasible, and with P = 3 T the least power.
  EXPECT_EQ(r.candidates[0].motor, "M3");
  EXPECT_EQ(r.candidates[1].motor, "M2");
  EXPECT_EQ(r.candidates[2].motor, "M1");
  for (const auto& c : r.candidates) EXPECT_TRUE(c.feasible) << c.reason;
  EXPECT_NEAR(*r.candidates[1].hover_power_W / *r.candidates[0].hover_power_W, 4.0 / 3.0, 1e-9);
  EXPECT_NEAR(*r.candidates[2].hover_power_W / *r.candidates[1].hover_power_W, 5.0 / 4.0, 1e-9);
  EXPECT_FALSE(r.candidates[0].flight_time_min);
}

TEST(CatalogSizing, SingleFailureRequirementRejectsWeakMotors) {
  Fixture f;
  f.in.batteries = {battery("A", 2, 1000, 0.2)};
  f.in.failure_thrust_per_weight = 0.5;  // a motor out needs half the weight per motor
  f.in.failure_case = "motor 1";
  const CatalogRanking r = rank_catalog(f.af, f.env, f.catalog, f.in);
  // 0.5 x 1.2 kg g = 5.88 N: M1, M2 (10 N) pass; M3 (4 N) fails, named by the failure.
  EXPECT_TRUE(find(r, "M1", "A").feasible);
  EXPECT_FALSE(find(r, "M3", "A").feasible);
  // The failure needs more than the margin (1.5 x 2.94 N = 4.41 N): it is the reason given.
  EXPECT_THAT(find(r, "M3", "A").reason, HasSubstr("with a motor out (motor 1) 5.88 N per motor needed"));
  EXPECT_NEAR(find(r, "M1", "A").required_max_thrust_N, 0.5 * 1.2 * kG, 1e-9);
  // A failure requirement below the margin's leaves the margin as the reason.
  f.in.failure_thrust_per_weight = 0.3;  // 3.53 N < 4.41 N
  const CatalogRanking r1 = rank_catalog(f.af, f.env, f.catalog, f.in);
  EXPECT_THAT(find(r1, "M3", "A").reason, HasSubstr("margin 1.359"));
}

TEST(CatalogSizing, CliJsonAndTableOnTheHandMadeCatalog) {
  const std::string dir = test::temp_dir("catalog_rank");
  Fixture f;
  for (const auto& m : f.catalog) std::ofstream(dir + "/" + m.name() + ".yaml") << motor_model_yaml(m);
  std::ofstream(dir + "/catalog.yaml") << "models: []\n";  // not a motor file: skipped
  const std::string a = dir + "/../bat_A_" + std::to_string(::getpid()) + ".yaml",
                    b = dir + "/../bat_B_" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(a) << "name: A\ncells_series: 2\ncell_voltage_V: 5\ncapacity_mAh: 1000\nmass_kg: 0.2\n";
  std::ofstream(b) << "name: B\ncells_series: 2\ncell_voltage_V: 5\ncapacity_mAh: 2000\nmass_kg: 0.5\n";
  const std::string png = dir + "/../rank_" + std::to_string(::getpid()) + ".png";
  const auto r = test::run_momav("size --geometry momav --mass 1.0 --catalog " + dir + " --battery " + a + " " + b +
                                 " --sphere 500 --json --plot " + png);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& c = j.at("candidates");
  ASSERT_EQ(c.size(), 6u);
  for (const auto& x : c)
    for (const char* key : {"motor", "propeller", "voltage_V", "feasible", "reason", "hover_throttle_worst", "margin",
                            "current_A", "flight_time_min"})
      EXPECT_TRUE(x.contains(key)) << key;
  EXPECT_EQ(c[0]["motor"], "M2");
  EXPECT_EQ(c[0]["propeller"], "prop");
  EXPECT_EQ(c[0]["battery"], "B");
  EXPECT_EQ(c[1]["motor"], "M1");
  EXPECT_NEAR(c[0]["flight_time_min"].get<double>() / c[1]["flight_time_min"].get<double>(), 1.25, 1e-9);
  EXPECT_FALSE(c[5]["feasible"].get<bool>());
  EXPECT_EQ(j["chosen"], 0);
  EXPECT_TRUE(std::filesystem::exists(png));
  std::filesystem::remove(png);
  // The table names the chosen one and the rejection reasons.
  const auto t = test::run_momav("size --geometry momav --mass 1.0 --catalog " + dir + " --battery " + a + " " + b +
                                 " --sphere 500");
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_THAT(t.out, HasSubstr("CHOSEN"));
  EXPECT_THAT(t.out, HasSubstr("REJECTED: margin 1.087"));
  // Nothing feasible: exit 3.
  const auto n = test::run_momav("size --geometry momav --mass 5.0 --catalog " + dir + " --battery " + a +
                                 " --sphere 200 --json");
  EXPECT_EQ(n.status, 3) << n.err;
  EXPECT_TRUE(nlohmann::json::parse(n.out)["chosen"].is_null());
  std::filesystem::remove(a);
  std::filesystem::remove(b);
}

TEST(CatalogSizing, CatalogFolderErrors) {
  const std::string dir = test::temp_dir("catalog_empty");
  const auto r = test::run_momav("size --geometry momav --mass 1 --catalog " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("no motor files"));
  const auto both = test::run_momav("size --geometry momav --mass 1 --catalog " + dir + " --motor tmotor_f100_8331");
  EXPECT_EQ(both.status, 2);
}
