// The live viewer (live_viewer.hpp) under a virtual X server: it opens, draws the run, reacts to input
// sent through X and fed to it, pauses and steps the clock, passes teleop keys, writes screenshots that are
// the off-screen renderer's frame, and closes. Skipped, saying why, without Xvfb.

#include "mobmanip/viewer/live_viewer.hpp"

#include <gtest/gtest.h>
// Xlib after gtest: its macros (None, Bool) would clash with gtest's names
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "mobmanip/render/png_io.hpp"
#include "mobmanip/render/replay_writer.hpp"
#include "xvfb.hpp"

namespace mobmanip::viewer {
namespace {

using Clock = std::chrono::steady_clock;

// Sends input to a window from a connection of its own, as another client (a user) would.
class XSender {
 public:
  explicit XSender(unsigned long window) : display_(XOpenDisplay(nullptr)), window_(window) {}
  ~XSender() {
    if (display_) XCloseDisplay(display_);
  }
  XSender(const XSender&) = delete;
  XSender& operator=(const XSender&) = delete;

  void key(KeySym sym) {
    XEvent e{};
    e.xkey.type = KeyPress;
    fill(e.xkey);
    e.xkey.keycode = XKeysymToKeycode(display_, sym);
    send(e, KeyPressMask);
  }
  void button(bool press, unsigned button, int x, int y) {
    XEvent e{};
    e.xbutton.type = press ? ButtonPress : ButtonRelease;
    fill(e.xbutton);
    e.xbutton.button = button;
    e.xbutton.x = x;
    e.xbutton.y = y;
    send(e, press ? ButtonPressMask : ButtonReleaseMask);
  }
  void motion(int x, int y) {
    XEvent e{};
    e.xmotion.type = MotionNotify;
    fill(e.xmotion);
    e.xmotion.x = x;
    e.xmotion.y = y;
    send(e, PointerMotionMask);
  }

 private:
  template <class E>
  void fill(E& e) {
    e.display = display_;
    e.window = window_;
    e.root = DefaultRootWindow(display_);
    e.same_screen = True;
  }
  void send(XEvent& e, long mask) {
    XSendEvent(display_, window_, True, mask, &e);
    XSync(display_, False);
  }
  Display* display_;
  Window window_;
};

// The scene of the run (the viewer sees the same through the fan-out)
class SceneRecorder : public sim::FrameSink {
 public:
  void begin(const sim::SceneDescription& scene) override { scene_ = scene; }
  void frame(const sim::ScenePoses&) override {}
  int end() override { return 0; }
  sim::SceneDescription scene_;
};

struct Shown {
  long frame;
  double sim_time;
  Clock::time_point wall;
};

class LiveViewerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new test::Xvfb(); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override {
    if (!server_->ok()) GTEST_SKIP() << "no virtual X server: " << server_->why();
    options_.render.width = 320;
    options_.render.height = 240;
    options_.real_time = false;  // as fast as possible unless a test paces
    options_.stop = &stop_;
    options_.log = [this](const std::string& line) { log_.push_back(line); };
  }

  std::unique_ptr<LiveViewer> open() {
    std::string error;
    auto viewer = LiveViewer::open(options_, &error);
    EXPECT_TRUE(viewer) << error;
    return viewer;
  }

  sim::RunSummary run(const std::string& world, double duration, LiveViewer& viewer, sim::FrameSink* sink = nullptr,
                      const std::string& rover = "") {
    sim::RunOptions run;
    run.world_path = std::string(MOBMANIP_SOURCE_DIR) + "/worlds/" + world;
    run.rover = rover;
    run.duration = duration;
    run.interrupt = &stop_;
    run.frame_sink = sink ? sink : &viewer;
    run.teleop_device = &viewer.teleop_device();
    return sim::run_simulation(run);
  }

