#include "render/figure_canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"

namespace momav::render {
namespace {

cairo_status_t write_to_ostream(void* closure, const unsigned char* data, unsigned int length) {
  auto* os = static_cast<std::ostream*>(closure);
  os->write(reinterpret_cast<const char*>(data), length);
  return os->good() ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

FigureFormat parse_figure_format(const std::string& s, const std::string& option) {
  if (s == "png") return FigureFormat::Png;
  if (s == "svg") return FigureFormat::Svg;
  if (s == "pdf") return FigureFormat::Pdf;
  throw InputError("", option, "expected png, svg or pdf, got '" + s + "'");
}

const char* extension(FigureFormat f) {
  switch (f) {
    case FigureFormat::Png: return ".png";
    case FigureFormat::Svg: return ".svg";
    case FigureFormat::Pdf: return ".pdf";
  }
  return ".png";
}

FigureCanvas::FigureCanvas(const std::string& path, FigureFormat format, int width, int height)
    : path_(path), format_(path.empty() ? FigureFormat::Png : format), width_(width), height_(height) {
  if (!path_.empty()) file_ = std::make_unique<io::AtomicFile>(path_);
  switch (format_) {
    case FigureFormat::Png: surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height); break;
    case FigureFormat::Svg:
      surface_ = cairo_svg_surface_create_for_stream(write_to_ostream, &file_->stream(), width, height);
      break;
    case FigureFormat::Pdf:
      surface_ = cairo_pdf_surface_create_for_stream(write_to_ostream, &file_->stream(), width, height);
      break;
  }
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: cannot create surface: ") +
                             cairo_status_to_string(cairo_surface_status(surface_)));
  cr_ = cairo_create(surface_);
  // White page.
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

FigureCanvas::~FigureCanvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) {
    // A vector surface not committed still flushes on destroy: it goes to the
    // temporary file, which io::AtomicFile then removes.
    cairo_surface_destroy(surface_);
  }
}

RgbaImage FigureCanvas::image() {
  if (format_ != FigureFormat::Png) throw std::logic_error("FigureCanvas::image: not a raster canvas");
  return image_from_surface(surface_);
}

void FigureCanvas::commit() {
  if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path_ + ": cairo: " + cairo_status_to_string(cairo_status(cr_)));
  if (!file_) return;
  if (format_ == FigureFormat::Png) {
    const cairo_status_t st = cairo_surface_write_to_png_stream(surface_, write_to_ostream, &file_->stream());
    if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(path_ + ": cannot write PNG: " + cairo_status_to_string(st));
  } else {
    cairo_destroy(cr_);
    cr_ = nullptr;
    cairo_surface_finish(surface_);
    const cairo_status_t st = cairo_surface_status(surface_);
    cairo_surface_destroy(surface_);
    surface_ = nullptr;
    if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(path_ + ": cairo: " + cairo_status_to_string(st));
  }
  file_->commit();
}

void set_font(cairo_t* cr, double size, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  return e.x_advance;
}

void draw_text(cairo_t* cr, const std::string& text, double x, double y, Align h) {
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  const double w = text_width(cr, text);
  const double x0 = h == Align::Left ? x : h == Align::Center ? x - w / 2 : x - w;
  // Centre on the height of capital letters (about 0.72 of the ascent).
  cairo_move_to(cr, x0, y + 0.36 * fe.ascent);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

void draw_text_vertical(cairo_t* cr, const std::string& text, double x, double y) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -1.5707963267948966);
  draw_text(cr, text, 0, 0, Align::Center);
  cairo_restore(cr);
}

void set_color(cairo_t* cr, const Rgb& c, double alpha) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

}  // namespace momav::render
