#include "cli/option_flags.hpp"

#include <map>

namespace momav::cli {

std::string flag_of_option_field(const std::string& field) {
  static const std::map<std::string, std::string> flags = {
      {"DesignOptions.family", "--family"},
      {"DesignOptions.evaluations", "--evaluations"},
      {"DesignOptions.arm_length_m", "--arm-length"},
      {"DesignOptions.constraints.min_arm_angle_deg", "--min-arm-angle"},
      {"DesignOptions.constraints.prop_radius_m", "--prop-radius"},
      {"DesignOptions.start", "--start"},
      {"WorstCaseOptions.direct_evaluations", "--direct-evaluations"},
      {"AllocatorSweepOptions.rate_hz", "--rate"},
      {"CatalogSizingInput.mass_kg", "--mass"},
      {"EfficiencyOptions.mass_kg", "--mass"},
      {"FamilyOptions.independent_axes", "--independent-axes"},
      {"FamilyOptions.symmetry", "--symmetry"},
      {"FamilySpec.arms", "--arms"},
      {"FamilySpec.parameters", "--param"},
      {"FaultOptions.failures", "--failures"},
      {"FaultOptions.jam_angle_steps", "--jam-angle-steps"},
      {"FaultOptions.mass_kg", "--mass"},
      {"FaultOptions.max_thrust_N", "--max-thrust"},
      {"FaultOptions.polygon_sides", "--polygon-sides"},
      {"FeasibilityOptions.mass_kg", "--mass"},
      {"FeasibilityOptions.max_thrust_N", "--max-thrust"},
      {"FeasibilityOptions.polygon_sides", "--polygon-sides"},
      {"FeasibilityOptions.solver", "--solver"},
      {"FirmwareRigOptions.firmware_dir", "--firmware"},
      {"MonitorServerOptions.port", "--http"},
      {"grid", "--grid"},
      {"ParameterRange", "--param"},
      {"Ranks.require_mpi", "--mpi"},
      {"RenderOptions.arm_angles_rad", "--arm-angles"},
      {"RenderOptions.width/height", "--size"},
      {"ReplayPlayer.frames", "--replay"},
      {"ReplayPlayer.speed", "--speed"},
      {"SimFlightOptions.injections", "--inject"},
      {"SizingInput.margin", "--margin"},
      {"SizingInput.slipring_efficiency", "--slipring-efficiency"},
      {"SlipRingPlacement", "--slipring"},
      {"TelemetryReceiver.address", "--listen"},
      {"ValidateOptions.dt_s", "--dt"},
      {"VendorLogOptions.esc_min_us/esc_max_us", "--esc-min-us/--esc-max-us"},
      {"WorldOptions.absent/stalls", "--absent/--stall"},
      {"WorldOptions.duration_s", "--duration"},
      {"WorldOptions.firmware_dir", "--firmware"},
      {"WorldOptions.i2c_path", "--i2c"},
      {"WorldOptions.remote_script", "--remote-script"},
      {"WorldOptions.speed", "--speed"},
      {"catalog", "--catalog"},
      {"composite maps", "--composite"},
      {"motor catalog", "--catalog"},
  };
  const auto it = flags.find(field);
  return it == flags.end() ? std::string() : it->second;
}

std::string cli_message(const InputError& e) {
  const std::string message = e.what();
  if (e.field().empty()) return message;
  const std::string flag = flag_of_option_field(e.field());
  // what() is "[<file>: ]<field>: <problem>"
  const std::string prefix = (e.file().empty() ? std::string() : e.file() + ": ") + e.field() + ": ";
  if (flag.empty() || message.rfind(prefix, 0) != 0) return message;
  return (e.file().empty() ? std::string() : e.file() + ": ") + flag + ": " + message.substr(prefix.size());
}

}  // namespace momav::cli
