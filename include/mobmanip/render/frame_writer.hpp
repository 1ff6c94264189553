#pragma once
/// \file
/// \brief The simulator's rendering hook: renders ScenePoses to PNG frames and / or a video.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "mobmanip/render/camera.hpp"
#include "mobmanip/render/renderer.hpp"
#include "mobmanip/render/status.hpp"
#include "mobmanip/render/video_writer.hpp"
#include "mobmanip/sim/scene.hpp"

namespace mobmanip::render {

/// What to write and how.
struct FrameWriterOptions {
  std::string frames_dir;   ///< PNGs as DIR/frame_000000.png, ...; empty = no PNGs (created when missing)
  std::string video_path;   ///< e.g. out/run.mp4 through ffmpeg; empty = no video
  double fps = 30.0;        ///< frames per simulated second (frame_due) and the video's frame rate
  int png_compression = 1;  ///< zlib level 0..9
  CameraOptions camera;
  RenderOptions render;  ///< including width and height (px)
};

/// \brief Renders a run to frames and video; the only class rover_sim needs.
///
/// Typical use from the simulator loop:
/// \code
///   FrameWriter sink(options);
///   RenderStatus s = sink.begin(scene);          // kFfmpegNotFound: warn with sink.message(), carry on
///   if (is_fatal(s)) { ...report sink.message()... }
///   while (running) { step(); if (sink.frame_due(t)) sink.frame(poses_at(t)); }
///   summary.frames_written = sink.finish();
/// \endcode
/// With neither frames_dir nor video_path set, begin() returns kOk and nothing is rendered.
///
/// Threads: rendering happens in frame() on the calling thread (the GL context is current there); PNG
/// encoding and the ffmpeg pipe run on a writer thread fed through a ring of image buffers, so the next
/// frame renders while the previous one is encoded (frame() waits only when the ring is full). A write
/// error is therefore reported by a later frame() or by finish(). Nothing is allocated per frame.
/// Invariant: frames_written() counts frames that reached every output still working (PNG and/or video).
class FrameWriter {
 public:
  explicit FrameWriter(FrameWriterOptions options);
  ~FrameWriter();  ///< calls finish()
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// \brief Creates the GL context and renderer, uploads the scene, creates frames_dir, starts ffmpeg.
  /// \return kOk; kFfmpegNotFound / kVideoPipeFailed (not fatal: PNG frames are still written when
  ///         frames_dir is set); kContextFailed, kGlError, kBadInput or kIoError (fatal: no frames).
  RenderStatus begin(const sim::SceneDescription& scene);
  /// True when a frame is due at simulated time t (s): the first call, then every 1 / fps.
  bool frame_due(double t) const;
  /// \brief Renders poses and queues the image for writing. Returns kOk, kNotStarted, or the first write
  ///        error the writer thread met since the previous call; a failing video is dropped, PNGs go on.
  RenderStatus frame(const sim::ScenePoses& poses);
  /// Waits for the queued frames, closes the video (waits for ffmpeg) and releases GL; returns
  /// frames_written(). Idempotent.
  int finish();

  int frames_written() const { return frames_written_.load(); }
  /// Whether begin() succeeded and there is something to write.
  bool active() const { return active_; }
  /// The message of the last non-kOk status.
  const std::string& message() const { return message_; }
  /// The last rendered image (width * height * 3, top row first); empty before the first frame.
  const std::vector<std::uint8_t>& last_image() const;

 private:
  static constexpr int kRing = 3;  // image buffers between the renderer and the writer thread

  void writer_loop();
  void write_one(const std::vector<std::uint8_t>& rgb, int index);
  RenderStatus take_writer_status();

  FrameWriterOptions options_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
  CameraRig camera_;
  VideoWriter video_;
  std::string message_;
  bool active_ = false;
  bool write_pngs_ = false;
  double next_due_ = 0.0;
  bool any_frame_ = false;

  // shared with the writer thread (guarded by mutex_ unless atomic)
  std::vector<std::uint8_t> ring_[kRing];
  long long produced_ = 0, consumed_ = 0;  // frames queued / written; slot = count % kRing
  bool stopping_ = false;
  RenderStatus writer_status_ = RenderStatus::kOk;
  std::string writer_message_;
  std::atomic<int> frames_written_{0};
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread writer_;
  std::string path_buffer_;  // writer thread only
};

/// True for statuses after which begin() produced no usable writer.
inline bool is_fatal(RenderStatus s) {
  return s != RenderStatus::kOk && s != RenderStatus::kFfmpegNotFound && s != RenderStatus::kVideoPipeFailed;
}

}  // namespace mobmanip::render
