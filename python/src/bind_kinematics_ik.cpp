// The arm's inverse kinematics: IkOptions / IkResult and solve_ik for every model (eqs. 13-14 corrected),
// the closed-form-seeded solver, the closed form (solve_pose, solve_position_pitch) and the Cartesian
// straight-line planners (continuation and search, Fig. 12).

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>
#include <string>
#include <vector>

#include "bind_kinematics.hpp"
#include "bindings.hpp"
#include "mobmanip/analytic_ik.hpp"
#include "mobmanip/cartesian_line.hpp"
#include "mobmanip/cartesian_line_search.hpp"
#include "mobmanip/ik.hpp"
#include "mobmanip/joint_chain.hpp"
#include "mobmanip/seeded_ik.hpp"

namespace mobmanip::python {

IkOptions ik_options(const IkOptions* options, const std::optional<IkTask>& task) {
  IkOptions o = options ? *options : IkOptions{};
  if (task) o.task = *task;
  return o;
}

namespace {

using Vector5 = Eigen::Matrix<double, 5, 1>;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// An IK outcome of any model, as Python sees it.
struct IkOutcome {
  IkStatus status = IkStatus::InvalidInput;
  Eigen::VectorXd q;
  int iterations = 0;
  int attempts = 0;
  double position_error = 0.0;
  double orientation_error = 0.0;
};

template <class Result>
IkOutcome outcome(const Result& r) {
  return IkOutcome{r.status, r.q, r.iterations, r.attempts, r.position_error, r.orientation_error};
}

/// \brief The target of an IK call: a Frame, a 4x4 homogeneous transform or, for IkTask.Position, a
/// position (3,). ValueError naming `name` for any other shape or a bad last row.
Frame target_arg(nb::handle target, IkTask task, const char* name) {
  if (nb::isinstance<Frame>(target)) return nb::cast<Frame>(target);
  const nb::object a = float_array(target, name);
  const std::string shape = text_of(a.attr("shape"));
  if (shape == "(3,)") {
    if (task != IkTask::Position)
      throw nb::value_error((std::string(name) +
                             ": a position (3,) is a target of IkTask.Position only; give a Frame or a 4x4 transform "
                             "for the other tasks")
                                .c_str());
    return position_target(array_arg<Eigen::Vector3d>(a, name));
  }
  if (shape != "(4, 4)")
    throw nb::value_error((std::string(name) +
                           ": expected a Frame, a 4x4 transform or (task Position) a position (3,), "
                           "got shape " +
                           shape)
                              .c_str());
  const Eigen::Matrix4d T = array_arg<Eigen::Matrix4d>(a, name);
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    throw nb::value_error((std::string(name) + ": the last row of a 4x4 transform must be 0 0 0 1").c_str());
  return Frame{T.topLeftCorner<3, 3>(), T.topRightCorner<3, 1>()};
}

/// The solutions of the closed form, as Python sees them.
struct AnalyticOutcome {
  AnalyticIkSolutions s;
  RowMatrix q() const {
    RowMatrix out(s.count, 5);
    for (int i = 0; i < s.count; ++i) out.row(i) = s.q[static_cast<std::size_t>(i)].transpose();
    return out;
  }
  std::vector<AnalyticIkBranch> branches() const {
    return std::vector<AnalyticIkBranch>(s.branch.begin(), s.branch.begin() + s.count);
  }
};

/// A planned line, as arrays.
struct LineOutcome {
  CartesianLineStatus status = CartesianLineStatus::InvalidInput;
  RowMatrix q, qd, commanded, actual;
  Eigen::VectorXd times;
  double duration = 0.0, max_deviation = 0.0, failed_at = 0.0;
  int failed_sample = -1, failed_joint = -1;
};

LineOutcome line_outcome(const CartesianLine<5>& line) {
  LineOutcome o;
  o.status = line.status;
  const Eigen::Index m = static_cast<Eigen::Index>(line.samples.size());
  o.q.resize(m, 5);
  o.qd.resize(m, 5);
  o.commanded.resize(m, 3);
  o.actual.resize(m, 3);
  o.times.resize(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const CartesianLineSample<5>& s = line.samples[static_cast<std::size_t>(k)];
    o.times[k] = s.time;
    o.q.row(k) = s.q.transpose();
    o.qd.row(k) = s.qd.transpose();
    o.commanded.row(k) = s.commanded.transpose();
    o.actual.row(k) = s.actual.transpose();
  }
  o.duration = line.duration;
  o.max_deviation = line.max_deviation;
  o.failed_at = line.failed_at;
  o.failed_sample = line.failed_sample;
  o.failed_joint = line.failed_joint;
  return o;
}

/// The joint velocity limits of a line: given (5,), or the model's own.
Vector5 line_velocity(const DhChain<5>& chain, nb::handle max_velocity) {
  if (!max_velocity.is_none()) return array_arg<Vector5>(max_velocity, "max_velocity");
  Vector5 v;
  for (int i = 0; i < 5; ++i) v[i] = chain.joint(i).max_velocity;
  if (!v.allFinite())
    throw nb::value_error("max_velocity: the chain's joint velocity limits are not finite; give max_velocity (5,)");
  return v;
}
Vector5 line_velocity(const PaperArm& arm, nb::handle max_velocity) {
  return line_velocity(arm.chain(), max_velocity);
}

/// The checked arguments of a line planner: start, goal, joint velocity limits, options.
struct LineArguments {
  template <class Model>
  LineArguments(const Model& model, nb::handle q_start, nb::handle goal_point, nb::handle max_velocity,
                const CartesianLineOptions* line_options)
      : q(joint_arg(model, q_start, "q_start")),
        goal(array_arg<Eigen::Vector3d>(goal_point, "goal")),
        velocity(line_velocity(model, max_velocity)),
        options(line_options ? *line_options : CartesianLineOptions{}) {}
  Vector5 q;
  Eigen::Vector3d goal;
  Vector5 velocity;
  CartesianLineOptions options;
};

const char* const kSolveIkDoc =
    "Iterative IK (Levenberg-Marquardt or Newton-Raphson with the pseudo-inverse, eqs. 13-14 corrected, joint "
    "limits, restarts) of `model` for `target` from the seed q0 (rad or m, shape (dof,)). target: Frame or 4x4 "
    "transform in the model's reference frame, or a position (3,) m for task Position. task: IkTask (None: "
    "options.task, IkTask.Pose by default); options: IkOptions or None. Returns an IkResult; a target beyond "
    "reach_bound() gives IkStatus.Unreachable, a non-rotation target IkStatus.InvalidInput.";

/// \brief Defines `name`(model, target, q0, task=None, options=None) -> IkResult for one model type, calling
/// solve(model, target frame, seed, options) without the GIL.
template <class Model, class Solve>
void def_ik_solver(nb::module_& m, const char* name, const char* model_name, Solve solve, const char* doc) {
  m.def(
      name,
      [solve](const Model& model, nb::handle target, nb::handle q0, std::optional<IkTask> task,
              const IkOptions* options) {
        const IkOptions o = ik_options(options, task);
        const Frame t = target_arg(target, o.task, "target");
        const auto q = joint_arg(model, q0, "q0");
        nb::gil_scoped_release release;
        return outcome(solve(model, t, q, o));
      },
      nb::arg(model_name), nb::arg("target"), nb::arg("q0"), nb::arg("task").none() = nb::none(),
      nb::arg("options").none() = nb::none(), doc);
}

template <class Model>
void def_solve_ik(nb::module_& m) {
  def_ik_solver<Model>(
      m, "solve_ik", "model",
      [](const Model& model, const Frame& t, const typename Model::JointVector& q, const IkOptions& o) {
        return solve_ik(model, t, q, o);
      },
      kSolveIkDoc);
}

template <class Model>
void def_plan_lines(nb::module_& m) {
  m.def(
      "plan_cartesian_line",
      [](const Model& model, nb::handle q_start, nb::handle goal, nb::handle max_velocity,
         const CartesianLineOptions* options) {
        const LineArguments a(model, q_start, goal, max_velocity, options);
        nb::gil_scoped_release release;
        return line_outcome(plan_cartesian_line(model, a.q, a.goal, a.velocity, a.options));
      },
      nb::arg("model"), nb::arg("q_start"), nb::arg("goal"), nb::arg("max_velocity").none() = nb::none(),
      nb::arg("options").none() = nb::none(),
      "Straight tool line (Fig. 12) from the tool position at q_start (rad, (5,), within limits) to `goal` (m, (3,), "
      "reference frame) by IK continuation, time-scaled under max_velocity (rad/s, (5,); None: the model's joint "
      "limits) and the options' tool speed and acceleration. Returns a CartesianLine.");
  m.def(
      "plan_cartesian_line_search",
      [](const Model& model, nb::handle q_start, nb::handle goal, nb::handle max_velocity,
         const CartesianLineOptions* options, const LineSearchOptions* search) {
        const LineArguments a(model, q_start, goal, max_velocity, options);
        const LineSearchOptions s = search ? *search : LineSearchOptions{};
        nb::gil_scoped_release release;
        return line_outcome(plan_cartesian_line_search(model, a.q, a.goal, a.velocity, a.options, s));
      },
      nb::arg("model"), nb::arg("q_start"), nb::arg("goal"), nb::arg("max_velocity").none() = nb::none(),
      nb::arg("options").none() = nb::none(), nb::arg("search").none() = nb::none(),
      "The same line planned by a graph search over IK solutions (the paper's arm: its closed-form branches and "
      "approach pitch; a DhChain: iterative IK candidates): a path within the limits is found whenever one exists "
      "at the sampling resolution. On failure the CartesianLine names failed_sample and failed_joint.");
}

void bind_ik_types(nb::module_& m) {
  nb::enum_<IkTask>(m, "IkTask", "What the IK matches.")
      .value("Position", IkTask::Position, "3D: tool position (eq. 14)")
      .value("PositionAxis", IkTask::PositionAxis, "5D: tool position and the direction of the tool z axis")
      .value("Pose", IkTask::Pose, "6D: tool position and orientation");
  nb::enum_<IkMethod>(m, "IkMethod", "Which iteration.")
      .value("NewtonRaphson", IkMethod::NewtonRaphson, "q -= J^+ e (SVD pseudo-inverse), no damping")
      .value("LevenbergMarquardt", IkMethod::LevenbergMarquardt, "adaptive damped least squares with a step limit");
  nb::enum_<IkStatus>(m, "IkStatus", "How an IK call ended; str() gives the library's name.")
      .value("Converged", IkStatus::Converged, "error below tolerance")
      .value("MaxIterations", IkStatus::MaxIterations, "iteration budget spent; q is the best found")
      .value("Timeout", IkStatus::Timeout, "time budget spent; q is the best found")
      .value("Unreachable", IkStatus::Unreachable, "target beyond the reach bound")
      .value("Stalled", IkStatus::Stalled, "every attempt ended in a local minimum")
      .value("InvalidInput", IkStatus::InvalidInput, "bad options or a non-rotation target")
      .def("__str__", [](IkStatus s) { return std::string(to_string(s)); });

  nb::class_<IkOptions>(m, "IkOptions", "Options of the iterative IK (defaults suit the reference arm).")
      .def(nb::init<>())
      .def_rw("task", &IkOptions::task, "IkTask (a call's `task` argument overrides it).")
      .def_rw("method", &IkOptions::method, "IkMethod.")
      .def_rw("tolerance", &IkOptions::tolerance, "m for position, rad for orientation; each active part below it.")
      .def_rw("max_iterations", &IkOptions::max_iterations, "Per attempt.")
      .def_rw("max_attempts", &IkOptions::max_attempts, "1 = no random restarts.")
      .def_rw("restart_candidates", &IkOptions::restart_candidates, "Random configurations screened per restart.")
      .def_rw("initial_damping", &IkOptions::initial_damping,
              "LM lambda at an attempt's start, relative to diag(J^T W J).")
      .def_rw("time_budget_s", &IkOptions::time_budget_s, "s of wall-clock time per call; 0 = none.")
      .def_rw("max_step", &IkOptions::max_step, "rad (or m): the largest change of one joint per iteration.")
      .def_rw("enforce_limits", &IkOptions::enforce_limits, "Clamp every iterate to the joint limits.")
      .def_prop_rw(
          "weights", [](const IkOptions& o) -> Eigen::Matrix<double, 6, 1> { return o.weights; },
          [](IkOptions& o, nb::handle w) { o.weights = array_arg<Eigen::Matrix<double, 6, 1>>(w, "weights"); },
          "Task weights (6,): rows x y z (position), then rx ry rz (orientation); >= 0.")
      .def_rw("seed", &IkOptions::seed, "Random restarts are drawn from this (same seed, same answer).");

  nb::class_<IkOutcome>(m, "IkResult", "Outcome of an IK call.")
      .def_ro("status", &IkOutcome::status, "IkStatus.")
      .def_ro("q", &IkOutcome::q, "Best joint values found (rad or m), shape (dof,).")
      .def_ro("iterations", &IkOutcome::iterations, "Total over all attempts.")
      .def_ro("attempts", &IkOutcome::attempts, "1 + restarts used.")
      .def_ro("position_error", &IkOutcome::position_error, "m, |p_target - p(q)| over the active rows.")
      .def_ro("orientation_error", &IkOutcome::orientation_error,
              "rad, orientation (or axis direction) error over the active rows; 0 for task Position.")
      .def_prop_ro(
          "error", [](const IkOutcome& r) { return std::max(r.position_error, r.orientation_error); },
          "max(position_error m, orientation_error rad): the quantity compared with the tolerance.")
      .def_prop_ro(
          "ok", [](const IkOutcome& r) { return r.status == IkStatus::Converged; }, "status == Converged.")
      .def("__repr__", [](const IkOutcome& r) {
        return "IkResult(status=" + std::string(to_string(r.status)) + ", iterations=" + std::to_string(r.iterations) +
               ", position_error=" + std::to_string(r.position_error) + ")";
      });
}

void bind_analytic(nb::module_& m) {
  nb::enum_<AnalyticIkStatus>(m, "AnalyticIkStatus", "How a closed-form IK call ended; str() gives the library's name.")
      .value("Ok", AnalyticIkStatus::Ok, "at least one solution within the limits")
      .value("OutOfLimits", AnalyticIkStatus::OutOfLimits, "reachable, but no solution within the limits")
      .value("Unreachable", AnalyticIkStatus::Unreachable, "no branch reaches the target")
      .value("InvalidInput", AnalyticIkStatus::InvalidInput, "a negative tolerance or a non-rotation target")
      .def("__str__", [](AnalyticIkStatus s) { return std::string(to_string(s)); });
  nb::class_<AnalyticIkBranch>(m, "AnalyticIkBranch", "Which of the four closed-form branches a solution is on.")
      .def_ro("shoulder_back", &AnalyticIkBranch::shoulder_back, "q1 = target azimuth + pi (reaching over the back).")
      .def_ro("elbow_up", &AnalyticIkBranch::elbow_up, "q3 < 0.")
      .def_ro("roll_flipped", &AnalyticIkBranch::roll_flipped,
              "Position-pitch form: q5 is the requested roll + pi (the same tool axis).");
  nb::class_<AnalyticOutcome>(m, "AnalyticIkSolutions", "Every closed-form solution within the joint limits (<= 4).")
      .def_prop_ro(
          "status", [](const AnalyticOutcome& o) { return o.s.status; }, "AnalyticIkStatus.")
      .def_prop_ro("q", &AnalyticOutcome::q, "Solutions (rad), shape (count, 5).")
      .def_prop_ro("branches", &AnalyticOutcome::branches, "The branch of each solution (count entries).")
      .def_prop_ro(
          "count", [](const AnalyticOutcome& o) { return o.s.count; }, "Number of solutions within the limits.")
      .def_prop_ro(
          "geometric_count", [](const AnalyticOutcome& o) { return o.s.geometric_count; },
          "Number of solutions ignoring the limits.")
      .def_prop_ro(
          "ok", [](const AnalyticOutcome& o) { return o.s.ok(); }, "status == Ok.");
  m.def(
      "solve_ik_analytic",
      [](const PaperArm& arm, nb::handle target, double tolerance, double azimuth_hint) {
        require_finite(tolerance, "tolerance");
        require_finite(azimuth_hint, "azimuth_hint");
        return AnalyticOutcome{solve_pose(arm, target_arg(target, IkTask::Pose, "target"), tolerance, azimuth_hint)};
      },
      nb::arg("arm"), nb::arg("target"), nb::arg("tolerance") = 1e-9, nb::arg("azimuth_hint") = 0.0,
      "Closed-form IK of the paper's arm for a full tool pose (Frame or 4x4, arm base frame): every solution within "
      "the limits. A 5-DOF arm reaches only poses whose tool point and axis lie in one vertical plane through the "
      "base axis (others: Unreachable). tolerance: relative consistency allowed (>= 0); azimuth_hint: q1 (rad) when "
      "the plane is free.");
  m.def(
      "solve_ik_analytic_position_pitch",
      [](const PaperArm& arm, nb::handle position, double pitch, double roll, double azimuth_hint) {
        require_finite(pitch, "pitch");
        require_finite(roll, "roll");
        require_finite(azimuth_hint, "azimuth_hint");
        return AnalyticOutcome{
            solve_position_pitch(arm, array_arg<Eigen::Vector3d>(position, "position"), pitch, roll, azimuth_hint)};
      },
      nb::arg("arm"), nb::arg("position"), nb::arg("pitch"), nb::arg("roll") = 0.0, nb::arg("azimuth_hint") = 0.0,
      "Closed-form IK for a tool position (m, (3,), arm base frame) and the tool axis' pitch (rad above the "
      "horizontal, in the vertical plane through the base axis and the target; -pi/2 = pointing down). roll: q5 of "
      "the front-shoulder solutions (rad); azimuth_hint: q1 when the target is on the base axis.");
  def_ik_solver<PaperArm>(
      m, "solve_ik_seeded", "arm",
      [](const PaperArm& arm, const Frame& t, const Vector5& q, const IkOptions& o) {
        return solve_ik_seeded(arm, t, q, o);
      },
      "solve_ik of the paper's arm started from the closed-form solution nearest q0 (fast on average); arguments and "
      "result as solve_ik.");
}

void bind_lines(nb::module_& m) {
  nb::enum_<CartesianLineStatus>(m, "CartesianLineStatus",
                                 "How planning a straight line ended (both planners); str() gives the library's name.")
      .value("Ok", CartesianLineStatus::Ok, "the whole segment was solved and time-scaled")
      .value("InvalidInput", CartesianLineStatus::InvalidInput, "bad limits or spacing, or a seed outside the limits")
      .value("IkFailed", CartesianLineStatus::IkFailed, "no IK solution at failed_at (out of reach, a singularity)")
      .value("JointJump", CartesianLineStatus::JointJump, "a joint moved more than max_joint_jump between samples")
      .value("OutOfLimits", CartesianLineStatus::OutOfLimits, "search: reachable, but not within the joint limits")
      .value("NoPath", CartesianLineStatus::NoPath, "search: no step within max_joint_jump to failed_sample")
      .def("__str__", [](CartesianLineStatus s) { return std::string(to_string(s)); });
  using LO = CartesianLineOptions;
  nb::class_<LO>(m, "CartesianLineOptions", "Options of the straight-line planners.")
      .def(nb::init<>())
      .def_rw("spacing", &LO::spacing, "m between IK samples along the line.")
      .def_rw("dt", &LO::dt, "s between output samples.")
      .def_rw("max_tool_speed", &LO::max_tool_speed, "m/s.")
      .def_rw("max_tool_acceleration", &LO::max_tool_acceleration, "m/s^2 along the line.")
      .def_rw("max_joint_jump", &LO::max_joint_jump, "rad allowed between neighbouring IK samples.")
      .def_rw("task", &LO::task, "IkTask: Position (eq. 14); PositionAxis / Pose also hold the start's axis / frame.");
  using SO = LineSearchOptions;
  nb::class_<SO>(m, "LineSearchOptions", "Options of the search in plan_cartesian_line_search.")
      .def(nb::init<>())
      .def_rw("pitch_grid", &SO::pitch_grid, "Paper's arm, position task: approach pitches per sample.")
      .def_rw("coarse_pitch_grid", &SO::coarse_pitch_grid, "A first search on this coarser grid (0 = none).")
      .def_rw("boundary_bisections", &SO::boundary_bisections, "Bisection steps locating each feasible pitch edge.")
      .def_rw("max_deviation", &SO::max_deviation, "m: a step midpoint farther than this from the line is refined.")
      .def_rw("max_subdivision", &SO::max_subdivision, "At most this many IK sub-intervals per sample interval.")
      .def_rw("random_seeds", &SO::random_seeds, "General chain: random IK starts per sample.")
      .def_rw("max_candidates", &SO::max_candidates, "General chain: candidates kept per sample.")
      .def_rw("seed", &SO::seed, "General chain: the random starts are drawn from this.");
  nb::class_<LineOutcome>(m, "CartesianLine", "A planned straight tool line, sampled at options.dt.")
      .def_ro("status", &LineOutcome::status, "CartesianLineStatus.")
      .def_ro("q", &LineOutcome::q, "Joint path (rad), shape (m, 5).")
      .def_ro("qd", &LineOutcome::qd, "Joint velocities over each next interval (rad/s), shape (m, 5).")
      .def_ro("times", &LineOutcome::times, "s from the start, shape (m,).")
      .def_ro("commanded", &LineOutcome::commanded, "The point on the line at each time (m), shape (m, 3).")
      .def_ro("actual", &LineOutcome::actual, "FK of q (m), shape (m, 3).")
      .def_ro("duration", &LineOutcome::duration, "s.")
      .def_ro("max_deviation", &LineOutcome::max_deviation, "m, largest distance of `actual` from the segment.")
      .def_ro("failed_at", &LineOutcome::failed_at, "Fraction of the segment planned before stopping (1 when Ok).")
      .def_ro("failed_sample", &LineOutcome::failed_sample, "Search: the IK sample that stopped it, else -1.")
      .def_ro("failed_joint", &LineOutcome::failed_joint, "Search: the joint (0-based) that stopped it, else -1.")
      .def_prop_ro(
          "ok", [](const LineOutcome& l) { return l.status == CartesianLineStatus::Ok; }, "status == Ok.");
  def_plan_lines<PaperArm>(m);
  def_plan_lines<DhChain<5>>(m);
}

}  // namespace

void bind_kinematics_ik(nb::module_& m) {
  bind_ik_types(m);
  def_solve_ik<PaperArm>(m);
  def_solve_ik<DhChain<5>>(m);
  def_solve_ik<JointChain>(m);
  bind_analytic(m);
  bind_lines(m);
}

}  // namespace mobmanip::python
