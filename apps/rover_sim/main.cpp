// rover_sim: the command line of docs/simulator.md. Parses arguments, wires the simulator (and the renderer
// when it is built), writes the outputs. All the logic is in mobmanip_sim.

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mobmanip/sim/error.hpp"
#include "mobmanip/sim/number_text.hpp"
#include "mobmanip/sim/output_file.hpp"
#include "mobmanip/sim/package_path.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/world.hpp"

#if MOBMANIP_HAVE_RENDER
#include "mobmanip/render/run_frame_sink.hpp"
#include "mobmanip/render/run_replays.hpp"
#include "mobmanip/render/sensor_camera_renderer.hpp"
#endif

#if MOBMANIP_HAVE_VIEWER
#include "mobmanip/viewer/live_viewer.hpp"
#endif

#ifndef MOBMANIP_HAVE_VIEWER
#define MOBMANIP_HAVE_VIEWER 0
#endif

#ifndef MOBMANIP_HAVE_WEB_VIEWER
#define MOBMANIP_HAVE_WEB_VIEWER 0
#endif

#ifndef MOBMANIP_VERSION
#define MOBMANIP_VERSION "unknown"
#endif

namespace {

using mobmanip::sim::InputError;
using mobmanip::sim::OutputError;

std::atomic<bool> g_interrupt{false};
volatile std::sig_atomic_t g_signal = 0;
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};  // Ctrl-C, schedulers and `timeout`, a closed terminal

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  g_interrupt.store(true);
  for (int s : kStopSignals) std::signal(s, SIG_DFL);  // a second signal kills
}

const char* kUsage =
    "usage: rover_sim --world PATH|NAME [options]\n"
    "\n"
    "Simulates the rocker-bogie mobile manipulator in an ODE world and writes telemetry and a summary.\n"
    "\n"
    "  --world PATH|NAME     world file; a bare name (stairs or stairs.world) is looked up as given, then\n"
    "                        in ./worlds/, then in the installed share/mobmanip/worlds/\n"
    "  --duration S          simulated seconds (default: the world's duration)\n"
    "  --seed N              seed of the random parts of the world (rock placement; a heightfield's noise\n"
    "                        has its own seed: --set terrain.seed=N)\n"
    "  --dt S                physics step (default: the world's, usually 0.001)\n"
    "  --summary FILE.json   write the run summary (default: print it on stdout)\n"
    "  --telemetry FILE.csv  write telemetry rows at the world's telemetry rate\n"
    "  --sensors-out DIR     write each <lidar>'s scans, as taken, to DIR/NAME.scan, and each sensor\n"
    "                        <camera>'s images to DIR/NAME/NNNNNN.png and NNNNNN_depth.png (docs/simulator.md)\n"
    "  --frames DIR          write PNG frames            (needs the renderer)\n"
    "  --video FILE.mp4      write a video through ffmpeg (needs the renderer)\n"
    "  --replay FILE.glb     write the run as one glTF 2.0 binary any glTF viewer plays (needs the renderer)\n"
    "  --replay-html FILE.html  write the run as one self-contained web page that plays it, with a plot of\n"
    "                        pitch, roll and stability margin (needs the renderer and the web viewer)\n"
    "  --fps N               frames (and replay keys) per simulated second (default 30)\n"
    "  --width W --height H  frame size in pixels (default 640x480, which renders in real time on one core)\n"
    "  --camera NAME         chase (default), side, top, or a <camera name> of the world file\n"
    "  --view                show the run live in a window (1280x720 unless --width / --height; keys and\n"
    "                        mouse: docs/viewer.md, Live viewer); without a display: exit 2\n"
    "  --view-speed X        simulated seconds per wall second in the window (default 1: real time;\n"
    "                        0: as fast as possible)\n"
    "  --view-paused         start the window paused (p resumes, n steps one frame)\n"
    "  --view-scale S        draw S times the window's size, shown enlarged (0.25 .. 1, default 1): for a\n"
    "                        software rasteriser that cannot fill the window at 30 frames per second\n"
    "  --view-quality Q      fast (default: one-tap shadows, no edge filter, 30 fps at 1280x720 on two\n"
    "                        cores with a software rasteriser) or full (the off-screen frames' quality)\n"
    "  --view-frames N       close the window, ending the run, after N frames\n"
    "  --screenshots DIR     where the window's screenshot key (F12) writes view-NNNN.png (default .)\n"
    "  --set KEY=VALUE       override a world or rover parameter (repeatable); --set help lists the keys\n"
    "                        with units, defaults and ranges (--set help --json: the same as JSON)\n"
    "  --rover PATH|PRESET   the rover instead of the world's: a URDF (with its <mobmanip_rover> roles) or\n"
    "                        a preset name (paper, osr, ...: urdf/NAME.urdf in the data folders)\n"
    "  --quiet               no progress line and no closing message\n"
    "  --help, --version\n"
    "\n"
    "Outputs are written under a temporary name (FILE.part) and renamed when complete; missing folders are\n"
    "created. Ctrl-C, SIGTERM or SIGHUP end the run cleanly: outcome timeout with \"interrupted\": true, every\n"
    "output written, exit 128 + the signal number; a second signal kills.\n"
    "A wheel bench world (<wheel_bench>, e.g. wheel_bench.world) runs the single-wheel soil bench instead\n"
    "of a rover: one telemetry row per slip point; the options that draw, drive or replace a rover are refused.\n"
    "World files: docs/world-format.md; the simulator: docs/simulator.md.\n"
    "\n"
    "exit status: 0 the run finished (whatever its outcome), 1 the simulation failed (diverged, internal\n"
    "error, an output that could not be written), 2 bad input (the message names the option or FILE:LINE),\n"
    "128 + N interrupted by signal N (outputs complete).\n";