  static test::Xvfb* server_;
  LiveViewerOptions options_;
  std::atomic<bool> stop_{false};
  std::vector<std::string> log_;
};

test::Xvfb* LiveViewerTest::server_ = nullptr;

// The frame-time medians in fixed memory: the sample of rank n / 2, to the 0.1 ms bin's centre.
TEST(MillisecondHistogram, MedianIsTheMiddleSamplesBin) {
  detail::MillisecondHistogram h;
  EXPECT_EQ(h.median(), 0.0);
  std::vector<double> samples;
  std::uint64_t state = 12345;
  for (int i = 0; i < 10001; ++i) {  // a skewed spread: 20 .. 80 ms, more of them short
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) / 9007199254740992.0;
    samples.push_back(20.0 + 60.0 * u * u);
    h.add(samples.back());
  }
  std::vector<double> sorted = samples;
  std::sort(sorted.begin(), sorted.end());
  const double exact = sorted[sorted.size() / 2];
  EXPECT_EQ(h.count(), samples.size());
  EXPECT_LE(std::abs(h.median() - exact), 0.05 + 1e-12) << exact;
  h.add(5000.0);  // beyond 2 s: counted in the last bin, the median barely moves
  h.add(-1.0);
  EXPECT_LE(std::abs(h.median() - exact), 0.1 + 1e-12);
}

TEST(LiveViewerNoDisplay, SaysWhyTheWindowDoesNotOpen) {
  const char* saved = std::getenv("DISPLAY");
  const std::string keep = saved ? saved : "";
  std::string error;
  unsetenv("DISPLAY");
  EXPECT_FALSE(LiveViewer::open(LiveViewerOptions{}, &error));
  EXPECT_EQ(error, "cannot open a window: DISPLAY is not set");
  setenv("DISPLAY", ":987", 1);  // no server there
  EXPECT_FALSE(LiveViewer::open(LiveViewerOptions{}, &error));
  EXPECT_EQ(error, "cannot open a window: cannot open display ':987'");
  if (saved)
    setenv("DISPLAY", keep.c_str(), 1);
  else
    unsetenv("DISPLAY");
}

TEST_F(LiveViewerTest, DrawsTheRunAndClosesAfterItsFrames) {
  options_.max_frames = 6;
  unsigned long window = 0;
  options_.on_frame = [&](LiveViewer& v) { window = v.window_id(); };
  auto viewer = open();
  ASSERT_TRUE(viewer);
  const sim::RunSummary s = run("flat.world", 10.0, *viewer);
  EXPECT_EQ(viewer->frames(), 6);
  EXPECT_TRUE(s.interrupted);  // the window closed: the run ends
  EXPECT_LT(s.sim_time_s, 1.0);
  EXPECT_NE(window, 0ul);
  EXPECT_EQ(viewer->window_id(), 0ul);  // closed by end()
  // a drawn frame: sky above, ground below, not one colour
  const std::vector<std::uint8_t>& rgb = viewer->image();
  const int w = options_.render.width, h = options_.render.height;
  auto at = [&](int x, int y, int c) { return rgb[(static_cast<std::size_t>(y) * w + x) * 3 + c]; };
  EXPECT_GT(at(w / 2, 2, 2), at(w / 2, 2, 0));  // sky: blue over red
  EXPECT_NE(at(w / 2, 2, 2), at(w / 2, h - 3, 2));
  EXPECT_EQ(viewer->stats_line().find("6 frames (0 dropped), "), 0u) << viewer->stats_line();
}

// what another client reads from the window: 0xRRGGBB per pixel (the display's TrueColor masks)
std::vector<unsigned long> window_pixels(unsigned long window, int width, int height) {
  Display* d = XOpenDisplay(nullptr);
  std::vector<unsigned long> out;
  XImage* image =
      XGetImage(d, window, 0, 0, static_cast<unsigned>(width), static_cast<unsigned>(height), AllPlanes, ZPixmap);
  if (image) {
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) out.push_back(XGetPixel(image, x, y) & 0xffffffu);
    XDestroyImage(image);
  }
  XCloseDisplay(d);
  return out;
}

