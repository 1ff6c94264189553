#pragma once
/// \file
/// \brief Encodes a video by piping raw RGB frames to an `ffmpeg` process.

#include <cstdint>
#include <cstdio>
#include <string>

#include "mobmanip/render/status.hpp"

namespace mobmanip::render {

/// \brief Finds an executable on PATH like the shell would.
/// \return Its full path, or an empty string.
std::string find_on_path(const std::string& program);

/// \brief One ffmpeg process fed through a pipe (popen): rgb24 frames in, H.264 (yuv420p) out.
///
/// A broken pipe (ffmpeg died) is reported as kVideoPipeFailed, never as a SIGPIPE that kills the caller.
class VideoWriter {
 public:
  VideoWriter() = default;
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// \brief Starts ffmpeg writing `path` (overwritten) at `fps` frames per second.
  /// \return kFfmpegNotFound when `ffmpeg` is not on PATH (message() says so), kOk otherwise.
  RenderStatus open(const std::string& path, int width, int height, double fps);
  /// Sends one frame (width * height * 3 bytes, top row first).
  RenderStatus write(const std::uint8_t* rgb);
  /// Closes the pipe and waits for ffmpeg; kVideoPipeFailed when it exited non-zero.
  RenderStatus close();
  bool is_open() const { return pipe_ != nullptr; }
  int frames() const { return frames_; }
  const std::string& message() const { return message_; }

 private:
  std::FILE* pipe_ = nullptr;
  int width_ = 0, height_ = 0, frames_ = 0;
  bool failed_ = false;
  std::string path_, message_;
};

}  // namespace mobmanip::render
