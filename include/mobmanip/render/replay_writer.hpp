#pragma once
/// \file
/// \brief A run as one glTF 2.0 binary (.glb) that any glTF viewer plays: the static scene once, every
/// body's pose at the frame rate as one animation (docs/viewer.md).
///
/// The file holds one root node that turns the simulator's z-up world into glTF's y-up one (-90 deg about
/// x); under it one node per body (named after SceneDescription::body_names, its objects as child nodes
/// placed by their `local` frame), one node per static object, one per heightfield (triangulated as ODE
/// cuts its cells: SceneHeightfield::diagonal) and a ground quad when the scene has a ground plane. The
/// animation has a translation and a rotation channel (LINEAR) per body node, keyed at the poses' times.
/// The same scene and poses give the same bytes.

#include <functional>
#include <string>
#include <vector>

#include "mobmanip/sim/run.hpp"

namespace mobmanip::render {

/// \brief Collects a run's scene and poses and writes them as one .glb at end().
///
/// Memory grows as bodies x frames (28 bytes each). A pose that is not finite (a diverging run) repeats
/// the body's previous one (identity before any), so the file stays valid; a frame whose time (as a
/// float) does not come after the previous frame's is dropped, as glTF's keyframe times must increase.
class ReplayWriter : public sim::FrameSink {
 public:
  /// Receives the whole file, once, from end(); an exception it throws leaves end() (the run's error).
  using Write = std::function<void(const std::string& glb)>;

  explicit ReplayWriter(Write write);
  void begin(const sim::SceneDescription& scene) override;
  void frame(const sim::ScenePoses& poses) override;
  /// \brief Writes the file (the first call after begin(); later calls write nothing again).
  /// \return The number of frames in the file.
  int end() override;

  /// The file as end() writes it, from what was received so far.
  std::string glb() const;
  /// Frames received so far (the animation's keyframes).
  int frames() const { return static_cast<int>(times_.size()); }

 private:
  Write write_;
  sim::SceneDescription scene_;
  bool begun_ = false, written_ = false;
  std::vector<float> times_;                      ///< s
  std::vector<std::vector<float>> translations_;  ///< per body: x y z per frame (m)
  std::vector<std::vector<float>> rotations_;     ///< per body: unit quaternion x y z w per frame
};

/// \brief Forwards a run's scene and frames to several sinks (a run has one FrameSink pointer: rover_sim's
/// --frames / --video and --replay together).
class FanOutFrameSink : public sim::FrameSink {
 public:
  /// \brief Adds a sink (not owned; it must outlive this one). `counted`: its end() counts in the frames
  /// end() returns (the summary's frames_written counts rendered frames, not the replay's).
  void add(sim::FrameSink* sink, bool counted);
  bool empty() const { return sinks_.empty(); }
  void begin(const sim::SceneDescription& scene) override;
  void frame(const sim::ScenePoses& poses) override;
  /// Ends every sink, even when one throws (the first exception is rethrown after all have ended).
  int end() override;

 private:
  std::vector<std::pair<sim::FrameSink*, bool>> sinks_;
};

}  // namespace mobmanip::render
