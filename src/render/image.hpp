#pragma once
// An 8-bit RGBA raster (straight, not premultiplied alpha; row 0 at the top)
// and its conversions to and from cairo image surfaces and PNG files.
#include <cairo.h>
#include <cstdint>
#include <string>
#include <vector>

namespace momav::render {

struct Rgb {
  double r = 0, g = 0, b = 0;  // 0..1
};

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4, RGBA

  RgbaImage() = default;
  RgbaImage(int w, int h) : width(w), height(h), pixels(std::size_t(w) * h * 4, 0) {}
  std::uint8_t* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * 4]; }
  const std::uint8_t* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * 4]; }
};

// Copies a cairo ARGB32/RGB24 image surface (flushes it first).
RgbaImage image_from_surface(cairo_surface_t* surface);
// A new ARGB32 surface holding the image (caller destroys it).
cairo_surface_t* surface_from_image(const RgbaImage& img);
// Writes a PNG atomically (io::AtomicFile). Throws std::runtime_error on failure.
void write_png(const RgbaImage& img, const std::string& path);
void write_png(cairo_surface_t* surface, const std::string& path);
// Reads a PNG (tests, composites); throws InputError naming the file.
RgbaImage read_png(const std::string& path);

}  // namespace momav::render
