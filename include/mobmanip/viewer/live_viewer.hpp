#pragma once
/// \file
/// \brief `rover_sim --view`: the run shown live in a window, drawn by the off-screen renderer
/// (render::Renderer) and put on screen as an image (X11, XPutImage), with the controls of viewer_input.hpp.
///
/// The viewer is the run's FrameSink: each frame() draws the poses and shows them, then holds the run
/// (the physics waits in frame()) to pace it: real time times the time scale, or no wait as fast as
/// possible; paused, it keeps drawing as the camera moves until resumed or stepped. Keys for a <teleop>
/// task reach it through teleop_device() (RunOptions::teleop_device). One thread: the run's.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mobmanip/render/camera.hpp"
#include "mobmanip/render/gl_context.hpp"
#include "mobmanip/render/renderer.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/teleop.hpp"
#include "mobmanip/sim/world.hpp"
#include "mobmanip/viewer/viewer_input.hpp"

namespace mobmanip::viewer {

namespace detail {
class X11Window;
}

class LiveViewer;

/// What the viewer opens with.
struct LiveViewerOptions {
  render::RenderOptions render;  ///< the image: its width and height are the window's (default 1280 x 720)
  /// The renderer draws render_scale times the window's size, shown enlarged (0.25 .. 1): a quarter of the
  /// pixels at 0.5, for a software rasteriser that cannot fill the whole window at the frame rate.
  double render_scale = 1.0;
  /// The first camera: follow, free, chase, side, top, or the name of one of world_cameras.
  std::string camera = "chase";
  std::vector<sim::CameraSpec> world_cameras;  ///< the world's <camera> elements
  std::string title = "rover_sim";             ///< the window title's first word
  std::string screenshot_dir = ".";            ///< where the screenshot key writes view-NNNN.png
  std::atomic<bool>* stop = nullptr;  ///< set when the window closes (Escape, the close button) or after max_frames
  long max_frames = 0;                ///< > 0: close after this many frames
  bool paused = false;                ///< start paused
  bool hud = true;                    ///< the heads-up line in the window at the start (the h key toggles it)
  bool real_time = true;              ///< false: as fast as possible
  double time_scale = 1.0;            ///< simulated seconds per wall second
  /// Called after each frame is shown (tests: send input, look at the viewer).
  std::function<void(LiveViewer&)> on_frame;
  /// One line per screenshot or renderer failure; null = stderr ("rover_sim: --view: ...").
  std::function<void(const std::string&)> log;

  /// The window's image by default: 1280 x 720, shadows through one bilinear comparison, no edge filter
  /// (together a third of the frame's CPU time on llvmpipe: docs/viewer.md, Frame rate). full_quality()
  /// gives the off-screen renderer's defaults at the same size.
  LiveViewerOptions() {
    render.width = 1280;
    render.height = 720;
    render.edge_antialiasing = false;
    render.shadow_taps = 1;
  }
  /// The off-screen frames' quality (edge filter, 4-tap shadows) at the current size.
  void full_quality() {
    render::RenderOptions defaults;
    render.edge_antialiasing = defaults.edge_antialiasing;
    render.shadow_taps = defaults.shadow_taps;
  }
};

namespace detail {
/// \brief Durations in 0.1 ms bins up to 2 s (longer ones in the last bin): the median of any number of
/// frames in fixed memory (80 kB).
class MillisecondHistogram {
 public:
  void add(double ms);
  /// The centre of the bin holding the middle sample (the sample of rank count / 2 from 0); 0 when empty.
  double median() const;
  std::uint64_t count() const { return count_; }

