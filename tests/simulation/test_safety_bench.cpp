// The safety campaign (simulation/safety_bench.hpp): plans are seeded and
// cover every kind, their commands spell exactly the faults flown, the radio
// script survives its CSV, a small campaign counts every flight once per kind
// and agrees with the plant's truth, and the shared work queue stops on an
// interruption with the finished jobs only.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <sstream>

#include "io/interrupt.hpp"
#include "simulation/flight_queue.hpp"
#include "simulation/safety_bench.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;
namespace {

SafetySettings settings() {
  SafetySettings s;
  s.airframe = test::geometry("momav");
  s.script_dir = test::temp_dir("safety_scripts");
  return s;
}

// The --inject values of a command line.
std::vector<std::string> injects(const std::string& command) {
  std::vector<std::string> out;
  std::istringstream in(command);
  std::string w, prev;
  while (in >> w) {
    if (prev == "--inject") out.push_back(w);
    prev = w;
  }
  return out;
}

TEST(SafetyBench, PlansAreSeededCoverEveryKindAndTheirCommandsSpellTheFaults) {
  const SafetySettings s = settings();
  std::set<InjectionKind> kinds;
  int pairs = 0;
  for (int k = 0; k < 44; ++k) {
    const SafetyFlightPlan p = plan_safety_flight(s, 5, k);
    const SafetyFlightPlan again = plan_safety_flight(s, 5, k);
    EXPECT_EQ(p.command, again.command);
    EXPECT_NE(p.command, plan_safety_flight(s, 6, k).command);
    ASSERT_FALSE(p.faults.empty());
    EXPECT_EQ(p.faults[0].kind, kAllInjectionKinds[std::size_t(k) % kInjectionKinds]);
    pairs += p.faults.size() == 2;
    const auto texts = injects(p.command);
    ASSERT_EQ(texts.size(), p.faults.size()) << p.command;
    for (std::size_t j = 0; j < texts.size(); ++j) {
      kinds.insert(p.faults[j].kind);
      const Injection back = parse_injection(texts[j], 6);
      EXPECT_EQ(back.kind, p.faults[j].kind) << texts[j];
      EXPECT_EQ(back.at_s, p.faults[j].at_s) << texts[j];  // exactly: the command flies the same flight
      EXPECT_EQ(back.duration_s, p.faults[j].duration_s) << texts[j];
      EXPECT_EQ(back.offset_m, p.faults[j].offset_m) << texts[j];
      EXPECT_EQ(back.value, p.faults[j].value) << texts[j];
      EXPECT_EQ(texts[j].find("00000"), std::string::npos) << texts[j];  // numbers as typed, 3 decimals
    }
    EXPECT_EQ(p.radio, p.command.find("--remote-script") != std::string::npos) << p.command;
    EXPECT_NE(p.command.find(" --seed " + std::to_string(p.seed)), std::string::npos) << p.command;
    // The arm switch read as down long enough in the air is the operator's kill switch: no safe outcome.
    for (const Injection& f : p.faults)
      if (f.kind == InjectionKind::RadioChannel && f.channel == 9 && f.value > 0.5 && p.faults.size() == 1) {
        EXPECT_FALSE(p.unavoidable) << p.command;
      }
  }
  EXPECT_EQ(kinds.size(), std::size_t(kInjectionKinds));
  EXPECT_GT(pairs, 5);
  EXPECT_LT(pairs, 30);
}

TEST(SafetyBench, RadioScriptSurvivesItsCsv) {
  for (const std::string tr : {"orientation-sweep", "position-sweep", "roll-revolutions"}) {
    const RemoteScript s = safety_radio_script(tr);
    const RemoteScript back = parse_remote_script(format_remote_script(s), "x.csv");
    ASSERT_EQ(back.rows.size(), s.rows.size());
    for (std::size_t k = 0; k < s.rows.size(); ++k) {
      EXPECT_EQ(back.rows[k].t_s, s.rows[k].t_s);
      EXPECT_EQ(back.rows[k].ch, s.rows[k].ch);
      EXPECT_EQ(back.rows[k].link, s.rows[k].link);
    }
    // Switch down at the start (the operator logic needs to see it down first), then up at 1 s.
    EXPECT_LT(s.rows[0].ch[9], 0.5);
    EXPECT_GT(s.rows[1].ch[9], 0.5);
  }
}

TEST(SafetyBench, SmallCampaignCountsEachFlightOncePerKindAndAgreesWithTheTruth) {
  SafetySettings s = settings();
  s.trajectories = {"position-sweep"};
  const SafetyBenchResult r = run_safety_bench(s, 12, 3, 2);
  ASSERT_FALSE(r.interrupted);
  ASSERT_EQ(r.flights.size(), 12u);
  int kind_flights = 0, fault_kinds = 0;
  for (const SafetyFlightResult& f : r.flights) {
    std::set<InjectionKind> k;
    for (const Injection& i : f.plan.faults) k.insert(i.kind);
    fault_kinds += int(k.size());
    EXPECT_FALSE(f.throttle_out_of_range) << f.plan.command;
    EXPECT_FALSE(f.last_throttle_nonzero) << f.plan.command;
    // The truth and the report: a truth crash is reported as a crash.
    if (f.truth_crashed) {
      EXPECT_EQ(f.outcome, "crashed") << f.plan.command;
    }
    EXPECT_EQ(f.misreported, (f.truth_crashed && f.outcome != "crashed") ||
                                 (f.truth_lost_control && f.outcome != "crashed" && f.outcome != "lost_control"));
    // A drone cut at a height h falls: its impact is at least that of a free fall from h minus the legs.
    if (f.motors_stopped_height_m > 0.3) {
      EXPECT_GT(f.impact_speed_m_s, 0.9 * std::sqrt(2 * 9.81 * (f.motors_stopped_height_m - 0.05))) << f.plan.command;
    }
  }
  for (std::size_t kk = 0; kk < r.kinds.size(); ++kk) {
    const SafetyKindSummary& k = r.kinds[kk];
    kind_flights += k.flights;
    int n = 0;
    for (const auto& [o, c] : k.outcomes) n += c;
    EXPECT_EQ(n, k.flights);
    if (k.flights == 0) continue;
    ASSERT_GE(k.worst, 0);
    // No flight with a fault of this kind is worse than its worst.
    for (const SafetyFlightResult& f : r.flights) {
      bool has = false;
      for (const Injection& i : f.plan.faults) has = has || std::size_t(i.kind) == kk;
      if (has) {
        EXPECT_FALSE(worse_than(f, r.flights[std::size_t(k.worst)])) << f.plan.command;
      }
      if (has && f.plan.faults.size() == 1) {
        ASSERT_GE(k.worst_alone, 0);
        EXPECT_EQ(r.flights[std::size_t(k.worst_alone)].plan.faults.size(), 1u);
        EXPECT_FALSE(worse_than(f, r.flights[std::size_t(k.worst_alone)])) << f.plan.command;
      }
    }
  }
  EXPECT_EQ(kind_flights, fault_kinds);
  EXPECT_GE(r.kinds[std::size_t(InjectionKind::MotorOut)].flights, 1);
}

TEST(SafetyBench, WorkQueueStopsOnAnInterruptionWithTheFinishedJobsOnly) {
  io::set_interrupted(false);
  std::atomic<int> ran{0};
  const FlightQueueResult q = run_flight_queue(100, 2, "test queue", [&](std::size_t j) {
    ++ran;
    if (j == 10) io::set_interrupted(true);  // as a Ctrl-C while job 10 runs
  });
  const bool was = io::interrupted();
  io::set_interrupted(false);
  EXPECT_TRUE(was);
  EXPECT_TRUE(q.interrupted);
  EXPECT_LT(q.finished, 100u);
  EXPECT_EQ(q.done[10], 0);  // running when it came: not counted
  std::size_t done = 0;
  for (char d : q.done) done += d;
  EXPECT_EQ(done, q.finished);
  EXPECT_LE(q.finished, std::size_t(ran.load()));
}

}  // namespace
}  // namespace momav