TEST_F(LiveViewerTest, WindowShowsTheImageEnlargedByTheRenderScale) {
  options_.hud = false;  // the image alone
  for (const double scale : {1.0, 0.5}) {
    options_.render_scale = scale;
    options_.max_frames = 3;
    std::vector<unsigned long> shown;
    std::vector<std::uint8_t> drawn;
    options_.on_frame = [&](LiveViewer& v) {
      shown = window_pixels(v.window_id(), options_.render.width, options_.render.height);
      drawn = v.image();
    };
    auto viewer = open();
    ASSERT_TRUE(viewer);
    run("flat.world", 10.0, *viewer);
    const int w = viewer->render_options().width, h = viewer->render_options().height;
    ASSERT_EQ(w, static_cast<int>(scale * options_.render.width));
    ASSERT_EQ(h, static_cast<int>(scale * options_.render.height));
    ASSERT_EQ(shown.size(), static_cast<std::size_t>(options_.render.width) * options_.render.height);
    ASSERT_EQ(drawn.size(), static_cast<std::size_t>(w) * h * 3);
    long differ = 0;
    for (int y = 0; y < options_.render.height; ++y)
      for (int x = 0; x < options_.render.width; ++x) {
        const std::size_t s = (static_cast<std::size_t>(y * h / options_.render.height) * w +
                               static_cast<std::size_t>(x * w / options_.render.width)) *
                              3;
        const unsigned long rgb = (drawn[s] << 16) | (drawn[s + 1] << 8) | drawn[s + 2];
        differ += shown[static_cast<std::size_t>(y) * options_.render.width + x] != rgb;
      }
    EXPECT_EQ(differ, 0) << "scale " << scale;
  }
}

// The heads-up line in the window: white text on a dark strip along the top edge, over the image; h hides it.
TEST_F(LiveViewerTest, TheHeadsUpLineIsDrawnInTheWindowAndHHidesIt) {
  options_.max_frames = 5;
  std::vector<unsigned long> with_hud, without;
  std::vector<std::uint8_t> drawn_with, drawn_without;
  options_.on_frame = [&](LiveViewer& v) {
    if (v.frames() == 2) {
      with_hud = window_pixels(v.window_id(), options_.render.width, options_.render.height);
      drawn_with = v.image();
      v.inject(InputEvent::key_press('h'));
    }
    if (v.frames() == 4) {
      without = window_pixels(v.window_id(), options_.render.width, options_.render.height);
      drawn_without = v.image();
    }
  };
  auto viewer = open();
  ASSERT_TRUE(viewer);
  run("flat.world", 10.0, *viewer);
  const int w = options_.render.width, h = options_.render.height;
  ASSERT_EQ(with_hud.size(), static_cast<std::size_t>(w) * h);
  ASSERT_EQ(without.size(), with_hud.size());
  auto image_pixel = [&](const std::vector<std::uint8_t>& rgb, int x, int y) {
    const std::size_t s = (static_cast<std::size_t>(y) * w + x) * 3;
    return static_cast<unsigned long>((rgb[s] << 16) | (rgb[s + 1] << 8) | rgb[s + 2]);
  };
  long white = 0, strip_rows = 0;
  for (int y = 0; y < h / 2; ++y) {
    long dark = 0;
    for (int x = 0; x < w; ++x) {
      const unsigned long p = with_hud[static_cast<std::size_t>(y) * w + x];
      dark += p == 0x181818ul;
      white += p == 0xfffffful;
    }
    if (dark > w / 2) ++strip_rows;  // a row of the strip: mostly the strip's colour between the letters
  }
  EXPECT_GE(strip_rows, 10) << "a strip as high as a line of text";
  EXPECT_LE(strip_rows, 30);
  EXPECT_GT(white, 100) << "letters";
  long below = 0, hidden = 0;  // under the strip the image; with the line hidden, the image everywhere
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (y >= strip_rows) below += with_hud[i] != image_pixel(drawn_with, x, y);
      hidden += without[i] != image_pixel(drawn_without, x, y);
    }
  EXPECT_EQ(below, 0);
  EXPECT_EQ(hidden, 0);
  EXPECT_FALSE(viewer->controls().hud);
}

