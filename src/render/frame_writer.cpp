// The simulator's sink: context + renderer + camera on the caller's thread, PNG / video on a writer thread.
#include "mobmanip/render/frame_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "mobmanip/render/png_io.hpp"

namespace mobmanip::render {

FrameWriter::FrameWriter(FrameWriterOptions options) : options_(std::move(options)), camera_(options_.camera) {}

FrameWriter::~FrameWriter() {
  finish();
}

RenderStatus FrameWriter::begin(const sim::SceneDescription& scene) {
  finish();
  frames_written_ = 0;
  any_frame_ = false;
  produced_ = consumed_ = 0;
  stopping_ = false;
  writer_status_ = RenderStatus::kOk;
  camera_.reset();
  write_pngs_ = !options_.frames_dir.empty();
  const bool want_video = !options_.video_path.empty();
  if (!write_pngs_ && !want_video) return RenderStatus::kOk;
  const RenderOptions& ro = options_.render;
  if (ro.width <= 0 || ro.height <= 0 || !(options_.fps > 0.0)) {
    message_ = "render: width, height and fps must be positive";
    return RenderStatus::kBadInput;
  }
  if (want_video && (ro.width % 2 != 0 || ro.height % 2 != 0)) {
    message_ = "video " + options_.video_path + ": width and height must be even (yuv420p), not " +
               std::to_string(ro.width) + " x " + std::to_string(ro.height);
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

  RenderStatus status = RenderStatus::kOk;
  if (want_video) {
    status = video_.open(options_.video_path, ro.width, ro.height, options_.fps);
    if (status != RenderStatus::kOk) message_ = video_.message();
  }
  if (!write_pngs_ && !video_.is_open()) {  // nothing left to write to
    renderer_.reset();
    context_.reset();
    return status;
  }
  for (auto& image : ring_)
    image.assign(static_cast<std::size_t>(ro.width) * static_cast<std::size_t>(ro.height) * 3u, 0);
  writer_ = std::thread([this] { writer_loop(); });
  active_ = true;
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
  std::vector<std::uint8_t>* slot = nullptr;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return produced_ - consumed_ < kRing; });  // a free buffer
    slot = &ring_[produced_ % kRing];
  }
  renderer_->read_rgb(slot->data());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++produced_;
  }
  changed_.notify_all();
  return take_writer_status();
}

RenderStatus FrameWriter::take_writer_status() {
  std::lock_guard<std::mutex> lock(mutex_);
  const RenderStatus s = writer_status_;
  if (s != RenderStatus::kOk) message_ = writer_message_;
  writer_status_ = RenderStatus::kOk;
  return s;
}

void FrameWriter::writer_loop() {
  for (;;) {
    const std::vector<std::uint8_t>* image = nullptr;
    int index = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return consumed_ < produced_ || stopping_; });
      if (consumed_ == produced_) return;  // stopping and drained
      image = &ring_[consumed_ % kRing];
      index = static_cast<int>(consumed_);
    }
    write_one(*image, index);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++consumed_;
    }
    changed_.notify_all();
  }
}

void FrameWriter::write_one(const std::vector<std::uint8_t>& rgb, int index) {
  RenderStatus status = RenderStatus::kOk;
  std::string error;
  bool written = false;
  if (write_pngs_) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d.png", index);
    path_buffer_.assign(options_.frames_dir);
    path_buffer_.append(name);
    status = write_png(path_buffer_, options_.render.width, options_.render.height, rgb.data(),
                       options_.png_compression, &error);
    written = status == RenderStatus::kOk;
  }
  if (video_.is_open()) {
    const RenderStatus v = video_.write(rgb.data());
    if (v == RenderStatus::kOk) {
      written = true;
    } else {
      video_.close();
      if (status == RenderStatus::kOk) {
        status = v;
        error = video_.message();
      }
    }
  }
  if (written) ++frames_written_;
  if (status != RenderStatus::kOk) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (writer_status_ == RenderStatus::kOk) {
      writer_status_ = status;
      writer_message_ = error;
    }
  }
}

const std::vector<std::uint8_t>& FrameWriter::last_image() const {
  static const std::vector<std::uint8_t> kNone;
  return produced_ == 0 ? kNone : ring_[(produced_ - 1) % kRing];
}

int FrameWriter::finish() {
  if (writer_.joinable()) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    writer_.join();
    take_writer_status();
  }
  if (video_.is_open()) {
    if (video_.close() != RenderStatus::kOk) message_ = video_.message();
  }
  renderer_.reset();
  context_.reset();
  active_ = false;
  return frames_written_.load();
}

}  // namespace mobmanip::render
