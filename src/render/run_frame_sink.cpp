// The FrameWriter as a run's FrameSink.

#include "mobmanip/render/run_frame_sink.hpp"

#include <cstdio>
#include <utility>

namespace mobmanip::render {

FrameWriterOptions frame_writer_options(const sim::FrameOutputOptions& o) {
  FrameWriterOptions w;
  w.frames_dir = o.frames_dir;
  w.video_path = o.video_path;
  w.fps = o.fps;
  w.render.width = o.width;
  w.render.height = o.height;
  if (o.fixed) {
    w.camera.mode = CameraMode::kFixed;
    w.camera.fixed_eye = o.fixed_eye;
    w.camera.fixed_target = o.fixed_target;
    w.camera.fov_y_deg = o.fov_deg;
  } else {
    parse_camera_mode(o.camera, &w.camera.mode);
  }
  return w;
}

RunFrameSink::RunFrameSink(const sim::FrameOutputOptions& output, std::string program)
    : writer_(frame_writer_options(output)), program_(std::move(program)) {}

void RunFrameSink::begin(const sim::SceneDescription& scene) {
  const RenderStatus s = writer_.begin(scene);
  if (s != RenderStatus::kOk) {
    const std::string& why = writer_.message();
    std::fprintf(stderr, "%s: renderer: %s\n", program_.c_str(), why.empty() ? to_string(s) : why.c_str());
  }
}

void RunFrameSink::frame(const sim::ScenePoses& poses) {
  writer_.frame(poses);
}

int RunFrameSink::end() {
  return writer_.finish();
}

}  // namespace mobmanip::render
