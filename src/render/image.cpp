#include "render/image.hpp"

#include <algorithm>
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

RgbaImage image_from_surface(cairo_surface_t* s) {
  cairo_surface_flush(s);
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const bool has_alpha = cairo_image_surface_get_format(s) == CAIRO_FORMAT_ARGB32;
  const unsigned char* data = cairo_image_surface_get_data(s);
  RgbaImage img(w, h);
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + std::size_t(y) * stride);
    for (int x = 0; x < w; ++x) {
      const std::uint32_t p = row[x];
      const unsigned a = has_alpha ? (p >> 24) & 0xff : 255;
      unsigned r = (p >> 16) & 0xff, g = (p >> 8) & 0xff, b = p & 0xff;
      if (a > 0 && a < 255) {  // un-premultiply
        r = (r * 255 + a / 2) / a;
        g = (g * 255 + a / 2) / a;
        b = (b * 255 + a / 2) / a;
      }
      std::uint8_t* q = img.at(x, y);
      q[0] = std::uint8_t(std::min(r, 255u));
      q[1] = std::uint8_t(std::min(g, 255u));
      q[2] = std::uint8_t(std::min(b, 255u));
      q[3] = std::uint8_t(a);
    }
  }
  return img;
}

cairo_surface_t* surface_from_image(const RgbaImage& img) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, img.width, img.height);
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < img.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(y) * stride);
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      const unsigned a = p[3];
      auto pm = [a](unsigned c) { return (c * a + 127) / 255; };
      row[x] = (a << 24) | (pm(p[0]) << 16) | (pm(p[1]) << 8) | pm(p[2]);
    }
  }
  cairo_surface_mark_dirty(s);
  return s;
}

void write_png(cairo_surface_t* surface, const std::string& path) {
  io::AtomicFile f(path);
  const cairo_status_t st = cairo_surface_write_to_png_stream(surface, write_to_ostream, &f.stream());
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot write PNG: " + cairo_status_to_string(st));
  f.commit();
}

void write_png(const RgbaImage& img, const std::string& path) {
  cairo_surface_t* s = surface_from_image(img);
  try {
    write_png(s, path);
  } catch (...) {
    cairo_surface_destroy(s);
    throw;
  }
  cairo_surface_destroy(s);
}

RgbaImage read_png(const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(s));
    cairo_surface_destroy(s);
    throw InputError(path, "", "cannot read PNG: " + why);
  }
  RgbaImage img = image_from_surface(s);
  cairo_surface_destroy(s);
  return img;
}

}  // namespace momav::render
