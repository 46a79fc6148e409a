// PNG files: exact round trip of straight-alpha pixels, atomic writing.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/errors.hpp"
#include "render/image.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::render;

TEST(Image, PngRoundTripIsExactForOpaqueAndTransparentPixels) {
  RgbaImage img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      auto* p = img.at(x, y);
      p[0] = std::uint8_t(x * 30);
      p[1] = std::uint8_t(y * 50);
      p[2] = std::uint8_t(x * y * 7);
      p[3] = (x + y) % 3 == 0 ? 0 : 255;
      if (p[3] == 0) p[0] = p[1] = p[2] = 0;  // fully transparent pixels carry no color
    }
  const std::string dir = test::temp_dir("png");
  write_png(img, dir + "/a.png");
  const RgbaImage back = read_png(dir + "/a.png");
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  EXPECT_EQ(back.pixels, img.pixels);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(Image, ReadingAMissingPngIsAnInputError) {
  EXPECT_THROW(read_png("/nonexistent/x.png"), InputError);
}
