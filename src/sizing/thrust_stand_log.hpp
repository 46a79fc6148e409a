#pragma once
// Thrust-stand logs (the format of ../shared/reference/thrust-stand/README.md):
// comma-separated, one header line naming the columns, ~100 samples per second.
// Needed columns: com_ts (s), esc_setp (throttle 0-1), esc_volt (V),
// esc_curr (ESC input current, A), esc_rpm, bota_fy, bota_fz (N); others are
// ignored. Columns are found by name, so their order does not matter.
#include <string>
#include <vector>

namespace momav::sizing {

struct ThrustStandLog {
  std::string file;
  std::vector<double> time_s, throttle, voltage_V, current_A, rpm, fy_N, fz_N;
  std::size_t dropped_lines = 0;  // lines with NaN/inf/empty values that were skipped
  std::size_t first_dropped_line = 0;
  std::size_t size() const { return time_s.size(); }
};

// Reads and checks a log. Throws InputError (file, column, problem) on a
// missing column, a line with the wrong number of fields or text that is not a
// number, time going backwards, or too few usable lines. Lines with NaN/inf
// or empty values are dropped and counted (an error when over 10 % of lines).
ThrustStandLog read_thrust_stand_log(const std::string& path);
// The same from text (tests); `origin` names it in messages.
ThrustStandLog parse_thrust_stand_log(const std::string& text, const std::string& origin);

}  // namespace momav::sizing
