#pragma once
// The figure of `momav faults --out DIR`: the cases of a fault analysis
// (intact, each failure) as a grid, at most kFaultFigureColumns cases per
// row of cases. Each case is a column headed by a unique letter (A..Z, AA..)
// and its label, with two maps over roll and pitch in degrees: feasibility
// (feasible / infeasible / solver failed) under lines stating the feasible
// share and, when the analysis has them, the force and torque margins and the
// largest thrust needed (so an all-feasible map still says something), and
// X2 (the paper's fixed X2 scale, one color bar per row of cases).
#include <string>

#include "analysis/fault_analysis.hpp"
#include "render/figure_canvas.hpp"

namespace momav::render {

inline constexpr int kFaultFigureColumns = 6;

// Rows of each case: "" (status) and "X2".
inline const std::vector<std::string>& fault_figure_metrics() {
  static const std::vector<std::string> m{"", "X2"};
  return m;
}

struct FaultFigureLayout {
  int cases = 0, columns = 0, case_rows = 0;
  int panel = 230, gap = 30, left = 92, top = 44, heading = 74, map_gap = 46, block_gap = 64, bar_area = 110;
  int width = 0, height = 0;
  int block_height() const { return heading + 2 * panel + map_gap; }
  // Top-left corner of case k's map (row 0 status, 1 X2) and its heading baseline.
  int panel_x(int k) const { return left + (k % columns) * (panel + gap); }
  int panel_y(int k, int row) const { return top + (k / columns) * (block_height() + block_gap) + heading + row * (panel + map_gap); }
  int heading_y(int k) const { return top + (k / columns) * (block_height() + block_gap) + 10; }
  // Baseline of summary line j of case k (under the heading, above the status map).
  int summary_y(int k, int j) const { return heading_y(k) + 19 + 13 * j; }
};
FaultFigureLayout fault_figure_layout(int cases);
inline FaultFigureLayout fault_figure_layout(const analysis::FaultReport& r) { return fault_figure_layout(int(r.cases.size())); }
// The summary lines above a case's feasibility map ("100% feasible", "force margin 2.1 N", ...).
std::vector<std::string> fault_case_summary(const analysis::FaultReport& r, const analysis::FaultCase& c);
// Title: "<airframe>: hover with failed actuators (<limits>, <mass>)".
std::string fault_figure_title(const analysis::FaultReport& r);
// Writes the figure atomically to `path`.
void write_fault_figure(const analysis::FaultReport& r, const std::string& path, FigureFormat format);

}  // namespace momav::render
