// mobmanip.Simulator, RoverState, RoverCommand, RoverModel, run() and the data folders.

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <csignal>

#include "bindings.hpp"
#include "mobmanip/icr.hpp"
#include "mobmanip/ik.hpp"
#include "mobmanip/render/run_frame_sink.hpp"
#include "mobmanip/render/run_replays.hpp"
#include "mobmanip/render/sensor_camera_renderer.hpp"
#include "mobmanip/sim/output_file.hpp"
#include "mobmanip/sim/package_path.hpp"
#include "mobmanip/sim/run.hpp"
#include "mobmanip/sim/world.hpp"
#include "simulator.hpp"

namespace mobmanip::python {

namespace {

using Vector6 = Eigen::Matrix<double, kWheelCount, 1>;

sim::ArmVector arm_vector(const Eigen::VectorXd& v, const char* name) {
  if (v.size() > sim::kMaxArmJoints)
    throw nb::value_error(
        (std::string(name) + ": " + std::to_string(v.size()) + " values, at most " + std::to_string(sim::kMaxArmJoints))
            .c_str());
  return sim::ArmVector(v);
}

// the fields given (not None, not null) of a command, checked
void set_fields(sim::RoverCommand& c, nb::handle wheel_rate, nb::handle steer, nb::handle arm_q, nb::handle arm_qd) {
  if (wheel_rate.is_valid() && !wheel_rate.is_none())
    c.wheel_rate = array_of(array_arg<Vector6>(wheel_rate, "wheel_rate"));
  if (steer.is_valid() && !steer.is_none()) c.steer = array_of(array_arg<Vector6>(steer, "steer"));
  if (arm_q.is_valid() && !arm_q.is_none()) c.arm_q = arm_vector(array_arg<Eigen::VectorXd>(arm_q, "arm_q"), "arm_q");
  if (arm_qd.is_valid() && !arm_qd.is_none())
    c.arm_qd = arm_vector(array_arg<Eigen::VectorXd>(arm_qd, "arm_qd"), "arm_qd");
}

void bind_state(nb::module_& m) {
  using S = sim::RoverState;
  nb::class_<S> state(m, "RoverState",
                      "The simulator's own state of the rover (exact: ground truth; what its sensors measure is "
                      "Simulator.sensors). World frame: x forward at "
                      "spawn, y left, z up; m, s, rad. Arrays are copies. Wheels are numbered as Table 2, index = "
                      "number - 1.");
  state.def_ro("time", &S::time, "s since the start.")
      .def_prop_ro(
          "position", [](const S& s) -> Eigen::Vector3d { return s.body.translation; },
          "Body (base_link) origin, m, world (3,).")
      .def_prop_ro(
          "rotation", [](const S& s) -> Eigen::Matrix3d { return s.body.rotation; },
          "Body orientation, body -> world (3x3).")
      .def_prop_ro(
          "body", [](const S& s) { return s.body; }, "Body pose as a Frame.")
      .def_prop_ro(
          "rpy", [](const S& s) { return Eigen::Vector3d(s.roll, s.pitch, s.yaw); },
          "Z-Y-X Euler angles (roll, pitch, yaw) of the body, rad (3,).")
      .def_ro("roll", &S::roll, "rad")
      .def_ro("pitch", &S::pitch, "rad")
      .def_ro("yaw", &S::yaw, "rad")
      .def_ro("linear_velocity", &S::linear_velocity, "m/s, body origin, world (3,).")
      .def_ro("angular_velocity", &S::angular_velocity, "rad/s, world (3,).")
      .def_prop_ro(
          "wheel_rate", [](const S& s) { return column(s.wheel_rate); }, "rad/s, measured (6,).")
      .def_prop_ro(
          "wheel_angle", [](const S& s) { return column(s.wheel_angle); }, "rad, accumulated spin (6,).")
      .def_prop_ro(
          "steer", [](const S& s) { return column(s.steer); }, "rad, steering angles, 0 for fixed wheels (6,).")
      .def_prop_ro(
          "rocker", [](const S& s) { return column(s.rocker); }, "rad, rocker joint angles (left, right).")
      .def_prop_ro(
          "bogie", [](const S& s) { return column(s.bogie); }, "rad, bogie joint angles (left, right).")
      .def_prop_ro(
          "arm_q", [](const S& s) -> Eigen::VectorXd { return s.arm_q; }, "rad, one per arm joint.")
      .def_ro("tool", &S::tool, "m, tool point, world (3,).")
      .def_prop_ro(
          "wheel_centre", [](const S& s) { return rows(s.wheel_centre); }, "m, world (6x3).")
      .def_prop_ro(
          "wheel_contact",
          [](const S& s) {
            Eigen::Matrix<bool, kWheelCount, 1> c;
            for (int i = 0; i < kWheelCount; ++i) c[i] = s.wheel_contact[static_cast<std::size_t>(i)];
            return c;
          },
          "Whether each wheel touched something in the last 0.1 s (6,).")
      .def_prop_ro(
          "wheel_ground", [](const S& s) { return rows(s.wheel_ground); },
          "m, world: each wheel's last contact point, or the point below its centre (6x3).")
      .def_ro("com", &S::com, "m, whole-rover centre of mass, world (3,).")
      .def_ro("contacts", &S::contacts, "Contact points this step.")
      .def_ro("has_soil", &S::has_soil, "The world has soft soil (<soil>, docs/terramechanics.md).")
      .def_prop_ro(
          "wheel_sinkage", [](const S& s) { return column(s.wheel_sinkage); },
          "m, each wheel's sinkage below the undisturbed soil surface, 0 off soil or not touching (6,).")
      .def_prop_ro(
          "wheel_slip", [](const S& s) { return column(s.wheel_slip); },
          "Each wheel's longitudinal slip on soil, (r w - v) / max(|r w|, |v|), 0 off soil (6,).")
      .def_prop_ro(
          "wheel_soil_force", [](const S& s) { return column(s.wheel_soil_force); },
          "N, the soil's normal force on each wheel, 0 off soil (6,).");
  def_state_loads(state);
}

void bind_command(nb::module_& m) {
  using C = sim::RoverCommand;
  nb::class_<C>(m, "RoverCommand",
                "Actuator targets, held until the next command: wheel rates (rad/s, positive drives forward), "
                "steering angles (rad, ignored for the fixed middle wheels), arm joint targets (rad; empty keeps "
                "the arm's targets) and their feed-forward rates (rad/s; empty for none).")
      .def(
          "__init__",
          [](C* self, nb::handle wheel_rate, nb::handle steer, nb::handle arm_q, nb::handle arm_qd) {
            C c;
            set_fields(c, wheel_rate, steer, arm_q, arm_qd);
            new (self) C(c);
          },
          nb::arg("wheel_rate").none() = nb::none(), nb::arg("steer").none() = nb::none(),
          nb::arg("arm_q").none() = nb::none(), nb::arg("arm_qd").none() = nb::none())
      .def_prop_rw(
          "wheel_rate", [](const C& c) { return column(c.wheel_rate); },
          [](C& c, nb::handle v) { set_fields(c, v, {}, {}, {}); }, "rad/s (6,).")
      .def_prop_rw(
          "steer", [](const C& c) { return column(c.steer); }, [](C& c, nb::handle v) { set_fields(c, {}, v, {}, {}); },
          "rad (6,).")
      .def_prop_rw(
          "arm_q", [](const C& c) -> Eigen::VectorXd { return c.arm_q; },
          [](C& c, nb::handle v) { set_fields(c, {}, {}, v, {}); }, "rad, one per arm joint or empty.")
      .def_prop_rw(
          "arm_qd", [](const C& c) -> Eigen::VectorXd { return c.arm_qd; },
          [](C& c, nb::handle v) { set_fields(c, {}, {}, {}, v); }, "rad/s, as many as arm_q or empty.");
}

void bind_model(nb::module_& m) {
  using R = sim::RoverModel;
  nb::class_<R>(m, "RoverModel", "The rover as loaded from its URDF (read-only here).")
      .def_ro("urdf_path", &R::urdf_path)
      .def_prop_ro("arm_dof", &R::arm_dof, "The arm's joint count (0: no arm).")
      .def_prop_ro("arm_joint_names",
                   [](const R& r) {
                     std::vector<std::string> names;
                     for (int j : r.arm_joints) names.push_back(r.joints[static_cast<std::size_t>(j)].name);
                     return names;
                   })
      .def_prop_ro("link_names",
                   [](const R& r) {
                     std::vector<std::string> names;
                     for (const auto& l : r.links) names.push_back(l.name);
                     return names;
                   })
      .def_prop_ro("joint_names",
                   [](const R& r) {
                     std::vector<std::string> names;
                     for (const auto& j : r.joints) names.push_back(j.name);
                     return names;
                   })
      .def_ro("arm_base", &R::arm_base, "Arm DH frame 0 in the body frame.")
      .def_prop_ro(
          "arm",
          [](const R& r) -> std::optional<DhChain<5>> {
            return r.arm_dof() == 5 ? std::optional(r.arm) : std::nullopt;
          },
          "The arm as a DhChain (Table 1 form), None without an arm.")
      .def_ro("arm_closed_form", &R::arm_closed_form,
              "The arm's PaperArmParameters when it has the paper arm's closed forms, else None.")
      .def_ro("geometry", &R::geometry, "a, b, c, wheel radii and steering limits (RockerBogieGeometry).")
      .def_ro("total_mass", &R::total_mass, "kg.");
}

std::vector<std::pair<std::string, std::string>> override_list(const nb::dict& overrides) {
  std::vector<std::pair<std::string, std::string>> out;
  for (auto [key, value] : overrides) {
    if (!nb::isinstance<nb::str>(key)) throw nb::type_error("overrides: keys must be str");
    std::string text;
    if (nb::isinstance<nb::bool_>(value)) {
      text = nb::cast<bool>(value) ? "1" : "0";
    } else if (nb::isinstance<nb::float_>(value) || nb::isinstance<nb::int_>(value) || nb::isinstance<nb::str>(value)) {
      text = text_of(value);
    } else {
      nb::object seq = nb::module_::import_("builtins").attr("list")(value);  // a list key: "x,y,z"
      for (auto item : seq) text += (text.empty() ? "" : ",") + text_of(item);
    }
    out.emplace_back(text_of(key), text);
  }
  return out;
}

void def_simulator_queries(nb::class_<Simulator>& simulator);

void bind_simulator(nb::module_& m) {
  nb::class_<Simulator> simulator(
      m, "Simulator",
      "A world and a rover in ODE, stepped from Python. The world file is looked up as rover_sim "
      "--world does (as given, ./worlds/, the package's worlds). `controller`: \"mission\" runs "
      "the world's <mission>; None leaves the actuators to set_command(); an object with "
      "update(state, command) (or a callable f(state) -> RoverCommand | None) is called at the "
      "control rate. `overrides` are rover_sim's --set KEY=VALUE pairs.");
  simulator
      .def(
          "__init__",
          [](Simulator* self, const std::string& world, std::optional<std::string> rover, std::optional<long long> seed,
             std::optional<double> dt, std::optional<double> duration, const nb::dict& overrides,
             nb::object controller) {
            SimulatorSpec spec;
            spec.world = world;
            spec.rover = rover.value_or("");
            if (seed && *seed < 0) throw nb::value_error(("seed: must be >= 0, not " + std::to_string(*seed)).c_str());
            spec.seed = seed.value_or(-1);
            if (dt) require_finite(*dt, "dt");
            if (dt && *dt <= 0.0) throw nb::value_error("dt: must be > 0");
            spec.dt = dt.value_or(-1.0);
            if (duration) require_finite(*duration, "duration");
            spec.duration = duration.value_or(-1.0);
            spec.overrides = override_list(overrides);
            new (self) Simulator(std::move(spec), std::move(controller));
          },
          nb::arg("world"), nb::arg("rover") = nb::none(), nb::arg("seed") = nb::none(), nb::arg("dt") = nb::none(),
          nb::arg("duration") = nb::none(), nb::arg("overrides") = nb::dict(), nb::arg("controller").none() = "mission")
      .def(
          "reset", [](Simulator& s, std::optional<long long> seed) { s.reset(seed.value_or(-1)); },
          nb::arg("seed") = nb::none(),
          "Rebuilds the world at t = 0 (with `seed` if given; the random rocks follow it).")
      .def(
          "step",
          [](Simulator& s, long n) {
            if (n < 0) throw nb::value_error(("n: must be >= 0, not " + std::to_string(n)).c_str());
            // in chunks, so that Ctrl-C (KeyboardInterrupt) ends a long call within a chunk's work
            constexpr long kChunk = 2000;
            long taken = 0;
            while (taken < n) {
              const long want = std::min(kChunk, n - taken);
              long got = 0;
              if (s.releases_gil()) {
                nb::gil_scoped_release release;
                got = s.step(want);
              } else {
                got = s.step(want);
              }
              taken += got;
              if (got < want) break;
              if (PyErr_CheckSignals() != 0) throw nb::python_error();
            }
            return taken;
          },
          nb::arg("n") = 1,
          "Advances n physics steps (the controller at its rate); returns the steps taken (fewer when the "
          "controller finishes). Ctrl-C raises KeyboardInterrupt between chunks of 2000 steps.")
      .def_prop_ro("state", &Simulator::state, nb::rv_policy::copy, "The RoverState now (a copy).")
      .def_prop_ro("command", &Simulator::command, nb::rv_policy::copy, "The command held now (a copy).")
      .def_prop_ro(
          "sensors", [](const Simulator& s) { return s.simulation().sensors(); }, nb::rv_policy::copy,
          "The SensorReadings now (a copy): the world's <sensors>, noisy and sampled at their rates.")
      .def(
          "set_command",
          [](Simulator& s, std::optional<sim::RoverCommand> command, nb::handle wheel_rate, nb::handle steer,
             nb::handle arm_q, nb::handle arm_qd) {
            sim::RoverCommand c = command ? *command : s.command();
            if (!arm_q.is_none() && arm_qd.is_none()) c.arm_qd.resize(0);  // new targets without rates
            set_fields(c, wheel_rate, steer, arm_q, arm_qd);
            s.set_command(c);
          },
          nb::arg("command") = nb::none(), nb::kw_only(), nb::arg("wheel_rate").none() = nb::none(),
          nb::arg("steer").none() = nb::none(), nb::arg("arm_q").none() = nb::none(),
          nb::arg("arm_qd").none() = nb::none(),
          "Sets the actuator targets (a RoverCommand, and / or fields by keyword; others keep their values).");
  def_simulator_queries(simulator);
}

// what a Simulator tells about itself: clock, world, model, terrain, goals
void def_simulator_queries(nb::class_<Simulator>& simulator) {
  simulator
      .def_prop_ro(
          "time", [](const Simulator& s) { return s.state().time; }, "s")
      .def_prop_ro(
          "dt", [](const Simulator& s) { return s.simulation().dt(); }, "s, the physics step")
      .def_prop_ro("steps", [](const Simulator& s) { return s.simulation().steps(); })
      .def_prop_ro("seed", &Simulator::seed)
      .def_prop_ro(
          "duration", [](const Simulator& s) { return s.world().duration; }, "s, the world's run length")
      .def_prop_ro(
          "control_rate", [](const Simulator& s) { return s.world().rover.control_rate; }, "Hz")
      .def_prop_ro("world_path", &Simulator::world_path)
      .def_prop_ro("world_name", [](const Simulator& s) { return s.world().name; })
      .def_prop_ro(
          "model", [](const Simulator& s) { return s.simulation().model(); }, nb::rv_policy::copy,
          "The RoverModel as simulated (after overrides).")
      .def_prop_ro("finished", &Simulator::finished, "True once the controller has nothing left to do.")
      .def(
          "finite", [](const Simulator& s) { return s.simulation().finite(); },
          "True while every body's pose and velocity is finite.")
      .def(
          "terrain_height",
          [](const Simulator& s, double x, double y) {
            require_finite(x, "x");
            require_finite(y, "y");
            return s.simulation().terrain_height(x, y);
          },
          nb::arg("x"), nb::arg("y"), "Height of the terrain (ground, heightfields; not obstacles) at (x, y), m.")
      .def(
          "goals",
          [](const Simulator& s) {
            nb::list out;
            for (const auto& g : s.goals()) {
              nb::dict d;
              d["name"] = g.name;
              d["reached"] = g.reached;
              d["error_m"] = g.error_m;
              out.append(d);
            }
            return out;
          },
          "The mission's goals so far: [{name, reached, error_m}].");
}

struct RunArgs {
  std::string world, rover, telemetry, summary, frames, video, replay, replay_html, sensors_out, camera = "chase";
  long long seed = -1;
  double dt = -1.0, duration = -1.0, fps = 30.0;
  int width = 640, height = 480;
  bool progress = false;
};

std::atomic<bool> g_interrupt{false};
extern "C" void on_interrupt(int) {
  g_interrupt.store(true);
}

// SIGINT sets the run's interrupt flag while the run holds no GIL (Python's own handler could not run):
// installed for the run on the main thread, Python's handler restored after it
class InterruptScope {
 public:
  InterruptScope() {
    nb::object threading = nb::module_::import_("threading");
    main_ = threading.attr("current_thread")().is(threading.attr("main_thread")());
    g_interrupt.store(false);
    if (main_) previous_ = std::signal(SIGINT, on_interrupt);
  }
  ~InterruptScope() {
    if (main_) std::signal(SIGINT, previous_);
  }
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  bool main_ = false;
  void (*previous_)(int) = SIG_DFL;
};

// the replay page's viewer script: the package's data (a wheel carries it), else the build tree's bundle
std::string web_viewer_script() {
#ifdef MOBMANIP_WEB_VIEWER_BUILD_FILE
  return render::load_web_viewer_script({MOBMANIP_WEB_VIEWER_BUILD_FILE}, "replay_html");
#else
  return render::load_web_viewer_script({}, "replay_html");
#endif
}

std::string run(const RunArgs& a, const nb::dict& overrides, nb::object controller) {
  sim::RunOptions opt;
  opt.world_path = find_world_or_raise(a.world);
  opt.rover = a.rover;
  opt.overrides = override_list(overrides);
  opt.seed = a.seed;
  opt.dt = a.dt;
  opt.duration = a.duration;
  opt.telemetry_path = a.telemetry;
  opt.summary_path = a.summary;
  opt.sensors_out_dir = a.sensors_out;
  opt.progress = a.progress;
  opt.fps = a.fps;
  sim::FrameOutputOptions frames;
  frames.frames_dir = a.frames;
  frames.video_path = a.video;
  frames.fps = static_cast<int>(a.fps);
  frames.width = a.width;
  frames.height = a.height;
  frames.camera = a.camera;
  sim::select_world_camera(opt.world_path, frames);
  std::unique_ptr<render::RunFrameSink> sink;
  render::FanOutFrameSink fan;
  if (frames.enabled()) {
    sim::prepare_output_folder(frames.frames_dir, "frames");
    if (!frames.video_path.empty()) sim::prepare_output_parent(frames.video_path, "video");
    sink = std::make_unique<render::RunFrameSink>(frames, "mobmanip");
    fan.add(sink.get(), true);
  }
  // the replay file is opened now (a bad path fails before the run) and written at its end, also after a
  // failure midway
  std::unique_ptr<render::RunReplays> replays;
  if (!a.replay.empty() || !a.replay_html.empty()) {
    std::string viewer = a.replay_html.empty() ? std::string() : web_viewer_script();
    replays = std::make_unique<render::RunReplays>(a.replay, "replay", a.replay_html, "replay_html", std::move(viewer),
                                                   opt.world_path.substr(opt.world_path.find_last_of('/') + 1), a.fps);
    fan.add(replays->sink(), false);
  }
  if (!fan.empty()) opt.frame_sink = &fan;
  render::SensorCameraRenderer cameras;  // the world's <camera> sensors (begun only when it has any)
  opt.camera_renderer = &cameras;
  std::unique_ptr<PythonController> python;
  if (!controller.is_none()) {  // Python code runs in the loop: its own signal handling applies
    python = std::make_unique<PythonController>(controller);
    opt.controller = python.get();
    return sim::summary_json(sim::run_simulation(opt));
  }
  opt.interrupt = &g_interrupt;
  std::string summary;
  {
    InterruptScope scope;
    nb::gil_scoped_release release;
    summary = sim::summary_json(sim::run_simulation(opt));
  }
  if (g_interrupt.load()) {  // the outputs are written (interrupted: true); then the interrupt
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw nb::python_error();
  }
  return summary;
}

// what the controllers of the Python package need from the library, on the simulator's own types
void bind_control(nb::module_& m) {
  m.def(
      "drive_command",
      [](const sim::RoverModel& model, double speed, double curvature) {
        require_finite(speed, "speed");
        require_finite(curvature, "curvature");
        const WheelCommand w = icr_steering(RockerBogieModel(model.geometry), curvature, speed);
        sim::RoverCommand c;
        for (int i = 0; i < kWheelCount; ++i) {
          c.wheel_rate[static_cast<std::size_t>(i)] = w.rate[static_cast<std::size_t>(i)];
          c.steer[static_cast<std::size_t>(i)] = w.steering[static_cast<std::size_t>(i)];
        }
        return c;
      },
      nb::arg("model"), nb::arg("speed"), nb::arg("curvature"),
      "The wheel rates and steering angles that drive the body's reference point at `speed` (m/s, forward "
      "positive) on a circle of `curvature` (1/m, left positive): the ICR steering of all four corner wheels "
      "(Ackermann, eqs. 11-12) through the inverse wheel model (eqs. 7-10) of the rover's geometry. The arm "
      "fields are left empty (the arm keeps its targets).");
  m.def(
      "arm_ik_world",
      [](const sim::RoverModel& model, const sim::RoverState& state, nb::handle world_point, nb::handle seed) {
        if (model.arm_dof() != 5) throw nb::value_error("model: this rover has no 5-joint arm");
        const auto p = array_arg<Eigen::Vector3d>(world_point, "world_point");
        const auto q0 = array_arg<DhChain<5>::JointVector>(seed, "seed");
        const Frame base = state.body * model.arm_base;  // arm DH frame 0 in the world, as measured
        IkOptions o;
        o.task = IkTask::Position;
        o.tolerance = 1e-5;
        o.max_attempts = 20;
        const auto r = solve_ik(model.arm, position_target(base.rotation.transpose() * (p - base.translation)), q0, o);
        return std::make_pair(Eigen::VectorXd(r.q), r.ok());
      },
      nb::arg("model"), nb::arg("state"), nb::arg("world_point"), nb::arg("seed"),
      "Arm joints (5,) that put the tool point on `world_point` (m, world) with the body where `state` measures "
      "it: the position IK (eq. 14, damped, joint limits, restarts) in the arm's DH frame 0. Returns (q, "
      "converged); q is the best found when it did not converge.");
}

}  // namespace

void bind_sim(nb::module_& m) {
  bind_state(m);
  bind_command(m);
  bind_model(m);
  bind_simulator(m);
  bind_control(m);
  m.def(
      "_run",
      [](const std::string& world, std::optional<std::string> rover, std::optional<long long> seed,
         std::optional<double> dt, std::optional<double> duration, const nb::dict& overrides, nb::object controller,
         std::optional<std::string> telemetry, std::optional<std::string> summary, std::optional<std::string> frames,
         std::optional<std::string> video, std::optional<std::string> replay, std::optional<std::string> sensors_out,
         double fps, int width, int height, const std::string& camera, bool progress,
         std::optional<std::string> replay_html) {
        RunArgs a;
        a.world = world;
        a.rover = rover.value_or("");
        if (seed && *seed < 0) throw nb::value_error(("seed: must be >= 0, not " + std::to_string(*seed)).c_str());
        a.seed = seed.value_or(-1);
        if (dt) require_finite(*dt, "dt");
        a.dt = dt.value_or(-1.0);
        if (duration) require_finite(*duration, "duration");
        a.duration = duration.value_or(-1.0);
        a.telemetry = telemetry.value_or("");
        a.summary = summary.value_or("");
        a.frames = frames.value_or("");
        a.video = video.value_or("");
        a.replay = replay.value_or("");
        a.replay_html = replay_html.value_or("");
        a.sensors_out = sensors_out.value_or("");
        require_finite(fps, "fps");
        if (fps <= 0.0 || fps > 1000.0) throw nb::value_error("fps: must be in (0, 1000]");
        if (width < 16 || height < 16 || width > 8192 || height > 8192)
          throw nb::value_error("width, height: must be within 16..8192 pixels");
        a.fps = fps;
        a.width = width;
        a.height = height;
        a.camera = camera;
        a.progress = progress;
        return run(a, overrides, std::move(controller));
      },
      nb::arg("world"), nb::arg("rover") = nb::none(), nb::arg("seed") = nb::none(), nb::arg("dt") = nb::none(),
      nb::arg("duration") = nb::none(), nb::arg("overrides") = nb::dict(), nb::arg("controller").none() = nb::none(),
      nb::arg("telemetry") = nb::none(), nb::arg("summary") = nb::none(), nb::arg("frames") = nb::none(),
      nb::arg("video") = nb::none(), nb::arg("replay") = nb::none(), nb::arg("sensors_out") = nb::none(),
      nb::arg("fps") = 30.0, nb::arg("width") = 640, nb::arg("height") = 480, nb::arg("camera") = "chase",
      nb::arg("progress") = false, nb::arg("replay_html") = nb::none(),
      "One whole run as rover_sim does it; returns the summary JSON text (mobmanip.run parses it).");
  m.def(
      "find_world", [](const std::string& name) { return find_world_or_raise(name); }, nb::arg("name"),
      "The world file a name stands for (as given, ./worlds/, the data folders); FileNotFoundError if none.");
  m.def("data_directories", &sim::data_directories, "The folders searched for worlds, rovers and meshes, in order.");
  m.def("add_data_directory", &sim::add_data_directory, nb::arg("folder"),
        "Adds a data folder, searched after $MOBMANIP_DATA_DIR.");
  m.def("rover_presets", &sim::rover_presets, "The rover presets the data folders hold (paper, osr, ...).");
  m.def("_parameters_json", &sim::world_parameters_json, "The --set parameter schema as JSON text.");
}

}  // namespace mobmanip::python