struct Args {
  mobmanip::sim::RunOptions run;
  mobmanip::sim::FrameOutputOptions render;
  std::string replay_path;       // --replay FILE.glb
  std::string replay_html_path;  // --replay-html FILE.html
  std::string world;
  bool quiet = false;
  bool size_given = false;  // --width or --height
  // --view and its options
  bool view = false, view_paused = false, view_full_quality = false;
  double view_speed = 1.0, view_scale = 1.0;
  long view_frames = 0;
  std::string screenshots = ".";
  std::vector<std::string> rover_options;  // the options given that need a rover (kRoverOptions)
};

// the options that draw, drive, sense or replace the rover: a wheel bench world refuses them
const char* const kRoverOptions[] = {"--rover",       "--sensors-out", "--frames",     "--video",      "--replay",
                                     "--replay-html", "--fps",         "--width",      "--height",     "--camera",
                                     "--view",        "--view-paused", "--view-speed", "--view-scale", "--view-quality",
                                     "--view-frames", "--screenshots"};

void note_rover_option(Args& a, const std::string& option) {
  for (const char* o : kRoverOptions)
    if (option == o) a.rover_options.push_back(option);
}

double parse_number(const std::string& option, const std::string& v, double lo, double hi) {
  double x = 0.0;
  if (!mobmanip::sim::parse_finite(v, x)) throw InputError("option " + option + ": bad number '" + v + "'");
  if (x < lo || x > hi) {
    char range[96];
    std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
    throw InputError("option " + option + ": " + v + " is out of range " + range);
  }
  return x;
}

