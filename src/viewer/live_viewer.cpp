// The live viewer: the run's frames drawn by the off-screen renderer and shown in an X11 window, paced,
// paused and stepped from the window's input (viewer_input.cpp decides what an event means).

#include "mobmanip/viewer/live_viewer.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <utility>

#include "mobmanip/render/png_io.hpp"
#include "x11_window.hpp"

namespace mobmanip::viewer {
namespace {

using Ms = std::chrono::duration<double, std::milli>;

constexpr double kMaxLag = 0.25;  // s of wall time behind the clock before it re-anchors (no catch-up burst)
constexpr auto kIdleSleep = std::chrono::milliseconds(5);
constexpr double kTitleInterval = 0.25;  // s between title updates

double seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

int start_camera(const LiveViewerOptions& o) {
  const char* builtin[] = {"follow", "free", "chase", "side", "top"};
  for (int i = 0; i < kCameraWorld; ++i)
    if (o.camera == builtin[i]) return i;
  for (std::size_t i = 0; i < o.world_cameras.size(); ++i)
    if (o.world_cameras[i].name == o.camera) return kCameraWorld + static_cast<int>(i);
  return kCameraChase;
}

constexpr double kBinMs = 0.1;

}  // namespace

void detail::MillisecondHistogram::add(double ms) {
  const double bin = std::floor(std::max(ms, 0.0) / kBinMs);  // NaN: bin 0
  const std::size_t last = bins_.size() - 1;
  ++bins_[bin < static_cast<double>(last) ? static_cast<std::size_t>(bin) : last];
  ++count_;
}

double detail::MillisecondHistogram::median() const {
  if (count_ == 0) return 0.0;
  std::uint64_t below = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    below += bins_[i];
    if (below > count_ / 2) return (static_cast<double>(i) + 0.5) * kBinMs;
  }
  return (static_cast<double>(bins_.size()) - 0.5) * kBinMs;
}

/// The keys of a <teleop> task: what the window queued, applied as the terminal keyboard's are.
class LiveViewer::Teleop : public sim::TeleopDevice {
 public:
  explicit Teleop(ViewerControls& controls) : controls_(controls) {}
  void poll(sim::TeleopInput& input) override {
    // as the task left it after its last step (the joint wrapped into the arm's)
    arm_mode_ = input.arm_joints == 0 ? "" : input.joint_mode ? "joint " + std::to_string(input.joint + 1) : "tool";
    for (char key : controls_.teleop_keys) sim::apply_teleop_key(key, input);
    controls_.teleop_keys.clear();
    polled_ = true;
  }
  std::string name() const override { return "viewer keyboard"; }
  // true when a task polled since the last call: keys go to it
  bool take_polled() { return std::exchange(polled_, false); }
  /// What the arm keys move: "tool" (through the IK) or "joint N" (from 1); empty for a rover without an arm
  const std::string& arm_mode() const { return arm_mode_; }
  bool active = false;

 private:
  ViewerControls& controls_;
  bool polled_ = false;
  std::string arm_mode_ = "tool";
};

std::unique_ptr<LiveViewer> LiveViewer::open(const LiveViewerOptions& options, std::string* error) {
  std::string why;
  render::RenderOptions drawn = options.render;
  const double scale = std::clamp(options.render_scale, 0.25, 1.0);
  drawn.width = std::max(16, static_cast<int>(std::lround(scale * options.render.width)));
  drawn.height = std::max(16, static_cast<int>(std::lround(scale * options.render.height)));
  auto window = detail::X11Window::open(options.render.width, options.render.height, options.title, &why);
  if (!window) {
    *error = "cannot open a window: " + why;
    return nullptr;
  }
  render::GlContextOptions gl;
  gl.width = drawn.width;
  gl.height = drawn.height;
  auto context = render::create_offscreen_context(gl, &why);
  std::unique_ptr<render::Renderer> renderer;
  if (context) renderer = render::Renderer::create(*context, drawn, &why);
  if (!renderer) {
    *error = "cannot start the renderer: " + why;
    return nullptr;
  }
  return std::unique_ptr<LiveViewer>(
      new LiveViewer(options, std::move(window), std::move(context), std::move(renderer)));
}

