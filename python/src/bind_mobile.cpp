// The mobile base: the six-wheel rocker-bogie geometry and model (Table 2), the inverse and forward wheel
// kinematics (eqs. 7-10, corrected), the ICR of the arc to a goal and its Ackermann steering (eqs. 11-12,
// corrected), point turns, and the force-angle tip-over stability measure.

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <array>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "mobmanip/icr.hpp"
#include "mobmanip/rocker_bogie.hpp"
#include "mobmanip/stability.hpp"

namespace mobmanip::python {

nb::object float_array(nb::handle value, const char* name);  // bind_kinematics.cpp

namespace {

using Vector6 = Eigen::Matrix<double, kWheelCount, 1>;
using Wheels2 = Eigen::Matrix<double, kWheelCount, 2, Eigen::RowMajor>;
using Bools6 = Eigen::Matrix<bool, kWheelCount, 1>;
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// The wheels whose bit is set in `mask`, as booleans (6,).
Bools6 mask_bools(std::uint8_t mask) {
  Bools6 b;
  for (int i = 0; i < kWheelCount; ++i) b[i] = ((mask >> i) & 1u) != 0;
  return b;
}

/// Wheel index (0-based, Table 2 numbering minus one); IndexError otherwise.
int wheel_index(int index) {
  if (index < 0 || index >= kWheelCount)
    throw nb::index_error(("index: " + std::to_string(index) + " is not a wheel index 0..5").c_str());
  return index;
}

void bind_geometry(nb::module_& m) {
  using G = RockerBogieGeometry;
  nb::class_<G>(m, "RockerBogieGeometry",
                "The six-wheel platform (Table 2 / Fig. 5). Body frame: origin at the reference point between the "
                "middle wheels, x forward, y left, z up; wheels numbered as Table 2 (1 front-left .. 6 front-right) "
                "at index number - 1. Units m and rad.")
      .def(nb::init<>(), "The reference platform (a = c = 0.40 m, b = 0.70 m, r = 0.1 m, steering +-1.2 rad).")
      .def_rw("a", &G::a, "m, reference point to the front axle along x.")
      .def_rw("c", &G::c, "m, reference point to the rear axle along x.")
      .def_rw("b", &G::b, "m, track: distance between the left and right wheel centres.")
      .def_prop_rw(
          "wheel_radius", [](const G& g) -> Vector6 { return column(g.wheel_radius); },
          [](G& g, nb::handle v) { g.wheel_radius = array_of(array_arg<Vector6>(v, "wheel_radius")); },
          "m, shape (6,).")
      .def_prop_rw(
          "steerable",
          [](const G& g) -> Bools6 {
            Bools6 b;
            for (int i = 0; i < kWheelCount; ++i) b[i] = g.steerable[static_cast<std::size_t>(i)];
            return b;
          },
          [](G& g, nb::handle v) {
            const Vector6 b = array_arg<Vector6>(v, "steerable");
            for (int i = 0; i < kWheelCount; ++i) g.steerable[static_cast<std::size_t>(i)] = b[i] != 0.0;
          },
          "Which wheels steer, bool (6,) (wheels 1, 3, 4, 6 by default).")
      .def_rw("steer_min", &G::steer_min, "rad, lower steering limit of each steerable wheel.")
      .def_rw("steer_max", &G::steer_max, "rad, upper steering limit of each steerable wheel.")
      .def(
          "wheel_position",
          [](const G& g, int index) -> Eigen::Vector2d { return g.wheel_position(wheel_index(index)); },
          nb::arg("index"), "Body-frame (x, y) of wheel `index` (0-based), m.")
      .def("__repr__", [](const G& g) {
        return "RockerBogieGeometry(a=" + std::to_string(g.a) + ", b=" + std::to_string(g.b) +
               ", c=" + std::to_string(g.c) + ")";
      });

  nb::class_<RockerBogieModel>(m, "RockerBogieModel",
                               "The wheel model of a geometry (Table 2's wheel positions, the constant normal matrix "
                               "of the odometry least squares).")
      .def(nb::init<const RockerBogieGeometry&>(), nb::arg("geometry") = RockerBogieGeometry{},
           "From a geometry (default: the reference platform).")
      .def_prop_ro(
          "geometry", [](const RockerBogieModel& md) { return md.geometry(); }, "The geometry (a copy).")
      .def_prop_ro("valid", &RockerBogieModel::valid,
                   "False when the geometry describes no platform (a, b, c, radii not positive and finite, or "
                   "steer_min >= steer_max): the models then report InvalidInput / NaN.")
      .def_prop_ro(
          "wheel_positions",
          [](const RockerBogieModel& md) -> Wheels2 {
            Wheels2 p;
            for (int i = 0; i < kWheelCount; ++i) p.row(i) = md.position(i).transpose();
            return p;
          },
          "Body-frame (x, y) of the six wheels, m, shape (6, 2).")
      .def_prop_ro("reach", &RockerBogieModel::reach, "m, the largest distance of a wheel from the reference point.")
      .def(
          "table2_alpha",
          [](const RockerBogieModel& md, int index) { return table2_alpha(md.geometry(), wheel_index(index)); },
          nb::arg("index"), "Table 2's alpha_i (rad): the polar angle of wheel `index` (0-based) in the body frame.")
      .def(
          "table2_beta",
          [](const RockerBogieModel& md, int index, double gamma) {
            require_finite(gamma, "gamma");
            return table2_beta(md.geometry(), wheel_index(index), gamma);
          },
          nb::arg("index"), nb::arg("gamma"),
          "Table 2's beta_i (rad) of wheel `index` (0-based) at steering angle gamma (rad).");
}

void bind_wheels(nb::module_& m) {
  nb::enum_<WheelStatus>(m, "WheelStatus", "How a wheel inverse call ended; str() gives the library's name.")
      .value("Ok", WheelStatus::Ok, "every wheel rolls without sliding, every angle within limits")
      .value("InvalidInput", WheelStatus::InvalidInput, "an invalid geometry")
      .value("FixedWheelSlides", WheelStatus::FixedWheelSlides, "a fixed middle wheel would slide (vy != 0)")
      .value("SteeringSaturated", WheelStatus::SteeringSaturated, "a steering angle was clamped at a limit")
      .def("__str__", [](WheelStatus s) { return std::string(to_string(s)); });
  nb::class_<WheelCommand>(m, "WheelCommand", "Steering angles and wheel rates of the six wheels (Table 2 order).")
      .def_ro("status", &WheelCommand::status, "WheelStatus.")
      .def_prop_ro(
          "steering", [](const WheelCommand& c) -> Vector6 { return column(c.steering); },
          "rad, gamma_i from body x to the rolling direction (counter-clockwise), shape (6,); 0 for fixed wheels.")
      .def_prop_ro(
          "rate", [](const WheelCommand& c) -> Vector6 { return column(c.rate); },
          "rad/s, phi_dot_i (positive rolls the contact along (cos gamma_i, sin gamma_i)), shape (6,).")
      .def_prop_ro(
          "saturated", [](const WheelCommand& c) -> Bools6 { return mask_bools(c.saturated_mask); },
          "bool (6,): the wheels whose steering was clamped at a limit.")
      .def_prop_ro(
          "sliding", [](const WheelCommand& c) -> Bools6 { return mask_bools(c.sliding_mask); },
          "bool (6,): the fixed wheels that would slide sideways.")
      .def_ro("saturated_mask", &WheelCommand::saturated_mask, "Bit i set: wheel i + 1 saturated.")
      .def_ro("sliding_mask", &WheelCommand::sliding_mask, "Bit i set: wheel i + 1 slides.")
      .def_prop_ro("ok", &WheelCommand::ok, "status == Ok.");
  nb::class_<WheelOdometry>(m, "WheelOdometry", "Result of the forward (odometry) wheel model.")
      .def_ro("twist", &WheelOdometry::twist, "Body twist (vx m/s, vy m/s, omega rad/s), shape (3,).")
      .def_prop_ro(
          "slip",
          [](const WheelOdometry& o) -> Wheels2 {
            Wheels2 s;
            for (int i = 0; i < kWheelCount; ++i) s.row(i) = o.slip[static_cast<std::size_t>(i)].transpose();
            return s;
          },
          "m/s, contact slip of each wheel in its own axes (rolling, lateral), shape (6, 2).")
      .def_ro("slip_rms", &WheelOdometry::slip_rms, "m/s, sqrt(sum |slip_i|^2 / 6); 0 for consistent wheel data.");

  m.def(
      "wheel_commands_from_twist",
      [](const RockerBogieModel& model, nb::handle twist) {
        return wheel_commands_from_twist(model, array_arg<Eigen::Vector3d>(twist, "twist"));
      },
      nb::arg("model"), nb::arg("twist"),
      "Inverse wheel kinematics (eqs. 7-8, corrected): steering angles and wheel rates realising the body twist "
      "(vx m/s, vy m/s, omega rad/s) of the reference point, body frame. Each steerable wheel points along its "
      "contact velocity; the middle wheels are fixed.");
  m.def(
      "wheel_commands_from_world_twist",
      [](const RockerBogieModel& model, nb::handle xi_dot, double theta) {
        require_finite(theta, "theta");
        return wheel_commands_from_world_twist(model, array_arg<Eigen::Vector3d>(xi_dot, "xi_dot"), theta);
      },
      nb::arg("model"), nb::arg("xi_dot"), nb::arg("theta"),
      "wheel_commands_from_twist for the world-frame rate xi_dot = (x_dot m/s, y_dot m/s, theta_dot rad/s) at "
      "heading theta (rad): the body twist R(theta) xi_dot of eq. 9.");
  m.def(
      "twist_from_wheels",
      [](const RockerBogieModel& model, nb::handle steering, nb::handle rate) {
        return twist_from_wheels(model, array_of(array_arg<Vector6>(steering, "steering")),
                                 array_of(array_arg<Vector6>(rate, "rate")));
      },
      nb::arg("model"), nb::arg("steering"), nb::arg("rate"),
      "Forward wheel kinematics (odometry, eq. 10 corrected): the body twist that best explains (least squares over "
      "the rolling and no-sliding rows) the steering angles (rad, (6,)) and wheel rates (rad/s, (6,)), with the "
      "slip left over.");
  m.def(
      "twist_from_wheels",
      [](const RockerBogieModel& model, const WheelCommand& c) { return twist_from_wheels(model, c); },
      nb::arg("model"), nb::arg("command"), "twist_from_wheels of a WheelCommand's steering and rate.");
  m.def(
      "body_twist_from_world",
      [](nb::handle xi_dot, double theta) -> Eigen::Vector3d {
        require_finite(theta, "theta");
        return body_twist_from_world(array_arg<Eigen::Vector3d>(xi_dot, "xi_dot"), theta);
      },
      nb::arg("xi_dot"), nb::arg("theta"),
      "Body twist R(theta) xi_dot (eq. 9) of the world-frame rate (x_dot, y_dot, theta_dot) at heading theta (rad).");
  m.def(
      "world_twist_from_body",
      [](nb::handle twist, double theta) -> Eigen::Vector3d {
        require_finite(theta, "theta");
        return world_twist_from_body(array_arg<Eigen::Vector3d>(twist, "twist"), theta);
      },
      nb::arg("twist"), nb::arg("theta"), "World-frame rate R(theta)^T twist (eq. 9 inverted) at heading theta (rad).");
}

void bind_icr(nb::module_& m) {
  nb::enum_<IcrStatus>(m, "IcrStatus", "How an ICR solve ended; str() gives the library's name.")
      .value("Arc", IcrStatus::Arc, "goal ahead, off the heading line: turn |psi| < pi")
      .value("Straight", IcrStatus::Straight, "goal ahead on the heading line: zero curvature")
      .value("GoalBehind", IcrStatus::GoalBehind, "goal beside or behind: the forward arc turns |psi| >= pi")
      .value("BehindOnLine", IcrStatus::BehindOnLine, "goal behind on the heading line: no forward arc")
      .value("AtGoal", IcrStatus::AtGoal, "goal within the tolerance of the position")
      .value("InvalidInput", IcrStatus::InvalidInput, "a negative tolerance")
      .def("__str__", [](IcrStatus s) { return std::string(to_string(s)); });
  nb::class_<IcrOptions>(m, "IcrOptions", "Tolerances of solve_icr.")
      .def(nb::init<>())
      .def_rw("goal_tolerance", &IcrOptions::goal_tolerance, "m: closer goals are AtGoal.")
      .def_rw("straight_tolerance", &IcrOptions::straight_tolerance,
              "|dy| / distance below which the goal counts as on the heading line.");
  nb::class_<IcrSolution>(m, "IcrSolution", "The circle through the pose and the goal, tangent to the heading.")
      .def_ro("status", &IcrSolution::status, "IcrStatus.")
      .def_ro("centre", &IcrSolution::centre, "m, world (h, k), shape (2,); NaN without a finite centre.")
      .def_ro("radius", &IcrSolution::radius, "m, signed (> 0 turning left); inf when straight.")
      .def_ro("curvature", &IcrSolution::curvature, "1/m, signed, 1 / radius (0 when straight).")
      .def_ro("turn_angle", &IcrSolution::turn_angle, "rad, heading change driving forward to the goal.")
      .def_ro("arc_length", &IcrSolution::arc_length, "m, forward path length (inf for BehindOnLine).")
      .def_ro("reverse_arc_length", &IcrSolution::reverse_arc_length, "m, path length driving backwards.")
      .def_prop_ro("ok", &IcrSolution::ok, "Arc, Straight or GoalBehind.");
  m.def(
      "solve_icr",
      [](nb::handle pose, nb::handle goal, const IcrOptions* options) {
        return solve_icr(array_arg<Eigen::Vector3d>(pose, "pose"), array_arg<Eigen::Vector2d>(goal, "goal"),
                         options ? *options : IcrOptions{});
      },
      nb::arg("pose"), nb::arg("goal"), nb::arg("options").none() = nb::none(),
      "The ICR (eqs. 11-12, corrected M4) of the arc from pose (x1 m, y1 m, theta rad; world) to goal (x2, y2) m, "
      "tangent to the heading: kappa = 2 dy / (dx^2 + dy^2) with the goal (dx, dy) in body axes.");
  m.def(
      "icr_steering",
      [](const RockerBogieModel& model, double curvature, double speed) {
        require_finite(curvature, "curvature");
        require_finite(speed, "speed");
        return icr_steering(model, curvature, speed);
      },
      nb::arg("model"), nb::arg("curvature"), nb::arg("speed"),
      "Ackermann steering of all four steerable wheels for a path of curvature (1/m, > 0 left) at speed (m/s of the "
      "reference point): each wheel's rolling direction is perpendicular to its line to the ICR (0, 1/curvature) "
      "(body frame), tan gamma_i = x_i / (R - y_i).");
  m.def(
      "icr_steering",
      [](const RockerBogieModel& model, const IcrSolution& icr, double speed) {
        require_finite(speed, "speed");
        return icr_steering(model, icr, speed);
      },
      nb::arg("model"), nb::arg("icr"), nb::arg("speed"),
      "icr_steering for a solved ICR (its curvature); AtGoal / BehindOnLine / InvalidInput give InvalidInput.");
  m.def(
      "point_turn",
      [](const RockerBogieModel& model, double omega) {
        require_finite(omega, "omega");
        return point_turn(model, omega);
      },
      nb::arg("model"), nb::arg("omega"),
      "Spin in place about the reference point at yaw rate omega (rad/s, > 0 left): each steerable wheel "
      "perpendicular to its position.");
}

/// A stability result, with the edges as a list.
struct StabilityOutcome {
  StabilityResult r;
  std::vector<StabilityEdge> edges() const {
    return std::vector<StabilityEdge>(r.edges.begin(), r.edges.begin() + r.edge_count);
  }
};

void bind_stability(nb::module_& m) {
  nb::enum_<StabilityStatus>(m, "StabilityStatus", "How a stability evaluation ended; str() gives the library's name.")
      .value("Ok", StabilityStatus::Ok, "the contacts span a polygon; the measure is valid")
      .value("DegenerateSupport", StabilityStatus::DegenerateSupport, "fewer than three non-collinear contacts")
      .value("ZeroForce", StabilityStatus::ZeroForce, "the net force about some edge vanishes")
      .value("InvalidInput", StabilityStatus::InvalidInput, "a non-positive mass")
      .def("__str__", [](StabilityStatus s) { return std::string(to_string(s)); });
  nb::class_<StabilityEdge>(m, "StabilityEdge", "One tip-over axis of the support polygon (world frame).")
      .def_ro("from_index", &StabilityEdge::from, "Index into the contacts of the edge's first point.")
      .def_ro("to_index", &StabilityEdge::to, "Index of its second point (counter-clockwise next).")
      .def_ro("axis", &StabilityEdge::axis, "a_i, unit (3,).")
      .def_ro("normal", &StabilityEdge::normal, "l_i (m, (3,)): shortest vector from the COM to the axis.")
      .def_ro("force_angle", &StabilityEdge::force_angle, "rad, theta_i; < 0 when the force line passes outside.")
      .def_ro("distance", &StabilityEdge::distance, "m, |d_i| from the axis to the force line.")
      .def_ro("measure", &StabilityEdge::measure, "beta_i = theta_i |d_i| |f_i|, N m rad.");
  nb::class_<StabilityOutcome>(m, "StabilityResult", "Force-angle stability of a robot on its contacts.")
      .def_prop_ro(
          "status", [](const StabilityOutcome& o) { return o.r.status; }, "StabilityStatus.")
      .def_prop_ro("edges", &StabilityOutcome::edges, "The hull's edges, counter-clockwise seen from above.")
      .def_prop_ro(
          "min_measure", [](const StabilityOutcome& o) { return o.r.min_measure; },
          "beta = min_i beta_i (N m rad); < 0: tipping over.")
      .def_prop_ro(
          "min_force_angle", [](const StabilityOutcome& o) { return o.r.min_force_angle; }, "rad, min_i theta_i.")
      .def_prop_ro(
          "weakest_edge", [](const StabilityOutcome& o) { return o.r.weakest_edge; },
          "Index into edges of the minimum beta_i (-1 when not Ok).")
      .def_prop_ro(
          "ok", [](const StabilityOutcome& o) { return o.r.ok(); }, "status == Ok.")
      .def_prop_ro(
          "tipping", [](const StabilityOutcome& o) { return o.r.tipping(); }, "ok and min_measure < 0.");
  m.def(
      "force_angle_stability",
      [](nb::handle contacts, nb::handle com, double mass, nb::handle gravity, nb::handle extra_force,
         nb::handle extra_moment) {
        const nb::object a = float_array(contacts, "contacts");
        const std::string shape = text_of(a.attr("shape"));
        if (nb::cast<int>(a.attr("ndim")) != 2 || nb::cast<int>(a.attr("shape")[1]) != 3)
          throw nb::value_error(("contacts: expected shape (k, 3), got shape " + shape).c_str());
        const Points p = array_arg<Points>(a, "contacts");
        if (p.rows() > kMaxContacts)
          throw nb::value_error(
              ("contacts: " + std::to_string(p.rows()) + " points, at most " + std::to_string(kMaxContacts)).c_str());
        require_finite(mass, "mass");
        std::array<Eigen::Vector3d, kMaxContacts> c{};
        for (Eigen::Index i = 0; i < p.rows(); ++i) c[static_cast<std::size_t>(i)] = p.row(i).transpose();
        const MassPoint mp{mass, array_arg<Eigen::Vector3d>(com, "com")};
        return StabilityOutcome{force_angle_stability(c.data(), static_cast<int>(p.rows()), mp,
                                                      array_arg<Eigen::Vector3d>(gravity, "gravity"),
                                                      array_arg<Eigen::Vector3d>(extra_force, "extra_force"),
                                                      array_arg<Eigen::Vector3d>(extra_moment, "extra_moment"))};
      },
      nb::arg("contacts"), nb::arg("com"), nb::arg("mass"),
      nb::arg("gravity") = Eigen::Vector3d(0.0, 0.0, -9.81).eval(),
      nb::arg("extra_force") = Eigen::Vector3d::Zero().eval(), nb::arg("extra_moment") = Eigen::Vector3d::Zero().eval(),
      "Force-angle tip-over stability (Papadopoulos & Rey): contacts (k, 3) m (k <= 16, any order; their convex hull "
      "seen from +z), the centre of mass com (3,) m and the total mass (kg, > 0), gravity (3,) m/s^2, an extra force "
      "(N) at the COM and an extra moment (N m) about it, all world frame. Per edge: theta_i = angle between the "
      "force part f_i and the axis normal l_i, beta_i = theta_i |d_i| |f_i|; beta = min_i beta_i.");
}

}  // namespace

void bind_mobile(nb::module_& m) {
  bind_geometry(m);
  bind_wheels(m);
  bind_icr(m);
  bind_stability(m);
}

}  // namespace mobmanip::python