long parse_integer(const std::string& option, const std::string& v, long lo, long hi) {
  long long x = 0;
  if (!mobmanip::sim::parse_whole(v, x)) throw InputError("option " + option + ": bad integer '" + v + "'");
  if (x < lo || x > hi)
    throw InputError("option " + option + ": " + v + " is out of range [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return static_cast<long>(x);
}

int to_int(long x) {
  return static_cast<int>(x);
}

// the options that take a value: name and what the value does
struct ValueOption {
  const char* name;
  void (*apply)(Args& a, const std::string& option, const std::string& value);
};
const ValueOption kValueOptions[] = {
    {"--world",
     [](Args& a, const std::string& o, const std::string& v) {
       if (v.empty()) throw InputError("option " + o + ": needs a file name");
       a.world = v;
     }},
    {"--duration",
     [](Args& a, const std::string& o, const std::string& v) { a.run.duration = parse_number(o, v, 0.0, 1e7); }},
    {"--seed", [](Args& a, const std::string& o,
                  const std::string& v) { a.run.seed = parse_integer(o, v, 0, std::numeric_limits<int>::max()); }},
    {"--dt", [](Args& a, const std::string& o,
                const std::string& v) { a.run.dt = parse_number(o, v, mobmanip::sim::kMinDt, mobmanip::sim::kMaxDt); }},
    {"--rover",
     [](Args& a, const std::string& o, const std::string& v) {
       if (v.empty()) throw InputError("option " + o + ": needs a URDF path or a preset name");
       a.run.rover = v;  // looked up with the world (runner: find_rover_urdf)
     }},
    {"--summary", [](Args& a, const std::string&, const std::string& v) { a.run.summary_path = v; }},
    {"--telemetry", [](Args& a, const std::string&, const std::string& v) { a.run.telemetry_path = v; }},
    {"--sensors-out",
     [](Args& a, const std::string& o, const std::string& v) {
       if (v.empty()) throw InputError("option " + o + ": needs a folder");
       a.run.sensors_out_dir = v;
     }},
    {"--frames", [](Args& a, const std::string&, const std::string& v) { a.render.frames_dir = v; }},
    {"--video", [](Args& a, const std::string&, const std::string& v) { a.render.video_path = v; }},
    {"--replay",
     [](Args& a, const std::string& o, const std::string& v) {
       if (v.empty()) throw InputError("option " + o + ": needs a file name");
       a.replay_path = v;
     }},
    {"--replay-html",
     [](Args& a, const std::string& o, const std::string& v) {
       if (v.empty()) throw InputError("option " + o + ": needs a file name");
       a.replay_html_path = v;
     }},
    {"--fps",
     [](Args& a, const std::string& o, const std::string& v) { a.render.fps = to_int(parse_integer(o, v, 1, 1000)); }},
    {"--width",
     [](Args& a, const std::string& o, const std::string& v) {
       a.render.width = to_int(parse_integer(o, v, 16, 8192));
       a.size_given = true;
     }},
    {"--height",
     [](Args& a, const std::string& o, const std::string& v) {
       a.render.height = to_int(parse_integer(o, v, 16, 8192));
       a.size_given = true;
     }},
    {"--view-speed",
     [](Args& a, const std::string& o, const std::string& v) {
       a.view_speed = parse_number(o, v, 0.0, 8.0);
       if (a.view_speed > 0.0 && a.view_speed < 1.0 / 16.0)
         throw InputError("option " + o + ": " + v + " is below 1/16 (0 means as fast as possible)");
     }},
    {"--view-scale",
     [](Args& a, const std::string& o, const std::string& v) { a.view_scale = parse_number(o, v, 0.25, 1.0); }},
    {"--view-quality",
     [](Args& a, const std::string& o, const std::string& v) {
       if (v != "fast" && v != "full") throw InputError("option " + o + ": '" + v + "' is not fast or full");
       a.view_full_quality = v == "full";
     }},
    {"--view-frames",
     [](Args& a, const std::string& o, const std::string& v) { a.view_frames = parse_integer(o, v, 1, 1000000000); }},
    {"--screenshots",
     [](Args& a, const std::string& o, const std::string& v) {
       if (v.empty()) throw InputError("option " + o + ": needs a folder");
       a.screenshots = v;
     }},
    {"--camera",
     [](Args& a, const std::string& o, const std::string& v) {
       if (v.empty()) throw InputError("option " + o + ": needs a camera name");
       a.render.camera = v;  // a built-in one, or a <camera> of the world: checked once the world is found
     }},
    {"--set",
     [](Args& a, const std::string& o, const std::string& v) {
       const auto eq = v.find('=');
       if (eq == std::string::npos || eq == 0)
         throw InputError("option " + o + ": expected KEY=VALUE, got '" + v + "'");
       a.run.overrides.emplace_back(v.substr(0, eq), v.substr(eq + 1));
     }},
};

// "--name=value" -> ("--name", "value", true); anything else -> (arg, "", false)
bool split_inline(const std::string& arg, std::string& option, std::string& value) {
  option = arg;
  const auto eq = arg.find('=');
  if (arg.rfind("--", 0) != 0 || eq == std::string::npos) return false;
  option = arg.substr(0, eq);
  value = arg.substr(eq + 1);
  return true;
}

// returns false when the program should exit 0 right away (--help, --version, --set help)
bool parse_args(int argc, char** argv, Args& a) {
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string opt, value;
    const bool has_inline = split_inline(args[i], opt, value);
    if (opt == "--help" || opt == "-h") {
      std::fputs(kUsage, stdout);
      return false;
    }
    if (opt == "--version") {
      std::printf("rover_sim (mobmanip) %s\n", MOBMANIP_VERSION);
      return false;
    }
    if (opt == "--quiet" || opt == "-q") {
      a.quiet = true;
      continue;
    }
    note_rover_option(a, opt);
    if (opt == "--view" || opt == "--view-paused") {
      a.view = true;
      a.view_paused = a.view_paused || opt == "--view-paused";
      continue;
    }
    const ValueOption* spec = nullptr;
    for (const auto& o : kValueOptions)
      if (opt == o.name) spec = &o;
    if (!spec) throw InputError("unknown option '" + args[i] + "' (see --help)");
    if (!has_inline && i + 1 >= args.size()) throw InputError("option " + opt + ": needs a value");
    if (!has_inline) value = args[++i];
    if (opt == "--set" && value == "help") {  // the parameter schema, as text or (--set help --json) JSON
      const bool json = i + 1 < args.size() && args[i + 1] == "--json";
      std::fputs((json ? mobmanip::sim::world_parameters_json() : mobmanip::sim::world_parameters_text()).c_str(),
                 stdout);
      return false;
    }
    spec->apply(a, opt, value);
  }
  if (a.world.empty()) throw InputError("option --world: required (see --help)");
  return true;
}