LiveViewer::LiveViewer(const LiveViewerOptions& options, std::unique_ptr<detail::X11Window> window,
                       std::unique_ptr<render::GlContext> context, std::unique_ptr<render::Renderer> renderer)
    : options_(options),
      window_(std::move(window)),
      context_(std::move(context)),
      renderer_(std::move(renderer)),
      teleop_(std::make_unique<Teleop>(controls_)),
      rgb_(static_cast<std::size_t>(renderer_->options().width) * renderer_->options().height * 3, 0) {
  controls_.camera = start_camera(options);
  controls_.paused = options.paused;
  controls_.hud = options.hud;
  controls_.real_time = options.real_time;
  controls_.time_scale = options.time_scale;
  for (render::CameraMode mode : {render::CameraMode::kChase, render::CameraMode::kSide, render::CameraMode::kTop}) {
    render::CameraOptions c;
    c.mode = mode;
    rigs_.emplace_back(c);
  }
}

LiveViewer::~LiveViewer() = default;

sim::TeleopDevice& LiveViewer::teleop_device() {
  return *teleop_;
}

void LiveViewer::inject(const InputEvent& event) {
  injected_.push_back(event);
}

unsigned long LiveViewer::window_id() const {
  return window_ ? window_->id() : 0ul;
}

void LiveViewer::log(const std::string& line) const {
  if (options_.log)
    options_.log(line);
  else
    std::fprintf(stderr, "rover_sim: --view: %s\n", line.c_str());
}

void LiveViewer::begin(const sim::SceneDescription& scene) {
  const render::RenderStatus status = renderer_->upload(scene);
  uploaded_ = status == render::RenderStatus::kOk;
  if (!uploaded_) log("the scene does not upload: " + renderer_->message());
}

InputContext LiveViewer::context() const {
  InputContext c;
  c.world_cameras = static_cast<int>(options_.world_cameras.size());
  c.teleop = teleop_->active;
  c.focus = poses_.focus;
  c.view = view_;
  return c;
}

void LiveViewer::quit() {
  quit_ = true;
  if (options_.stop) options_.stop->store(true);
}

void LiveViewer::pump_events() {
  InputEvent e;
  for (;;) {
    if (!injected_.empty()) {
      e = injected_.front();
      injected_.pop_front();
    } else if (!window_ || !window_->next_event(&e)) {
      break;
    }
    handle_event(e, context(), controls_);
  }
  if (controls_.screenshot) screenshot();
  if (controls_.quit && !quit_) quit();
  if (controls_.clock_changed) anchor(poses_.time);
}

void LiveViewer::anchor(double sim_time) {
  anchor_wall_ = Clock::now();
  anchor_sim_ = sim_time;
  anchored_ = true;
  controls_.clock_changed = false;
}

bool LiveViewer::wait_until_due(double sim_time) {
  if (!anchored_ || sim_time < anchor_sim_) anchor(sim_time);
  const double period = last_received_ >= 0.0 ? (sim_time - last_received_) / controls_.time_scale : 0.0;
  last_received_ = sim_time;
  for (;;) {
    pump_events();
    if (quit_ || !controls_.real_time || controls_.paused) return true;
    const auto due = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>((sim_time - anchor_sim_) / controls_.time_scale));
    const auto now = Clock::now();
    if (now >= due) {
      const double late = seconds(now - due);
      if (late > kMaxLag) anchor(sim_time);  // far behind: keep going from here, no burst
      return late <= period;
    }
    if (controls_.view_changed) draw();  // the camera moves between slow-motion frames
    std::this_thread::sleep_for(std::min<Clock::duration>(due - now, kIdleSleep));
  }
}

void LiveViewer::hold_while_paused() {
  pump_events();  // a pause asked for while this frame was drawn holds it
  while (controls_.paused && !quit_) {
    held_ = true;
    if (controls_.steps > 0) {
      --controls_.steps;
      return;
    }
    if (controls_.view_changed) draw();
    std::this_thread::sleep_for(kIdleSleep);
    pump_events();
  }
}

void LiveViewer::update_view() {
  const int cam = controls_.camera;
  if (cam == kCameraFollow) {
    view_ = controls_.orbit.view(poses_.focus);
  } else if (cam == kCameraFree) {
    view_ = controls_.orbit.view(Eigen::Vector3d::Zero());
  } else if (cam < kCameraWorld) {  // smoothed in simulated time: a redraw at the same time does not move it
    view_ = rigs_[static_cast<std::size_t>(cam - kCameraChase)].update(poses_);
  } else {
    const sim::CameraSpec& c = options_.world_cameras[static_cast<std::size_t>(cam - kCameraWorld)];
    view_ = render::CameraView{};
    view_.eye = c.eye;
    view_.target = c.target;
    view_.fov_y = c.fov_deg * kDegToRad;
  }
}

