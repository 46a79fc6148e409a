#pragma once
// Transmitter scripts for tests (the format of `momav fly --remote-script`:
// t_s,ch0..ch15,link), and the orientation-sweep script docs/sitl.md measures.
#include <string>
#include <vector>

namespace momav::test {

// One row: time, z stick (ch0), arm switch (ch9), trajectory select (ch10), run switch (ch11);
// the other channels centred, the link up.
struct RemoteRow {
  double t, z, arm, select, run;
};

inline std::string remote_script_csv(const std::vector<RemoteRow>& rows) {
  std::string s = "t_s";
  for (int k = 0; k < 16; ++k) s += ",ch" + std::to_string(k);
  s += ",link\n";
  for (const RemoteRow& r : rows) {
    s += std::to_string(r.t);
    for (int k = 0; k < 16; ++k)
      s += "," + std::to_string(k == 0 ? r.z : k == 9 ? r.arm : k == 10 ? r.select : k == 11 ? r.run : 0.5);
    s += ",1\n";
  }
  return s;
}

// Arm at 1 s, z stick up at 3 s, the orientation sweep from 6 s, stick down at 56 s, disarm at 62 s.
inline std::string orientation_sweep_script_csv() {
  return remote_script_csv({{0, 0, 0, 0.5, 0}, {1, 0, 1, 0.5, 0}, {3, 1.0, 1, 0.5, 0}, {6, 1.0, 1, 0.5, 1},
                            {56, 0.0, 1, 0.5, 0}, {62, 0.0, 0, 0.5, 0}, {63, 0.0, 0, 0.5, 0}});
}

}  // namespace momav::test