// the outputs' folders exist and take files before the run starts: a bad path is bad input (exit 2)
void prepare_outputs(const Args& a) {
  mobmanip::sim::prepare_output_folder(a.render.frames_dir, "--frames");
  if (!a.render.video_path.empty()) mobmanip::sim::prepare_output_parent(a.render.video_path, "--video");
}

// What receives the run's frames: the renderer's writer (--frames, --video) and the replay (--replay,
// --replay-html: one ReplayWriter builds the .glb both write), through one fan-out; the summary's
// frames_written counts the rendered frames only.
struct FrameSinks {
#if MOBMANIP_HAVE_RENDER
  // opened now: a bad path is exit 2 before the run
  std::unique_ptr<mobmanip::render::RunReplays> replays;
  std::unique_ptr<mobmanip::render::RunFrameSink> frames;
  mobmanip::render::FanOutFrameSink fan;
  mobmanip::render::SensorCameraRenderer cameras;  // the world's <camera> sensors (begun by the run when it has any)
#endif
#if MOBMANIP_HAVE_VIEWER
  std::unique_ptr<mobmanip::viewer::LiveViewer> viewer;
#endif
};

#if MOBMANIP_HAVE_RENDER
// The replay page's viewer script: web/mobmanip-replay.js in the data folders, else in the build tree
std::string load_web_viewer() {
#if MOBMANIP_HAVE_WEB_VIEWER
  return mobmanip::render::load_web_viewer_script({MOBMANIP_WEB_VIEWER_BUILD_FILE}, "option --replay-html");
#else
  throw InputError(
      "option --replay-html: this rover_sim was built without the web viewer (node and npm were "
      "not found when it was configured, or MOBMANIP_BUILD_WEB_VIEWER is off)");
#endif
}

void make_replays(Args& a, FrameSinks& s) {
  if (a.replay_path.empty() && a.replay_html_path.empty()) return;
  std::string viewer = a.replay_html_path.empty() ? std::string() : load_web_viewer();
  s.replays = std::make_unique<mobmanip::render::RunReplays>(
      a.replay_path, "--replay", a.replay_html_path, "--replay-html", std::move(viewer),
      a.run.world_path.substr(a.run.world_path.find_last_of('/') + 1), a.render.fps);
  s.fan.add(s.replays->sink(), false);
}
#endif

// --view: the window opens now (no display: exit 2 before the run); it paces the run and feeds teleop keys
void make_viewer(Args& a, FrameSinks& s) {
  if (!a.view) return;
#if MOBMANIP_HAVE_VIEWER
  mobmanip::viewer::LiveViewerOptions o;
  if (a.size_given) {
    o.render.width = a.render.width;
    o.render.height = a.render.height;
  }
  o.camera = a.render.camera;
  o.world_cameras = mobmanip::sim::load_world(a.run.world_path).cameras;
  o.title = "rover_sim " + a.run.world_path.substr(a.run.world_path.find_last_of('/') + 1);
  o.screenshot_dir = a.screenshots;
  o.stop = &g_interrupt;
  o.max_frames = a.view_frames;
  o.paused = a.view_paused;
  o.real_time = a.view_speed > 0.0;
  o.time_scale = a.view_speed > 0.0 ? a.view_speed : 1.0;
  o.render_scale = a.view_scale;
  if (a.view_full_quality) o.full_quality();
  std::string error;
  s.viewer = mobmanip::viewer::LiveViewer::open(o, &error);
  if (!s.viewer) throw InputError("--view: " + error);
  s.fan.add(s.viewer.get(), false);
  a.run.teleop_device = &s.viewer->teleop_device();
#else
  (void)s;
  throw InputError("--view: this rover_sim was built without the viewer (Xlib, libx11-dev, was not found)");
#endif
}