void LiveViewer::draw() {
  controls_.view_changed = false;
  if (!uploaded_ || !window_) return;
  update_view();
  const auto t0 = Clock::now();
  drawn_ = poses_;
  if (!controls_.overlays) {
    drawn_.overlay_lines.clear();
    drawn_.overlay_rgb.clear();
  }
  add_support_overlays(poses_, controls_.support, renderer_->options().overlay_rgb, drawn_.overlay_lines,
                       drawn_.overlay_rgb);
  renderer_->render(drawn_, view_);
  renderer_->read_rgb(rgb_.data());
  const auto t1 = Clock::now();
  window_->present(rgb_.data(), render_options().width, render_options().height, controls_.hud ? hud() : "");
  draw_ms_.add(Ms(t1 - t0).count());
  present_ms_.add(Ms(Clock::now() - t1).count());
}

void LiveViewer::update_rates() {
  const auto now = Clock::now();
  if (last_time_ >= 0.0 && poses_.time > last_time_)
    speed_ = (poses_.focus - last_focus_).head<2>().norm() / (poses_.time - last_time_);
  last_focus_ = poses_.focus;
  last_time_ = poses_.time;
  if (frames_ == 0) {
    rate_wall_ = last_title_ = now;
    rate_sim_ = poses_.time;
  }
  if (seconds(now - last_title_) < kTitleInterval) return;
  rtf_ = (poses_.time - rate_sim_) / seconds(now - rate_wall_);
  rate_wall_ = last_title_ = now;
  rate_sim_ = poses_.time;
  window_->set_title(hud());
}

void LiveViewer::frame(const sim::ScenePoses& poses) {
  if (quit_) return;
  teleop_->active = teleop_->take_polled();
  poses_ = poses;
  if (!wait_until_due(poses.time)) {
    ++dropped_;
    return;
  }
  if (quit_) return;
  const auto now = Clock::now();
  if (frames_ > 0 && !held_) interval_ms_.add(Ms(now - last_shown_).count());
  last_shown_ = now;
  held_ = false;
  draw();
  update_rates();
  ++frames_;
  if (options_.on_frame) options_.on_frame(*this);
  if (options_.max_frames > 0 && frames_ >= options_.max_frames) {
    quit();
    return;
  }
  hold_while_paused();
}

int LiveViewer::end() {
  window_.reset();
  return 0;  // frames shown are not frames written
}

void LiveViewer::screenshot() {
  controls_.screenshot = false;
  if (frames_ == 0) return;
  mkdir(options_.screenshot_dir.c_str(), 0755);  // an existing folder is fine; a failure shows below
  std::string path;
  struct stat st {};
  do {
    char name[32];
    std::snprintf(name, sizeof name, "/view-%04d.png", ++screenshots_);
    path = options_.screenshot_dir + name;
  } while (stat(path.c_str(), &st) == 0);
  std::string error;
  if (render::write_png(path, render_options().width, render_options().height, rgb_.data(), 6, &error) !=
      render::RenderStatus::kOk) {
    log("screenshot: " + error);
    return;
  }
  last_screenshot_ = path;
  log("screenshot " + path);
}

std::string LiveViewer::hud() const {
  char text[256];
  const char* clock = controls_.paused ? "paused" : !controls_.real_time ? "fast" : "real time";
  char margin[32] = "-";
  if (!std::isnan(poses_.stability_margin))
    std::snprintf(margin, sizeof margin, "%.0f deg", poses_.stability_margin / kDegToRad);
  std::snprintf(text, sizeof text, "%s | t %.1f s | %s x%g | rtf %.2f | %.2f m/s | %s camera | margin %s",
                options_.title.c_str(), poses_.time, clock, controls_.time_scale, rtf_, speed_,
                camera_slot_name(controls_.camera), margin);
  if (teleop_->active)
    return text +
           (teleop_->arm_mode().empty() ? std::string(" | teleop (no arm)") : " | teleop arm: " + teleop_->arm_mode());
  return text;
}

std::string LiveViewer::stats_line() const {
  char text[192];
  const double interval = interval_ms_.median();
  std::snprintf(text, sizeof text,
                "%ld frames (%ld dropped), %.1f fps (median frame interval %.1f ms), draw %.1f ms, present %.1f ms",
                frames_, dropped_, interval > 0.0 ? 1000.0 / interval : 0.0, interval, draw_ms_.median(),
                present_ms_.median());
  return text;
}

}  // namespace mobmanip::viewer
