#include "simulation/fault_injection.hpp"

#include <cmath>
#include <cstdlib>
#include <fmt/format.h>

#include "io/errors.hpp"
#include "plant/momav_plant.hpp"

namespace momav::simulation {
using namespace momav::core;

InjectedFailure parse_injected_failure(const std::string& text, int arms, const std::string& option) {
  const auto bad = [&](const std::string& why) {
    return InputError("", option, fmt::format("'{}': {} (expected motor-out:ARM@T_S or arm-jam:ARM@T_S)", text, why));
  };
  const auto colon = text.find(':'), at = text.find('@');
  if (colon == std::string::npos || at == std::string::npos || at < colon) throw bad("malformed");
  const std::string kind = text.substr(0, colon), arm = text.substr(colon + 1, at - colon - 1),
                    time = text.substr(at + 1);
  InjectedFailure f;
  if (kind == "motor-out") f.kind = FailureKind::MotorOut;
  else if (kind == "arm-jam") f.kind = FailureKind::ArmJam;
  else throw bad("unknown failure kind '" + kind + "'");
  char* end = nullptr;
  const long a = std::strtol(arm.c_str(), &end, 10);
  if (arm.empty() || *end || a < 0 || a >= arms) throw bad(fmt::format("arm must be 0..{}", arms - 1));
  f.arm = int(a);
  const double t = std::strtod(time.c_str(), &end);
  if (time.empty() || *end || !std::isfinite(t) || t < 0) throw bad("time must be a number of seconds >= 0");
  f.at_s = t;
  return f;
}

int apply_due_failures(std::vector<InjectedFailure>& failures, double t, plant::MomavPlant& plant) {
  int n = 0;
  for (InjectedFailure& f : failures) {
    if (f.applied || t + 1e-12 < f.at_s) continue;
    if (f.kind == FailureKind::MotorOut) plant.fail_motor(f.arm);
    else plant.jam_arm(f.arm);
    f.applied = true;
    ++n;
  }
  return n;
}

}  // namespace momav::simulation
