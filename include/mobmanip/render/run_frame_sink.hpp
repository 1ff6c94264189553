#pragma once
/// \file
/// \brief The renderer's FrameWriter behind the simulator's FrameSink hook (run.hpp): what a run needs to
/// write PNG frames and a video, for rover_sim and the Python package alike.

#include <string>

#include "mobmanip/render/frame_writer.hpp"
#include "mobmanip/sim/run.hpp"

namespace mobmanip::render {

/// The FrameWriter settings of a run's frame options (size, rate, folder, video, camera).
FrameWriterOptions frame_writer_options(const sim::FrameOutputOptions& output);

/// \brief Writes a run's frames. A renderer that cannot start (no GL context, no ffmpeg) is reported once
/// on stderr as "PROGRAM: renderer: why" and the run goes on without (those) frames.
class RunFrameSink : public sim::FrameSink {
 public:
  RunFrameSink(const sim::FrameOutputOptions& output, std::string program);
  void begin(const sim::SceneDescription& scene) override;
  void frame(const sim::ScenePoses& poses) override;
  int end() override;
  /// The writer (its last image, its messages).
  const FrameWriter& writer() const { return writer_; }

 private:
  FrameWriter writer_;
  std::string program_;
};

}  // namespace mobmanip::render
