#pragma once
// The lidar scan files of `rover_sim --sensors-out DIR` (internal): DIR/NAME.scan per <lidar>, each scan
// appended as it is taken. The format is docs/simulator.md's (Sensor outputs).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "mobmanip/sim/output_file.hpp"
#include "mobmanip/sim/sensors.hpp"

namespace mobmanip::sim::detail {

/// "MMSCAN1" and a NUL: the first 8 bytes of a scan file.
inline constexpr char kScanMagic[8] = {'M', 'M', 'S', 'C', 'A', 'N', '1', '\0'};
/// Bytes of a scan file's header: the magic, channels and beams (uint32), the six angles and ranges (float64).
inline constexpr std::size_t kScanHeaderBytes = 64;
/// Bytes of one scan record before its ranges: time, position (3) and rotation (9), float64.
inline constexpr std::size_t kScanRecordHeadBytes = 13 * 8;

/// \brief One scan file per lidar of a world, complete or absent (OutputFile).
class LidarScanFiles {
 public:
  /// No folder: every call is a no-op.
  LidarScanFiles() = default;
  /// \brief Opens DIR/NAME.scan for every lidar of `lidars` and writes each header.
  /// \throws InputError "option --sensors-out: ..." when the folder or a file cannot be made.
  LidarScanFiles(const std::string& dir, const std::vector<LidarSpec>& lidars);
  /// Appends every scan of `readings` taken since the last call (each lidar's sample count grew).
  void write_new(const SensorReadings& readings);
  /// Completes every file (renamed from FILE.part). \throws OutputError when a write fails.
  void commit();

 private:
  std::vector<std::unique_ptr<OutputFile>> files_;
  std::vector<long> written_;  // samples written, per lidar
  std::vector<char> record_;   // one record, reused
};

}  // namespace mobmanip::sim::detail
