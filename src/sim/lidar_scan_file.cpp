// The lidar scan files: a header, then one record per scan (docs/simulator.md, Sensor outputs).

#include "lidar_scan_file.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>

namespace mobmanip::sim::detail {
namespace {

template <class T>
char* put(char* at, T value) {
  std::memcpy(at, &value, sizeof value);
  return at + sizeof value;
}

}  // namespace

LidarScanFiles::LidarScanFiles(const std::string& dir, const std::vector<LidarSpec>& lidars) {
  prepare_output_folder(dir, "--sensors-out");
  std::size_t largest = 0;
  for (const LidarSpec& l : lidars) {
    const std::string path = (std::filesystem::path(dir) / (l.name + ".scan")).string();
    files_.push_back(std::make_unique<OutputFile>(path, "--sensors-out"));
    char header[kScanHeaderBytes] = {};
    char* at = header;
    std::memcpy(at, kScanMagic, sizeof kScanMagic);
    at = put(at + sizeof kScanMagic, static_cast<std::uint32_t>(l.channels));
    at = put(at, static_cast<std::uint32_t>(l.beams));
    for (double v : {l.azimuth_min, l.azimuth_max, l.elevation_min, l.elevation_max, l.range_min, l.range_max})
      at = put(at, v);
    files_.back()->write(header, sizeof header);
    largest = std::max(largest, static_cast<std::size_t>(l.rays()));
  }
  written_.assign(lidars.size(), 0);
  record_.resize(kScanRecordHeadBytes + 4 * largest);
}

void LidarScanFiles::write_new(const SensorReadings& readings) {
  for (std::size_t k = 0; k < files_.size(); ++k) {
    const LidarScan& scan = readings.lidars[k];
    if (scan.sample.samples == written_[k]) continue;
    written_[k] = scan.sample.samples;
    char* at = put(record_.data(), scan.sample.time);
    for (int i = 0; i < 3; ++i) at = put(at, scan.pose.translation[i]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) at = put(at, scan.pose.rotation(r, c));
    for (double range : scan.ranges) at = put(at, static_cast<float>(range));
    files_[k]->write(record_.data(), static_cast<std::size_t>(at - record_.data()));
  }
}

void LidarScanFiles::commit() {
  for (auto& f : files_) f->commit();
}

}  // namespace mobmanip::sim::detail
