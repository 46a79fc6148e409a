#pragma once
// A simulated transmitter: `momav fly --sim --remote-script FILE`, a CSV with
// the header `t_s,ch0,ch1,...,ch15,link`: channel values in [0, 1] (as after
// normalisation), `link` 1 while frames arrive and 0 while they stop; each
// row's values hold until the next row (rows in increasing t_s). While the
// link is up, ScriptedRadio delivers one frame every frame_period_s (SBUS
// sends a frame every 14 ms in its normal mode).
#include <array>
#include <string>
#include <vector>

#include "flight/operator/remote_input.hpp"

namespace momav::flight {

struct RemoteScriptRow {
  double t_s = 0;
  std::array<double, 16> ch{};
  bool link = true;
};

struct RemoteScript {
  std::string source_file;
  std::vector<RemoteScriptRow> rows;
  double end_s() const { return rows.empty() ? 0.0 : rows.back().t_s; }
};

// Parses the CSV text; `filename` names it in errors. Throws InputError
// (naming the file, the line and the column) on any problem.
RemoteScript parse_remote_script(const std::string& text, const std::string& filename);
RemoteScript load_remote_script(const std::string& path);

class ScriptedRadio final : public RadioSource {
 public:
  explicit ScriptedRadio(const RemoteScript& s, double frame_period_s = 0.014) : s_(s), period_(frame_period_s) {}
  void poll(double now_s, RemoteInput& in) override;
  const char* name() const override { return "script"; }

 private:
  const RemoteScript& s_;
  double period_;
  std::size_t row_ = 0;
  double next_frame_t_ = -1e9;
};

}  // namespace momav::flight
