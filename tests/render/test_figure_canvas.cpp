// Figure files: PNG/SVG/PDF signatures, nothing left behind without commit().
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/errors.hpp"
#include "render/figure_canvas.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::render;

namespace {
std::string head(const std::string& path, std::size_t n) {
  std::ifstream f(path, std::ios::binary);
  std::string s(n, '\0');
  f.read(&s[0], std::streamsize(n));
  return s;
}
void draw_something(FigureCanvas& c) {
  cairo_rectangle(c.cr(), 10, 10, 50, 20);
  cairo_set_source_rgb(c.cr(), 1, 0, 0);
  cairo_fill(c.cr());
  cairo_set_source_rgb(c.cr(), 0, 0, 0);
  set_font(c.cr(), 12);
  draw_text(c.cr(), "X\u2081 \u03c0", 20, 50);
}
}  // namespace

TEST(FigureCanvas, WritesEachFormat) {
  const std::string dir = test::temp_dir("canvas");
  for (const char* f : {"png", "svg", "pdf"}) {
    const FigureFormat fmt = parse_figure_format(f);
    const std::string path = dir + "/fig" + extension(fmt);
    FigureCanvas c(path, fmt, 120, 80);
    draw_something(c);
    c.commit();
    ASSERT_TRUE(std::filesystem::exists(path)) << f;
  }
  EXPECT_EQ(head(dir + "/fig.png", 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_NE(head(dir + "/fig.svg", 200).find("<svg"), std::string::npos);
  EXPECT_EQ(head(dir + "/fig.pdf", 5), "%PDF-");
  EXPECT_THROW(parse_figure_format("jpg"), InputError);
}

TEST(FigureCanvas, NoFileWithoutCommit) {
  const std::string dir = test::temp_dir("canvas_nocommit");
  for (auto fmt : {FigureFormat::Png, FigureFormat::Svg, FigureFormat::Pdf}) {
    FigureCanvas c(dir + "/fig" + extension(fmt), fmt, 50, 50);
    draw_something(c);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(FigureCanvas, TextIsDrawnWithAFont) {
  FigureCanvas c("", FigureFormat::Png, 120, 80);
  cairo_set_source_rgb(c.cr(), 0, 0, 0);
  set_font(c.cr(), 20);
  EXPECT_GT(text_width(c.cr(), "X1 roll"), 40);
  draw_text(c.cr(), "X1 roll", 5, 40);
  const RgbaImage img = c.image();
  int dark = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) dark += img.at(x, y)[0] < 128;
  EXPECT_GT(dark, 50);
}