TEST_F(LiveViewerTest, MouseDragSentThroughXOrbitsTheCamera) {
  options_.camera = "follow";
  options_.max_frames = 30;
  std::vector<render::CameraView> views;
  options_.on_frame = [&](LiveViewer& v) {
    views.push_back(v.view());
    if (v.frames() == 2) {
      XSender x(v.window_id());
      x.button(true, Button1, 100, 100);
      x.motion(150, 100);
      x.motion(200, 100);
      x.button(false, Button1, 200, 100);
    }
  };
  auto viewer = open();
  ASSERT_TRUE(viewer);
  run("flat.world", 10.0, *viewer);
  ASSERT_EQ(views.size(), 30u);
  auto yaw = [](const render::CameraView& v) { return std::atan2(v.eye.y() - v.target.y(), v.eye.x() - v.target.x()); };
  // 100 px to the right: the eye turned 0.8 rad clockwise about the target, as the controls say
  const double turned = std::remainder(yaw(views.back()) - yaw(views[1]), 2.0 * kPi);
  EXPECT_NEAR(turned, -0.8, 1e-6);
  EXPECT_NEAR((views.back().eye - views.back().target).norm(), (views[1].eye - views[1].target).norm(), 1e-9);
}

TEST_F(LiveViewerTest, PauseStopsTheClockAndStepAdvancesOneFrame) {
  options_.max_frames = 10;
  std::vector<Shown> shown;
  std::thread user;
  options_.on_frame = [&](LiveViewer& v) {
    shown.push_back({v.frames(), v.poses().time, Clock::now()});
    if (v.frames() != 5) return;
    v.inject(InputEvent::key_press('p'));  // paused from here
    user = std::thread([window = v.window_id()] {
      XSender x(window);
      std::this_thread::sleep_for(std::chrono::milliseconds(400));
      x.key(XK_n);  // one frame
      std::this_thread::sleep_for(std::chrono::milliseconds(400));
      x.key(XK_p);  // resume
    });
  };
  auto viewer = open();
  ASSERT_TRUE(viewer);
  run("flat.world", 10.0, *viewer);
  user.join();
  ASSERT_EQ(shown.size(), 10u);
  auto wall = [&](std::size_t a, std::size_t b) {
    return std::chrono::duration<double>(shown[b].wall - shown[a].wall).count();
  };
  const double frame = shown[1].sim_time - shown[0].sim_time;
  EXPECT_NEAR(frame, 0.033, 1e-9);  // a frame every round(1 / (30 fps * 1 ms)) = 33 steps
  EXPECT_GE(wall(4, 5), 0.35);      // frame 6 waited for the step key
  EXPECT_GE(wall(5, 6), 0.3);       // frame 7 for the resume key
  EXPECT_NEAR(shown[5].sim_time - shown[4].sim_time, frame, 1e-9);  // the clock stood still meanwhile
  EXPECT_NEAR(shown[6].sim_time - shown[5].sim_time, frame, 1e-9);
  EXPECT_FALSE(viewer->controls().paused);  // running again to the last frame
}

// pixels where `image` differs from `background` (the scene without the rover): the rover and its shadow
std::vector<bool> silhouette(const std::vector<std::uint8_t>& image, const std::vector<std::uint8_t>& background) {
  std::vector<bool> mask(image.size() / 3);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(image[3 * i + c]) - int(background[3 * i + c])));
    mask[i] = d > 24;
  }
  return mask;
}

