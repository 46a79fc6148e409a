#include "simulation/fault_injection.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fmt/format.h>

#include "io/errors.hpp"
#include "plant/momav_plant.hpp"

namespace momav::simulation {
using namespace momav::core;

namespace {

constexpr const char* kExpected =
    "expected KIND@T_S, KIND one of motor-out:ARM, arm-jam:ARM, pose-nan[:position|:quaternion], "
    "pose-jump:DX,DY,DZ, pose-freeze:S, pose-loss:S, setpoint-step:DX,DY,DZ, radio-loss:S, radio-channel:CH=V:S, "
    "i2c-error:ADDR:N, signal:INT|TERM|HUP|PIPE";

bool parse_number(const std::string& s, double& x) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return *end == 0 && std::isfinite(x);
}

bool parse_integer(const std::string& s, long& x) {
  if (s.empty() || !std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  const bool hex = s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
  char* end = nullptr;
  errno = 0;
  x = std::strtol(s.c_str() + (hex ? 2 : 0), &end, hex ? 16 : 10);  // decimal, or hex after 0x
  return *end == 0 && errno == 0 && std::isxdigit(static_cast<unsigned char>(s[hex ? 2 : 0]));
}

struct SignalName {
  const char* name;
  int number;
};
constexpr SignalName kSignals[] = {{"INT", SIGINT}, {"TERM", SIGTERM}, {"HUP", SIGHUP}, {"PIPE", SIGPIPE}};

const char* signal_name(int sig) {
  for (const SignalName& s : kSignals)
    if (s.number == sig) return s.name;
  return "?";
}

}  // namespace

const char* to_string(InjectionKind k) {
  switch (k) {
    case InjectionKind::MotorOut: return "motor-out";
    case InjectionKind::ArmJam: return "arm-jam";
    case InjectionKind::PoseNan: return "pose-nan";
    case InjectionKind::PoseJump: return "pose-jump";
    case InjectionKind::PoseFreeze: return "pose-freeze";
    case InjectionKind::PoseLoss: return "pose-loss";
    case InjectionKind::SetpointStep: return "setpoint-step";
    case InjectionKind::RadioLoss: return "radio-loss";
    case InjectionKind::RadioChannel: return "radio-channel";
    case InjectionKind::I2cError: return "i2c-error";
    case InjectionKind::Signal: return "signal";
  }
  return "?";
}

bool is_pose_fault(InjectionKind k) {
  return k == InjectionKind::PoseNan || k == InjectionKind::PoseJump || k == InjectionKind::PoseFreeze ||
         k == InjectionKind::PoseLoss;
}
bool is_radio_fault(InjectionKind k) { return k == InjectionKind::RadioLoss || k == InjectionKind::RadioChannel; }

Injection parse_injection(const std::string& text, int arms, const std::string& option) {
  const auto bad = [&](const std::string& why) {
    return InputError("", option, fmt::format("'{}': {} ({})", text, why, kExpected));
  };
  const auto at = text.rfind('@');
  if (at == std::string::npos) throw bad("no @T_S");
  const std::string spec = text.substr(0, at), time = text.substr(at + 1);
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon), arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const bool has_arg = colon != std::string::npos;
  Injection f;
  if (!parse_number(time, f.at_s) || f.at_s < 0) throw bad("the time T_S must be a number of seconds >= 0");
  const auto need_arg = [&](const char* what) {
    if (!has_arg || arg.empty()) throw bad(fmt::format("{} needs :{}", kind, what));
  };
  const auto duration = [&](const std::string& s) {
    double d;
    if (!parse_number(s, d) || d <= 0 || d > 1e6) throw bad(fmt::format("the duration S must be seconds in (0, 1e6], got '{}'", s));
    return d;
  };
  const auto vector3 = [&](const std::string& s) {
    Eigen::Vector3d v;
    std::size_t from = 0;
    for (int k = 0; k < 3; ++k) {
      const auto comma = s.find(',', from);
      const std::string cell = s.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
      if ((k < 2) == (comma == std::string::npos) || !parse_number(cell, v[k]) || std::abs(v[k]) > 1000)
        throw bad(fmt::format("{} needs DX,DY,DZ: three numbers of metres within +-1000", kind));
      from = comma + 1;
    }
    return v;
  };
  if (kind == "motor-out" || kind == "arm-jam") {
    f.kind = kind == "motor-out" ? InjectionKind::MotorOut : InjectionKind::ArmJam;
    need_arg("ARM");
    long a;
    if (!parse_integer(arg, a) || a < 0 || a >= arms) throw bad(fmt::format("ARM must be 0..{}", arms - 1));
    f.arm = int(a);
  } else if (kind == "pose-nan") {
    f.kind = InjectionKind::PoseNan;
    if (has_arg && arg != "position" && arg != "quaternion") throw bad("pose-nan takes :position or :quaternion");
    f.nan_quaternion = arg == "quaternion";
  } else if (kind == "pose-jump" || kind == "setpoint-step") {
    f.kind = kind == "pose-jump" ? InjectionKind::PoseJump : InjectionKind::SetpointStep;
    need_arg("DX,DY,DZ");
    f.offset_m = vector3(arg);
  } else if (kind == "pose-freeze" || kind == "pose-loss" || kind == "radio-loss") {
    f.kind = kind == "pose-freeze" ? InjectionKind::PoseFreeze
             : kind == "pose-loss" ? InjectionKind::PoseLoss
                                   : InjectionKind::RadioLoss;
    need_arg("S");
    f.duration_s = duration(arg);
  } else if (kind == "radio-channel") {
    f.kind = InjectionKind::RadioChannel;
    need_arg("CH=V:S");
    const auto eq = arg.find('='), c2 = arg.find(':');
    if (eq == std::string::npos || c2 == std::string::npos || c2 < eq) throw bad("radio-channel needs :CH=V:S");
    long ch;
    if (!parse_integer(arg.substr(0, eq), ch) || ch < 0 || ch > 15) throw bad("the channel CH must be 0..15");
    f.channel = int(ch);
    if (!parse_number(arg.substr(eq + 1, c2 - eq - 1), f.value) || f.value < 0 || f.value > 1)
      throw bad("the value V must be in [0, 1] (normalised)");
    f.duration_s = duration(arg.substr(c2 + 1));
  } else if (kind == "i2c-error") {
    f.kind = InjectionKind::I2cError;
    need_arg("ADDR:N");
    const auto c2 = arg.find(':');
    long addr, n;
    if (c2 == std::string::npos || !parse_integer(arg.substr(0, c2), addr) || addr < 0 || addr > 127)
      throw bad("i2c-error needs :ADDR:N with ADDR a 7-bit address (0..127, e.g. 0x09)");
    if (!parse_integer(arg.substr(c2 + 1), n) || n < 1 || n > 1000000000)
      throw bad("the transfer count N must be an integer >= 1");
    f.address = int(addr);
    f.count = int(n);
  } else if (kind == "signal") {
    f.kind = InjectionKind::Signal;
    need_arg("NAME");
    std::string name;
    for (char ch : arg) name += char(std::toupper(static_cast<unsigned char>(ch)));
    if (name.rfind("SIG", 0) == 0) name = name.substr(3);
    for (const SignalName& s : kSignals)
      if (name == s.name) f.signal = s.number;
    if (f.signal == 0) throw bad("the signal must be INT, TERM, HUP or PIPE");
  } else {
    throw bad(fmt::format("unknown kind '{}'", kind));
  }
  return f;
}

