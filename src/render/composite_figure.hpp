#pragma once
// The paper's composite efficiency figures (Figs. 2 and 3): one column per
// configuration (letter and name on top), a rendered icon of the airframe,
// then one heat-map row per metric (X1, X2) with a shared color bar per row.
#include <optional>
#include <string>
#include <vector>

#include "render/figure_canvas.hpp"
#include "render/heatmap_plot.hpp"

namespace momav::render {

struct CompositeColumn {
  const analysis::OrientationMap* map = nullptr;
  std::string label;               // e.g. "oct_rot"
  std::optional<RgbaImage> icon;   // none: the icon cell stays empty
};

struct CompositeLayout {
  int panel = 300, gap = 34, left = 86, top = 78, bar_area = 120;
  int icon_gap = 22, row_gap = 58;
  int width = 0, height = 0;
  // Top-left corner of the heat map of column c, metric row r (and of the icon, r = -1).
  int panel_x(int c) const { return left + c * (panel + gap); }
  int panel_y(int r) const { return r < 0 ? top : top + panel + icon_gap + r * (panel + row_gap); }
};
CompositeLayout composite_layout(int columns, int rows, bool icons);
// Column letters "A".."Z", "AA", "AB", ...: unique for every index.
std::string panel_letter(int index);

// Draws on a canvas of composite_layout(...).width x height.
void draw_composite(FigureCanvas& canvas, const std::vector<CompositeColumn>& columns,
                    const std::vector<std::string>& metrics, const std::vector<ColorScale>& scales,
                    const std::string& title);

}  // namespace momav::render
