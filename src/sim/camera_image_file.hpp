#pragma once
// The camera image files of `rover_sim --sensors-out DIR` (internal): per <camera> a folder DIR/NAME/ with
// NNNNNN.png (RGB8) and, with depth, NNNNNN_depth.png (16-bit grey, millimetres) for image number NNNNNN
// (0, 1, ...), each written complete (NAME.part, renamed) as the image is taken. docs/simulator.md, Sensors.

#include <cstdint>
#include <string>
#include <vector>

#include "mobmanip/sim/sensors.hpp"

namespace mobmanip::sim::detail {

/// \brief The depth PNG's value of a depth `metres`: round(1000 d) in 1 .. 65535 (65535: 65.535 m or beyond),
/// 0 for no return (+inf, NaN, or not positive).
std::uint16_t depth_millimetres(float metres);

/// \brief The image folders of a world's cameras.
class CameraImageFiles {
 public:
  /// No folder: every call is a no-op.
  CameraImageFiles() = default;
  /// \brief Makes DIR/NAME/ for every camera of `cameras`.
  /// \throws InputError "option --sensors-out: ..." when a folder cannot be made.
  CameraImageFiles(const std::string& dir, const std::vector<CameraSensorSpec>& cameras);
  /// Writes every image of `readings` taken since the last call (each camera's sample count grew).
  /// \throws OutputError naming the file when one cannot be written.
  void write_new(const SensorReadings& readings);

 private:
  void write_png(const std::string& path, int width, int height, bool grey16, const void* pixels);

  std::vector<std::string> folders_;
  std::vector<long> written_;           // images written, per camera
  std::vector<std::uint16_t> depth_;    // one depth image in millimetres, reused
  std::vector<unsigned char> encoded_;  // one PNG, reused
};

}  // namespace mobmanip::sim::detail