 private:
  std::vector<std::uint32_t> bins_ = std::vector<std::uint32_t>(20000, 0u);
  std::uint64_t count_ = 0;
};
}  // namespace detail

/// \brief The live viewer (a FrameSink). Paced in real time, a frame that comes later than one frame
/// period after its time is not drawn (counted as dropped): the physics keeps its pace when drawing cannot.
class LiveViewer : public sim::FrameSink {
 public:
  /// \brief Opens the window and the renderer.
  /// \param[out] error "cannot open a window: WHY" (no DISPLAY, the display does not open, no TrueColor
  /// visual) or "cannot start the renderer: WHY"; null is returned then.
  static std::unique_ptr<LiveViewer> open(const LiveViewerOptions& options, std::string* error);
  ~LiveViewer() override;
  LiveViewer(const LiveViewer&) = delete;
  LiveViewer& operator=(const LiveViewer&) = delete;

  void begin(const sim::SceneDescription& scene) override;
  void frame(const sim::ScenePoses& poses) override;
  /// Closes the window; returns the frames shown.
  int end() override;

  /// The keys of a <teleop> task (pass it as RunOptions::teleop_device).
  sim::TeleopDevice& teleop_device();
  /// Queues an event as if the window had reported it (handled before the window's own).
  void inject(const InputEvent& event);
  /// The X window id (0 once closed).
  unsigned long window_id() const;

  const ViewerControls& controls() const { return controls_; }
  const render::CameraView& view() const { return view_; }
  const sim::ScenePoses& poses() const { return poses_; }
  /// The image last drawn: render_options() width * height * 3 bytes, RGB, top row first.
  const std::vector<std::uint8_t>& image() const { return rgb_; }
  /// The renderer's options: its width and height are the window's times render_scale.
  const render::RenderOptions& render_options() const { return renderer_->options(); }
  /// The path of the last screenshot written (empty before the first).
  const std::string& last_screenshot() const { return last_screenshot_; }
  /// The heads-up line (also the window title): time, real-time factor, speed, clock, camera, margin.
  std::string hud() const;
  /// Frames shown and their timing: "N frames (K dropped), F fps (median frame interval), draw D ms, present P ms".
  std::string stats_line() const;
  long frames() const { return frames_; }

 private:
  class Teleop;
  using Clock = std::chrono::steady_clock;
  LiveViewer(const LiveViewerOptions& options, std::unique_ptr<detail::X11Window> window,
             std::unique_ptr<render::GlContext> context, std::unique_ptr<render::Renderer> renderer);

  InputContext context() const;
  void pump_events();
  void anchor(double sim_time);
  /// Waits for the frame's time (pumping events); false when it is over a frame period late (drop it).
  bool wait_until_due(double sim_time);
  void hold_while_paused();
  void update_view();
  void draw();
  void screenshot();
  void update_rates();
  void log(const std::string& line) const;
  void quit();

  LiveViewerOptions options_;
  std::unique_ptr<detail::X11Window> window_;
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<Teleop> teleop_;
  ViewerControls controls_;
  std::deque<InputEvent> injected_;
  std::vector<render::CameraRig> rigs_;  // chase, side, top
  render::CameraView view_;
  sim::ScenePoses poses_;
  sim::ScenePoses drawn_;  // poses_ with the overlays the controls ask for
  std::vector<std::uint8_t> rgb_;
  bool uploaded_ = false, quit_ = false;
  long frames_ = 0, dropped_ = 0;
  double last_received_ = -1.0;  // s, the time of the previous frame the run sent
  int screenshots_ = 0;
  std::string last_screenshot_;
  // the clock: simulated time anchor_sim_ is due at anchor_wall_
  Clock::time_point anchor_wall_;
  double anchor_sim_ = 0.0;
  bool anchored_ = false;
  // the heads-up numbers
  double speed_ = 0.0, rtf_ = 0.0;
  double rate_sim_ = 0.0;
  Clock::time_point rate_wall_, last_title_, last_shown_;
  Eigen::Vector3d last_focus_ = Eigen::Vector3d::Zero();
  double last_time_ = -1.0;
  // timing, ms: draw (render + read back), present (convert + XPutImage), interval between shown frames
  detail::MillisecondHistogram draw_ms_, present_ms_, interval_ms_;
  bool held_ = false;  // the last frame was held (paused): its interval does not count
};

}  // namespace mobmanip::viewer