std::string format_injection(const Injection& f) {
  const auto v = [](const Eigen::Vector3d& d) { return fmt::format("{},{},{}", d.x(), d.y(), d.z()); };
  std::string spec = to_string(f.kind);
  switch (f.kind) {
    case InjectionKind::MotorOut:
    case InjectionKind::ArmJam: spec += fmt::format(":{}", f.arm); break;
    case InjectionKind::PoseNan: spec += f.nan_quaternion ? ":quaternion" : ":position"; break;
    case InjectionKind::PoseJump:
    case InjectionKind::SetpointStep: spec += ":" + v(f.offset_m); break;
    case InjectionKind::PoseFreeze:
    case InjectionKind::PoseLoss:
    case InjectionKind::RadioLoss: spec += fmt::format(":{}", f.duration_s); break;
    case InjectionKind::RadioChannel: spec += fmt::format(":{}={}:{}", f.channel, f.value, f.duration_s); break;
    case InjectionKind::I2cError: spec += fmt::format(":0x{:02x}:{}", f.address, f.count); break;
    case InjectionKind::Signal: spec += fmt::format(":{}", signal_name(f.signal)); break;
  }
  return fmt::format("{}@{}", spec, f.at_s);
}

InjectedFailure parse_injected_failure(const std::string& text, int arms, const std::string& option) {
  const Injection i = parse_injection(text, arms, option);
  if (i.kind != InjectionKind::MotorOut && i.kind != InjectionKind::ArmJam)
    throw InputError("", option, fmt::format("'{}': expected motor-out:ARM@T_S or arm-jam:ARM@T_S", text));
  InjectedFailure f;
  f.kind = i.kind == InjectionKind::MotorOut ? FailureKind::MotorOut : FailureKind::ArmJam;
  f.arm = i.arm;
  f.at_s = i.at_s;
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