TEST_F(LiveViewerTest, ScreenshotIsTheOffscreenFrameOfTheSameState) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "viewer_screenshots";
  std::filesystem::remove_all(dir);
  options_.screenshot_dir = dir.string();
  options_.max_frames = 5;
  sim::ScenePoses poses;
  render::CameraView view;
  options_.on_frame = [&](LiveViewer& v) {
    if (v.frames() != 3) return;
    v.inject(InputEvent::key_press(kKeyF12));
    poses = v.poses();
    view = v.view();
  };
  auto viewer = open();
  ASSERT_TRUE(viewer);
  SceneRecorder recorder;
  render::FanOutFrameSink fan;
  fan.add(viewer.get(), false);
  fan.add(&recorder, false);
  run("flat.world", 10.0, *viewer, &fan);
  ASSERT_EQ(viewer->last_screenshot(), (dir / "view-0001.png").string());
  ASSERT_EQ(log_.size(), 1u);
  EXPECT_EQ(log_[0], "screenshot " + viewer->last_screenshot());
  int w = 0, h = 0;
  std::vector<std::uint8_t> shot;
  std::string error;
  ASSERT_EQ(render::read_png(viewer->last_screenshot(), &w, &h, &shot, &error), render::RenderStatus::kOk) << error;
  ASSERT_EQ(w, options_.render.width);
  ASSERT_EQ(h, options_.render.height);

  // the off-screen renderer, on its own, draws the same poses from the same view; and the scene without the rover
  auto context = render::create_offscreen_context(render::GlContextOptions{}, &error);
  ASSERT_TRUE(context) << error;
  auto renderer = render::Renderer::create(*context, options_.render, &error);
  ASSERT_TRUE(renderer) << error;
  std::vector<std::uint8_t> frame(shot.size()), background(shot.size());
  ASSERT_EQ(renderer->upload(recorder.scene_), render::RenderStatus::kOk);
  renderer->render(poses, view);
  renderer->read_rgb(frame.data());
  sim::SceneDescription empty = recorder.scene_;
  empty.objects.erase(
      std::remove_if(empty.objects.begin(), empty.objects.end(),
                     [&](const sim::SceneObject& o) { return o.body >= 0 && o.body < empty.rover_bodies; }),
      empty.objects.end());
  ASSERT_EQ(renderer->upload(empty), render::RenderStatus::kOk);
  renderer->render(poses, view);
  renderer->read_rgb(background.data());

  const std::vector<bool> a = silhouette(shot, background), b = silhouette(frame, background);
  long both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  ASSERT_GT(either, 500) << "the rover is in view";
  EXPECT_GE(static_cast<double>(both) / static_cast<double>(either), 0.95);
}

TEST_F(LiveViewerTest, TeleopKeysDriveTheRoverTheirWay) {
  for (const char key : {'w', 's'}) {
    options_.on_frame = [key](LiveViewer& v) {
      if (v.frames() != 2) return;
      for (int i = 0; i < 5; ++i) v.inject(InputEvent::key_press(key));  // half the full speed
    };
    auto viewer = open();
    ASSERT_TRUE(viewer);
    const sim::RunSummary s = run("teleop.world", 3.0, *viewer);
    if (key == 'w')
      EXPECT_GT(s.final_x, 0.15) << "forward";
    else
      EXPECT_LT(s.final_x, -0.15) << "backward";
    EXPECT_NEAR(s.final_y, 0.0, 0.05);
  }
}

TEST_F(LiveViewerTest, TheHeadsUpLineShowsWhatTheArmKeysMove) {
  std::string before, after;
  options_.on_frame = [&](LiveViewer& v) {
    if (v.frames() == 2) {
      before = v.hud();
      for (const char key : {'m', 'l'}) v.inject(InputEvent::key_press(key));  // joint mode, the second joint
    }
    if (v.frames() == 6) after = v.hud();
  };
  auto viewer = open();
  ASSERT_TRUE(viewer);
  run("teleop.world", 1.0, *viewer);
  EXPECT_NE(before.find("| teleop arm: tool"), std::string::npos) << before;
  EXPECT_NE(after.find("| teleop arm: joint 2"), std::string::npos) << after;
  std::string armless;  // a rover without an arm: the arm keys move nothing, the line says so
  options_.on_frame = [&](LiveViewer& v) {
    if (v.frames() == 3) armless = v.hud();
  };
  auto osr = open();
  ASSERT_TRUE(osr);
  run("teleop.world", 0.5, *osr, nullptr, "osr");
  EXPECT_NE(armless.find("| teleop (no arm)"), std::string::npos) << armless;
  EXPECT_EQ(armless.find("teleop arm"), std::string::npos) << armless;
}

TEST_F(LiveViewerTest, EscapeSentThroughXClosesTheWindowAndEndsTheRun) {
  options_.on_frame = [](LiveViewer& v) {
    if (v.frames() == 3) XSender(v.window_id()).key(XK_Escape);
  };
  auto viewer = open();
  ASSERT_TRUE(viewer);
  const sim::RunSummary s = run("flat.world", 20.0, *viewer);
  EXPECT_TRUE(s.interrupted);
  EXPECT_TRUE(stop_.load());
  EXPECT_GE(viewer->frames(), 3);
  EXPECT_LT(s.sim_time_s, 10.0);
}

}  // namespace
}  // namespace mobmanip::viewer
