#pragma once
// A cairo drawing target that becomes a PNG, SVG or PDF file atomically:
// draw on cr(), then commit(); without commit() no file is left behind.
// Units are pixels for PNG and points for SVG/PDF (same numbers).
#include <cairo.h>
#include <memory>
#include <string>

#include "render/image.hpp"

namespace momav::io {
class AtomicFile;
}

namespace momav::render {

enum class FigureFormat { Png, Svg, Pdf };

// "png" | "svg" | "pdf"; throws InputError naming `option` otherwise.
FigureFormat parse_figure_format(const std::string& s, const std::string& option = "--format");
const char* extension(FigureFormat f);  // ".png", ...

class FigureCanvas {
 public:
  // path "" = in memory only (PNG format; image() gives the pixels).
  FigureCanvas(const std::string& path, FigureFormat format, int width, int height);
  ~FigureCanvas();
  FigureCanvas(const FigureCanvas&) = delete;
  FigureCanvas& operator=(const FigureCanvas&) = delete;

  cairo_t* cr() { return cr_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Pixels (PNG canvases only).
  RgbaImage image();
  void commit();

 private:
  std::string path_;
  FigureFormat format_;
  int width_, height_;
  std::unique_ptr<io::AtomicFile> file_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

// Text helpers (DejaVu Sans through cairo's toy font API).
enum class Align { Left, Center, Right };
void set_font(cairo_t* cr, double size, bool bold = false);
// Draws text with its anchor at (x, y): horizontal per `h`, vertically centred on y.
void draw_text(cairo_t* cr, const std::string& text, double x, double y, Align h = Align::Left);
// Same, rotated 90 degrees counter-clockwise (vertical axis labels).
void draw_text_vertical(cairo_t* cr, const std::string& text, double x, double y);
double text_width(cairo_t* cr, const std::string& text);
void set_color(cairo_t* cr, const Rgb& c, double alpha = 1.0);

}  // namespace momav::render