void make_frame_sinks(Args& a, FrameSinks& s) {
  make_viewer(a, s);
#if MOBMANIP_HAVE_RENDER
  if (a.render.enabled()) {
    s.frames = std::make_unique<mobmanip::render::RunFrameSink>(a.render, "rover_sim");
    s.fan.add(s.frames.get(), true);
  }
  make_replays(a, s);
  if (!s.fan.empty()) a.run.frame_sink = &s.fan;
  a.run.camera_renderer = &s.cameras;
#else
  (void)s;
  const char* option = !a.render.frames_dir.empty()   ? "--frames"
                       : !a.render.video_path.empty() ? "--video"
                       : !a.replay_path.empty()       ? "--replay"
                       : !a.replay_html_path.empty()  ? "--replay-html"
                                                      : nullptr;
  if (option)
    throw InputError(std::string("option ") + option +
                     ": this rover_sim was built without the renderer (mobmanip_render)");
#endif
}

// the summary on stdout, checked: a full disk or a closed pipe is an error, not a silent exit 0
void print_summary(const std::string& text) {
  errno = 0;
  if (std::fputs(text.c_str(), stdout) < 0 || std::fflush(stdout) != 0)
    throw OutputError(std::string("stdout: cannot write the summary: ") + std::strerror(errno ? errno : EIO));
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  try {
    if (!parse_args(argc, argv, a)) return 0;
    const std::string found = mobmanip::sim::find_world(a.world, "option --world");
    a.run.world_path = found;
    mobmanip::sim::check_world_options(found, a.rover_options);
    mobmanip::sim::select_world_camera(found, a.render);
    a.run.progress = !a.quiet;
    a.run.interrupt = &g_interrupt;
    a.run.fps = a.render.fps;
    FrameSinks sinks;
    make_frame_sinks(a, sinks);
    prepare_outputs(a);
    for (int sig : kStopSignals) std::signal(sig, on_stop_signal);
    const mobmanip::sim::RunSummary s = mobmanip::sim::run_simulation(a.run);
    if (a.run.summary_path.empty()) print_summary(mobmanip::sim::summary_json(s));
#if MOBMANIP_HAVE_VIEWER
    if (sinks.viewer && !a.quiet) std::fprintf(stderr, "rover_sim: --view: %s\n", sinks.viewer->stats_line().c_str());
#endif
    if (!a.quiet && s.wheel_bench)
      std::fprintf(stderr, "rover_sim: %s: %s after %.2f s simulated, %zu of %zu slip points%s%s\n", s.world.c_str(),
                   mobmanip::sim::outcome_name(s.outcome), s.sim_time_s, s.wheel_bench->points.size(),
                   s.wheel_bench->points_planned, a.run.summary_path.empty() ? "" : ", summary ",
                   a.run.summary_path.c_str());
    else if (!a.quiet)
      std::fprintf(stderr,
                   "rover_sim: %s: %s after %.2f s simulated, %.2f m driven%s%s\n"
                   "rover_sim: %ld steps, real-time factor %.1f (wall) %.1f (cpu); per step %.1f us: collide %.1f, "
                   "solve %.1f, %.1f contacts\n",
                   s.world.c_str(), mobmanip::sim::outcome_name(s.outcome), s.sim_time_s, s.distance_m,
                   a.run.summary_path.empty() ? "" : ", summary ", a.run.summary_path.c_str(), s.steps,
                   s.real_time_factor, s.cpu_real_time_factor, s.mean_step_us, s.mean_collide_us, s.mean_solve_us,
                   s.mean_contacts);
    if (s.interrupted && g_signal != 0) return 128 + g_signal;
    return s.outcome == mobmanip::sim::Outcome::Diverged ? 1 : 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "rover_sim: %s\n", e.what());
    return 2;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "rover_sim: cannot write an output: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rover_sim: internal error: %s\n", e.what());
    return 1;
  }
}
