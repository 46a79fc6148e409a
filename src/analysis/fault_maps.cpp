// Per-case maps and CSVs of a fault analysis (analysis/fault_maps.hpp).
#include "analysis/fault_maps.hpp"

#include <fmt/format.h>

#include "io/atomic_file.hpp"

namespace momav::analysis {
using namespace momav::core;

std::string fault_case_slug(const FaultCase& c) {
  if (c.failed.empty()) return "intact";
  if (c.kind == FailureKind::ArmJam) return fmt::format("arm_{}_jam", c.failed[0]);
  std::string s = c.failed.size() == 1 ? "motor" : "motors";
  for (int a : c.failed) s += "_" + std::to_string(a);
  return s;
}

OrientationMap fault_case_map(const FaultReport& r, const FaultCase& c) {
  OrientationMap m;
  m.name = r.name + ": " + c.label();
  m.metric_names = {"X1", "X2"};
  m.metrics["X1"] = c.X1;
  m.metrics["X2"] = c.X2;
  const std::size_t n = r.grid.points.size();
  m.samples.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Orientation& o = r.grid.points[k];
    MapSample s{o.roll_deg, o.pitch_deg, o.yaw_deg, o.up_body, PointStatus::Feasible};
    const HoverStatus st = k < c.status.size() ? c.status[k] : HoverStatus::SolverFailed;
    s.status = st == HoverStatus::Optimal      ? PointStatus::Feasible
               : st == HoverStatus::Infeasible ? PointStatus::Infeasible
                                               : PointStatus::Failed;
    m.samples.push_back(s);
  }
  // Regular roll x pitch grids are drawn as a raster (as a CSV read back would be).
  detect_orientation_grid(m);
  return m;
}

void write_fault_case_csv(const FaultReport& r, const FaultCase& c, const std::string& path) {
  io::AtomicFile f(path);
  std::ostream& os = f.stream();
  os << "roll_deg,pitch_deg,yaw_deg,up_x,up_y,up_z,status,X1,X2\n";
  std::string line;
  for (std::size_t k = 0; k < r.grid.points.size(); ++k) {
    const Orientation& o = r.grid.points[k];
    const HoverStatus st = k < c.status.size() ? c.status[k] : HoverStatus::SolverFailed;
    line = fmt::format("{:.6g},{:.6g},{:.6g},{:.9f},{:.9f},{:.9f},{}", o.roll_deg, o.pitch_deg, o.yaw_deg,
                       o.up_body.x(), o.up_body.y(), o.up_body.z(), to_string(st));
    if (st == HoverStatus::Optimal) line += fmt::format(",{:.9f},{:.9f}\n", c.X1[k], c.X2[k]);
    else line += ",,\n";
    os << line;
  }
  f.commit();
}

}  // namespace momav::analysis
