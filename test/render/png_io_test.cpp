#include "mobmanip/render/png_io.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>

namespace mr = mobmanip::render;

TEST(PngIo, RoundTripKeepsEveryPixel) {
  const int w = 37, h = 23;  // odd sizes: no row padding assumptions
  std::vector<std::uint8_t> image(static_cast<std::size_t>(w * h * 3));
  std::mt19937 rng(7);
  for (auto& b : image) b = static_cast<std::uint8_t>(rng() & 0xff);
  const auto path = (std::filesystem::temp_directory_path() / "mobmanip_png_round_trip.png").string();
  for (int level : {0, 1, 9}) {
    std::string error;
    ASSERT_EQ(mr::write_png(path, w, h, image.data(), level, &error), mr::RenderStatus::kOk) << error;
    int rw = 0, rh = 0;
    std::vector<std::uint8_t> back;
    ASSERT_EQ(mr::read_png(path, &rw, &rh, &back, &error), mr::RenderStatus::kOk) << error;
    EXPECT_EQ(rw, w);
    EXPECT_EQ(rh, h);
    EXPECT_EQ(back, image) << "compression " << level;
  }
  std::filesystem::remove(path);
}

TEST(PngIo, ErrorsNameTheFile) {
  std::string error;
  const std::uint8_t pixel[3] = {1, 2, 3};
  EXPECT_EQ(mr::write_png("/nonexistent-dir/x.png", 1, 1, pixel, 1, &error), mr::RenderStatus::kIoError);
  EXPECT_NE(error.find("/nonexistent-dir/x.png"), std::string::npos);
  int w = 0, h = 0;
  std::vector<std::uint8_t> rgb;
  const auto path = (std::filesystem::temp_directory_path() / "mobmanip_not_a_png.png").string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fputs("definitely not a png file", f);
  std::fclose(f);
  EXPECT_EQ(mr::read_png(path, &w, &h, &rgb, &error), mr::RenderStatus::kIoError);
  EXPECT_NE(error.find("not a PNG"), std::string::npos);
  std::filesystem::remove(path);
}
