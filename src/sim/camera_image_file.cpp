// The camera image files: RGB8 and 16-bit grey depth PNGs through libpng's simplified write API
// (png_image_write_to_memory), each then written whole through an OutputFile.

#include "camera_image_file.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/output_file.hpp"

namespace mobmanip::sim::detail {

std::uint16_t depth_millimetres(float metres) {
  if (!(metres > 0.0f) || std::isinf(metres)) return 0;
  const double mm = std::round(1000.0 * static_cast<double>(metres));
  return static_cast<std::uint16_t>(std::clamp(mm, 1.0, 65535.0));
}

CameraImageFiles::CameraImageFiles(const std::string& dir, const std::vector<CameraSensorSpec>& cameras) {
  for (const CameraSensorSpec& c : cameras) {
    folders_.push_back((std::filesystem::path(dir) / c.name).string());
    prepare_output_folder(folders_.back(), "--sensors-out");
  }
  written_.assign(cameras.size(), 0);
}

void CameraImageFiles::write_png(const std::string& path, int width, int height, bool grey16, const void* pixels) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = grey16 ? PNG_FORMAT_LINEAR_Y : PNG_FORMAT_RGB;
  image.flags = PNG_IMAGE_FLAG_FAST;
  // the worst case of a PNG of this image, then the real size
  png_alloc_size_t bytes = PNG_IMAGE_PNG_SIZE_MAX(image);
  if (encoded_.size() < bytes) encoded_.resize(bytes);
  if (!png_image_write_to_memory(&image, encoded_.data(), &bytes, 0, pixels, 0, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    throw OutputError(path + ": libpng: " + why);
  }
  OutputFile file(path, "--sensors-out");
  file.write(reinterpret_cast<const char*>(encoded_.data()), bytes);
  file.commit();
}

void CameraImageFiles::write_new(const SensorReadings& readings) {
  for (std::size_t k = 0; k < folders_.size(); ++k) {
    const CameraImage& image = readings.cameras[k];
    if (image.sample.samples == written_[k]) continue;
    char number[32];
    std::snprintf(number, sizeof number, "/%06ld", image.sample.samples - 1);
    written_[k] = image.sample.samples;
    write_png(folders_[k] + number + ".png", image.width, image.height, false, image.rgb.data());
    if (image.depth.empty()) continue;
    depth_.resize(image.depth.size());
    for (std::size_t i = 0; i < depth_.size(); ++i) depth_[i] = depth_millimetres(image.depth[i]);
    write_png(folders_[k] + number + "_depth.png", image.width, image.height, true, depth_.data());
  }
}

}  // namespace mobmanip::sim::detail
