// The simulator's sink: context + renderer + camera + PNG / video outputs.
#include "mobmanip/render/frame_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "mobmanip/render/png_io.hpp"

namespace mobmanip::render {

FrameWriter::FrameWriter(FrameWriterOptions options)
    : options_(std::move(options)), camera_(options_.camera) {}

FrameWriter::~FrameWriter() { finish(); }

RenderStatus FrameWriter::begin(const sim::SceneDescription& scene) {
  finish();
  frames_written_ = 0;
  any_frame_ = false;
  camera_.reset();
  write_pngs_ = !options_.frames_dir.empty();
  const bool want_video = !options_.video_path.empty();
  if (!write_pngs_ && !want_video) return RenderStatus::kOk;
  const RenderOptions& ro = options_.render;
  if (ro.width <= 0 || ro.height <= 0 || !(options_.fps > 0.0)) {
    message_ = "render: width, height and fps must be positive";
    return RenderStatus::kBadInput;
  }

  if (write_pngs_) {
    std::error_code ec;
    std::filesystem::create_directories(options_.frames_dir, ec);
    if (ec || !std::filesystem::is_directory(options_.frames_dir)) {
      message_ = options_.frames_dir + ": cannot create the frames directory: " + ec.message();
      return RenderStatus::kIoError;
    }
    path_buffer_.reserve(options_.frames_dir.size() + 32);
  }

  std::string error;
  GlContextOptions context_options;
  context_options.width = ro.width;
  context_options.height = ro.height;
  context_ = create_offscreen_context(context_options, &error);
  if (!context_) {
    message_ = error;
    return RenderStatus::kContextFailed;
  }
  renderer_ = Renderer::create(*context_, ro, &error);
  if (!renderer_) {
    message_ = error;
    context_.reset();
    return RenderStatus::kGlError;
  }
  const RenderStatus uploaded = renderer_->upload(scene);
  if (uploaded != RenderStatus::kOk) {
    message_ = renderer_->message();
    renderer_.reset();
    context_.reset();
    return uploaded;
  }
  rgb_.assign(static_cast<std::size_t>(ro.width) * static_cast<std::size_t>(ro.height) * 3u, 0);
  active_ = true;

  RenderStatus status = RenderStatus::kOk;
  if (want_video) {
    status = video_.open(options_.video_path, ro.width, ro.height, options_.fps);
    if (status != RenderStatus::kOk) message_ = video_.message();
    // without PNGs and without video there is nothing left to do
    if (status != RenderStatus::kOk && !write_pngs_) active_ = false;
  }
  return status;
}

bool FrameWriter::frame_due(double t) const {
  return active_ && (!any_frame_ || t >= next_due_ - 1e-9);
}

RenderStatus FrameWriter::frame(const sim::ScenePoses& poses) {
  if (!active_) {
    if (message_.empty()) message_ = "frame() before a successful begin()";
    return RenderStatus::kNotStarted;
  }
  const double period = 1.0 / options_.fps;
  if (!any_frame_) {
    next_due_ = poses.time + period;
  } else {
    while (next_due_ <= poses.time + 1e-9) next_due_ += period;
  }
  any_frame_ = true;

  renderer_->render(poses, camera_.update(poses));
  renderer_->read_rgb(rgb_.data());

  RenderStatus status = RenderStatus::kOk;
  bool written = false;
  if (write_pngs_) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d.png", frames_written_);
    path_buffer_.assign(options_.frames_dir);
    path_buffer_.append(name);
    std::string error;
    status = write_png(path_buffer_, options_.render.width, options_.render.height, rgb_.data(),
                       options_.png_compression, &error);
    if (status != RenderStatus::kOk) {
      message_ = error;
    } else {
      written = true;
    }
  }
  if (video_.is_open()) {
    const RenderStatus v = video_.write(rgb_.data());
    if (v != RenderStatus::kOk) {
      message_ = video_.message();
      video_.close();
      if (status == RenderStatus::kOk) status = v;
    } else {
      written = true;
    }
  }
  if (written) ++frames_written_;
  if (!write_pngs_ && !video_.is_open()) active_ = false;
  return status;
}

int FrameWriter::finish() {
  if (video_.is_open()) {
    if (video_.close() != RenderStatus::kOk) message_ = video_.message();
  }
  renderer_.reset();
  context_.reset();
  active_ = false;
  return frames_written_;
}

}  // namespace mobmanip::render
