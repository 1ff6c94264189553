// The arm's kinematic models: the joint-type and status enumerations, DhJoint / DhChain (Table 1 form),
// ChainJoint / JointChain (URDF form, 1..7 joints), PaperArmParameters / PaperArm (closed forms), each with
// FK and Jacobians. IK and straight lines: bind_kinematics_ik.cpp; batched forms: bind_kinematics_batch.cpp.

#include "bind_kinematics.hpp"

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <limits>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "mobmanip/joint_chain.hpp"
#include "mobmanip/paper_arm.hpp"

namespace mobmanip::python {

void bind_kinematics_ik(nb::module_& m);     // bind_kinematics_ik.cpp
void bind_kinematics_batch(nb::module_& m);  // bind_kinematics_batch.cpp

using Vector5 = Eigen::Matrix<double, 5, 1>;

/// `value` as a float64 numpy array (numpy.asarray); TypeError "NAME: expected numbers, got TYPE" otherwise.
nb::object float_array(nb::handle value, const char* name) {
  try {
    return nb::module_::import_("numpy").attr("asarray")(value, nb::arg("dtype") = "float64");
  } catch (nb::python_error&) {
    throw nb::type_error(
        (std::string(name) + ": expected numbers, got " + text_of(value.type().attr("__name__"))).c_str());
  }
}

/// q of a five-joint model (PaperArm, DhChain): shape (5,), finite.
Vector5 joint_arg(const PaperArm&, nb::handle q, const char* name) {
  return array_arg<Vector5>(q, name);
}
Vector5 joint_arg(const DhChain<5>&, nb::handle q, const char* name) {
  return array_arg<Vector5>(q, name);
}
/// q of a JointChain: shape (dof,), finite.
JointChain::JointVector joint_arg(const JointChain& chain, nb::handle q, const char* name) {
  const Eigen::VectorXd v = array_arg<Eigen::VectorXd>(q, name);
  if (v.size() != chain.dof())
    throw nb::value_error((std::string(name) + ": expected shape (" + std::to_string(chain.dof()) +
                           ",) for a chain of " + std::to_string(chain.dof()) + " joints, got shape (" +
                           std::to_string(v.size()) + ",)")
                              .c_str());
  return v;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// \brief Joint limits or velocities of `value` as T: array_arg's type and shape checks, but +-inf allowed
/// (an unlimited joint); NaN still raises ValueError naming NAME.
template <typename T>
T limits_arg(nb::handle value, const char* name) {
  const nb::object a = float_array(value, name);
  const nb::module_ np = nb::module_::import_("numpy");
  (void)array_arg<T>(np.attr("where")(np.attr("isinf")(a), 0.0, a), name);  // shape and NaN; infinities pass
  return nb::cast<T>(a);
}

/// ValueError "NAME: not a number" for NaN (limits may be infinite).
void require_number(double v, const std::string& name) {
  if (std::isnan(v)) throw nb::value_error((name + ": not a number (nan)").c_str());
}

/// Checks a DH row: finite theta, d, a, alpha; limits not NaN with lower <= upper; positive max_velocity.
void check_dh_joint(const DhJoint& j, const std::string& name) {
  require_finite(j.theta, (name + ".theta").c_str());
  require_finite(j.d, (name + ".d").c_str());
  require_finite(j.a, (name + ".a").c_str());
  require_finite(j.alpha, (name + ".alpha").c_str());
  require_number(j.lower, name + ".lower");
  require_number(j.upper, name + ".upper");
  if (j.lower > j.upper)
    throw nb::value_error(
        (name + ": lower limit " + std::to_string(j.lower) + " is above the upper limit " + std::to_string(j.upper))
            .c_str());
  if (!(j.max_velocity > 0.0))
    throw nb::value_error((name + ".max_velocity: " + std::to_string(j.max_velocity) + " is not positive").c_str());
}

/// An Eigen vector as a std::array of the same length.
template <std::size_t N>
std::array<double, N> to_array(const Eigen::Matrix<double, static_cast<int>(N), 1>& v) {
  std::array<double, N> a{};
  for (std::size_t i = 0; i < N; ++i) a[i] = v[static_cast<Eigen::Index>(i)];
  return a;
}
template <std::size_t N>
Eigen::Matrix<double, static_cast<int>(N), 1> to_vector(const std::array<double, N>& a) {
  return Eigen::Map<const Eigen::Matrix<double, static_cast<int>(N), 1>>(a.data());
}

/// The joint count of a model (compile-time or dof()).
int dof_of(const DhChain<5>&) {
  return 5;
}
int dof_of(const PaperArm&) {
  return 5;
}
int dof_of(const JointChain& c) {
  return c.dof();
}

/// The geometric Jacobian (6 x dof) of `model` at the joint values `q` (checked).
template <class Model>
Eigen::MatrixXd jacobian_at(const Model& model, nb::handle q) {
  Frame pose;
  typename Model::Jacobian J;
  model.pose_and_jacobian(joint_arg(model, q, "q"), pose, J);
  return J;
}

/// FK, Jacobians, limits and reach of a model class: the same Python interface for every model.
template <class Model, class Class>
void def_model_interface(Class& c) {
  c.def_prop_ro(
       "dof", [](const Model& model) { return dof_of(model); }, "Number of joint variables (length of q).")
      .def(
          "tool_pose", [](const Model& model, nb::handle q) { return model.tool_pose(joint_arg(model, q, "q")); },
          nb::arg("q"),
          "Tool frame in the model's reference frame (the arm base frame) at joint values q (rad or m, shape (dof,)); "
          "eq. 6 for the paper's arm.")
      .def(
          "tool_position",
          [](const Model& model, nb::handle q) -> Eigen::Vector3d {
            return model.tool_pose(joint_arg(model, q, "q")).translation;
          },
          nb::arg("q"), "Tool origin (m, reference frame, shape (3,)) at q (rad or m, shape (dof,)).")
      .def(
          "jacobian", [](const Model& model, nb::handle q) { return jacobian_at(model, q); }, nb::arg("q"),
          "Geometric Jacobian (6, dof) at q, reference frame: rows 0-2 the tool origin's linear velocity (m/s per "
          "rad/s or m/s), rows 3-5 the angular velocity (rad/s per rad/s).")
      .def(
          "position_jacobian",
          [](const Model& model, nb::handle q) -> Eigen::MatrixXd { return jacobian_at(model, q).topRows(3); },
          nb::arg("q"), "Position Jacobian (3, dof) of the tool origin at q (m per rad or m/m), reference frame.")
      .def_prop_ro(
          "lower_limits", [](const Model& model) -> Eigen::VectorXd { return model.lower_limits(); },
          "Lower joint limits (rad or m), shape (dof,).")
      .def_prop_ro(
          "upper_limits", [](const Model& model) -> Eigen::VectorXd { return model.upper_limits(); },
          "Upper joint limits (rad or m), shape (dof,).")
      .def(
          "within_limits",
          [](const Model& model, nb::handle q, double tol) {
            require_finite(tol, "tol");
            return model.within_limits(joint_arg(model, q, "q"), tol);
          },
          nb::arg("q"), nb::arg("tol") = 0.0, "True when every q_i is within [lower_i - tol, upper_i + tol].")
      .def("reach_bound", &Model::reach_bound,
           "Upper bound of the distance (m) from reach_centre() to the tool point: beyond it the IK reports "
           "IkStatus.Unreachable.")
      .def(
          "reach_centre", [](const Model& model) -> Eigen::Vector3d { return model.reach_centre(); },
          "Centre (m, reference frame, shape (3,)) of the reach_bound() sphere.");
}

void bind_enums(nb::module_& m) {
  nb::enum_<JointType>(m, "JointType", "How a joint moves (URDF joint types); str() gives the URDF spelling.")
      .value("Fixed", JointType::Fixed, "no motion (no joint variable)")
      .value("Revolute", JointType::Revolute, "rotation about the joint axis within [lower, upper] (rad)")
      .value("Continuous", JointType::Continuous, "rotation about the joint axis, unlimited")
      .value("Prismatic", JointType::Prismatic, "translation along the joint axis within [lower, upper] (m)")
      .def("__str__", [](JointType t) { return std::string(to_string(t)); });
}

void bind_dh(nb::module_& m) {
  nb::class_<DhJoint>(m, "DhJoint",
                      "One row of a standard DH table (T_i = Rz(theta) Tz(d) Tx(a) Rx(alpha), eqs. 1-5) and its "
                      "joint's limits. Revolute: theta_i = q_i + theta; Prismatic: d_i = q_i + d.")
      .def(
          "__init__",
          [](DhJoint* self, JointType type, double theta, double d, double a, double alpha, double lower, double upper,
             double max_velocity) {
            const DhJoint j{type, theta, d, a, alpha, lower, upper, max_velocity};
            check_dh_joint(j, "DhJoint");
            new (self) DhJoint(j);
          },
          nb::arg("type") = JointType::Revolute, nb::arg("theta") = 0.0, nb::arg("d") = 0.0, nb::arg("a") = 0.0,
          nb::arg("alpha") = 0.0, nb::arg("lower") = -kInf, nb::arg("upper") = kInf, nb::arg("max_velocity") = kInf,
          "theta, alpha in rad; d, a in m; limits in rad (m for Prismatic), +-inf for none; max_velocity rad/s (m/s).")
      .def_rw("type", &DhJoint::type, "JointType of the row.")
      .def_rw("theta", &DhJoint::theta, "rad: the offset added to q (revolute), else the fixed angle.")
      .def_rw("d", &DhJoint::d, "m: the offset added to q (prismatic), else the fixed length along z_{i-1}.")
      .def_rw("a", &DhJoint::a, "m: link length along x_i.")
      .def_rw("alpha", &DhJoint::alpha, "rad: link twist about x_i.")
      .def_rw("lower", &DhJoint::lower, "Lower joint limit (rad or m).")
      .def_rw("upper", &DhJoint::upper, "Upper joint limit (rad or m).")
      .def_rw("max_velocity", &DhJoint::max_velocity, "rad/s or m/s.")
      .def("__repr__", [](const DhJoint& j) {
        return "DhJoint(type=" + std::string(to_string(j.type)) + ", theta=" + std::to_string(j.theta) +
               ", d=" + std::to_string(j.d) + ", a=" + std::to_string(j.a) + ", alpha=" + std::to_string(j.alpha) + ")";
      });

  auto chain =
      nb::class_<DhChain<5>>(
          m, "DhChain",
          "A serial chain of 5 joints in standard DH form (the C++ DhChain<5>). Frame 0 is `base` in "
          "the reference frame; the tool frame is frame 5 followed by `tool`. Units m and rad.")
          .def(
              "__init__",
              [](DhChain<5>* self, const std::vector<DhJoint>& joints, const Frame& base, const Frame& tool) {
                if (joints.size() != 5)
                  throw nb::value_error(
                      ("joints: expected 5 DhJoint rows, got " + std::to_string(joints.size())).c_str());
                std::array<DhJoint, 5> rows{};
                for (std::size_t i = 0; i < 5; ++i) {
                  check_dh_joint(joints[i], "joints[" + std::to_string(i) + "]");
                  rows[i] = joints[i];
                }
                new (self) DhChain<5>(rows, base, tool);
              },
              nb::arg("joints"), nb::arg("base") = Frame{}, nb::arg("tool") = Frame{},
              "From 5 DhJoint rows (base to tip), frame 0 in the reference frame (`base`, Frame or 4x4) and the tool "
              "frame in frame 5 (`tool`). A Continuous row's limits become (-inf, inf), a Fixed row's [0, 0].")
          .def_prop_ro(
              "joints", [](const DhChain<5>& c) { return std::vector<DhJoint>(c.joints().begin(), c.joints().end()); },
              "The 5 rows (copies).")
          .def_prop_ro(
              "base", [](const DhChain<5>& c) { return c.base(); }, "Frame 0 in the reference frame.")
          .def_prop_ro(
              "tool", [](const DhChain<5>& c) { return c.tool(); }, "The tool frame in frame 5.")
          .def(
              "frames",
              [](const DhChain<5>& c, nb::handle q) {
                DhData<5> data;
                c.forward_kinematics(joint_arg(c, q, "q"), data);
                std::vector<Frame> out(data.frames.begin(), data.frames.end());
                out.push_back(data.tool);
                return out;
              },
              nb::arg("q"),
              "Every frame of the chain at q, in the reference frame: frames 0..5 (eqs. 1-5 composed) and the "
              "tool frame, 7 Frames.");
  def_model_interface<DhChain<5>>(chain);
}

void bind_joint_chain(nb::module_& m) {
  nb::class_<ChainJoint>(m, "ChainJoint",
                         "One URDF-style joint: its origin in the previous joint's frame (URDF <origin>), its unit "
                         "axis in its own frame (URDF <axis>) and limits. F_i = F_{i-1} O_i M_i(q_i).")
      .def(
          "__init__",
          [](ChainJoint* self, JointType type, const Frame& origin, nb::handle axis, double lower, double upper,
             double max_velocity) {
            require_number(lower, "lower");
            require_number(upper, "upper");
            require_number(max_velocity, "max_velocity");
            new (self) ChainJoint{type, origin, array_arg<Eigen::Vector3d>(axis, "axis"), lower, upper, max_velocity};
          },
          nb::arg("type") = JointType::Revolute, nb::arg("origin") = Frame{},
          nb::arg("axis") = Eigen::Vector3d::UnitZ().eval(), nb::arg("lower") = -kInf, nb::arg("upper") = kInf,
          nb::arg("max_velocity") = kInf,
          "origin: Frame or 4x4 (m); axis: unit vector (3,); limits rad or m (+-inf for none); max_velocity rad/s or "
          "m/s. The chain checks them (JointChain raises ValueError naming the joint).")
      .def_rw("type", &ChainJoint::type, "JointType.")
      .def_rw("origin", &ChainJoint::origin, "Joint frame in the previous joint's frame (m).")
      .def_prop_rw(
          "axis", [](const ChainJoint& j) -> Eigen::Vector3d { return j.axis; },
          [](ChainJoint& j, nb::handle a) { j.axis = array_arg<Eigen::Vector3d>(a, "axis"); },
          "Unit axis (3,) in the joint frame.")
      .def_rw("lower", &ChainJoint::lower, "rad or m.")
      .def_rw("upper", &ChainJoint::upper, "rad or m.")
      .def_rw("max_velocity", &ChainJoint::max_velocity, "rad/s or m/s.");

  auto chain =
      nb::class_<JointChain>(m, "JointChain",
                             "A serial chain of 1..7 moving URDF-style joints known at run time (Fixed joints folded "
                             "into the next origin). Units m and rad; poses in the reference frame of `base`.")
          .def(
              "__init__",
              [](JointChain* self, const std::vector<ChainJoint>& joints, const Frame& base, const Frame& tool) {
                const std::string error = JointChain::validate(joints, base, tool);
                if (!error.empty()) {
                  const bool about_frames = error.rfind("base", 0) == 0 || error.rfind("tool", 0) == 0;
                  throw nb::value_error(((about_frames ? "" : "joints: ") + error).c_str());
                }
                new (self) JointChain(joints, base, tool);
              },
              nb::arg("joints"), nb::arg("base") = Frame{}, nb::arg("tool") = Frame{},
              "From ChainJoints base to tip (1..7 moving), the base frame F_0 in the reference frame and the tool "
              "frame in the last joint's frame. ValueError naming the joint and the value for a bad chain.")
          .def_static(
              "from_dh", [](const DhChain<5>& dh) { return JointChain::from_dh(dh); }, nb::arg("chain"),
              "The same chain as a DhChain's (FK and Jacobian equal; Fixed rows have no column).")
          .def_prop_ro(
              "joints",
              [](const JointChain& c) {
                std::vector<ChainJoint> out;
                for (int i = 0; i < c.dof(); ++i) out.push_back(c.joint(i));
                return out;
              },
              "The moving joints (copies), Fixed joints folded into their origins, axes normalised.")
          .def_prop_ro(
              "base", [](const JointChain& c) { return c.base(); }, "The base frame F_0 in the reference frame.")
          .def_prop_ro(
              "tool", [](const JointChain& c) { return c.tool(); }, "The tool frame in the last joint's frame.");
  def_model_interface<JointChain>(chain);
}

void bind_paper_arm(nb::module_& m) {
  using P = PaperArmParameters;
  nb::class_<P>(m, "PaperArmParameters",
                "Link lengths (m) and limits of the paper's 5-DOF arm (Table 1). Defaults: the reference arm "
                "(l1..l5 = 0.15, 0.35, 0.30, 0.08, 0.12 m, limits +-2.6 rad).")
      .def(nb::init<>(), "The reference arm.")
      .def_rw("l1", &P::l1, "m, shoulder height above the base (d1).")
      .def_rw("l2", &P::l2, "m, upper arm (a2).")
      .def_rw("l3", &P::l3, "m, forearm (a3).")
      .def_rw("l4", &P::l4, "m, wrist offset along x4 (a4).")
      .def_rw("l5", &P::l5, "m, tool length along z5 (d5).")
      .def_prop_rw(
          "lower", [](const P& p) -> Vector5 { return to_vector(p.lower); },
          [](P& p, nb::handle v) { p.lower = to_array<5>(limits_arg<Vector5>(v, "lower")); },
          "Lower joint limits (rad), shape (5,).")
      .def_prop_rw(
          "upper", [](const P& p) -> Vector5 { return to_vector(p.upper); },
          [](P& p, nb::handle v) { p.upper = to_array<5>(limits_arg<Vector5>(v, "upper")); },
          "Upper joint limits (rad), shape (5,).")
      .def_prop_rw(
          "max_velocity", [](const P& p) -> Vector5 { return to_vector(p.max_velocity); },
          [](P& p, nb::handle v) { p.max_velocity = to_array<5>(limits_arg<Vector5>(v, "max_velocity")); },
          "Joint velocity limits (rad/s), shape (5,).")
      .def("__repr__", [](const P& p) {
        return "PaperArmParameters(l1=" + std::to_string(p.l1) + ", l2=" + std::to_string(p.l2) +
               ", l3=" + std::to_string(p.l3) + ", l4=" + std::to_string(p.l4) + ", l5=" + std::to_string(p.l5) + ")";
      });

  auto arm =
      nb::class_<PaperArm>(
          m, "PaperArm",
          "The paper's arm (Table 1: base yaw, three parallel pitch joints, wrist roll) with closed-form "
          "FK and Jacobian (eq. 6, eq. 4 corrected). Poses in the arm base frame, m and rad.")
          .def(
              "__init__",
              [](PaperArm* self, const PaperArmParameters& p) {
                const double lengths[5] = {p.l1, p.l2, p.l3, p.l4, p.l5};
                for (int i = 0; i < 5; ++i)
                  require_finite(lengths[i], ("parameters.l" + std::to_string(i + 1)).c_str());
                new (self) PaperArm(p);
              },
              nb::arg("parameters") = PaperArmParameters{}, "From its parameters (default: the reference arm).")
          .def_prop_ro(
              "parameters", [](const PaperArm& a) { return a.parameters(); }, "Its PaperArmParameters (a copy).")
          .def(
              "chain", [](const PaperArm& a) { return a.chain(); }, "The same arm as a general DhChain (Table 1).")
          .def_static(
              "parameters_of",
              [](const DhChain<5>& chain, double tolerance) {
                require_finite(tolerance, "tolerance");
                return PaperArm::parameters_of(chain, tolerance);
              },
              nb::arg("chain"), nb::arg("tolerance") = 1e-9,
              "The PaperArmParameters of a DhChain of the paper's family (Table 1's rows within `tolerance`, m and "
              "rad), or None.");
  def_model_interface<PaperArm>(arm);
}

}  // namespace

void bind_kinematics(nb::module_& m) {
  bind_enums(m);
  bind_dh(m);
  bind_joint_chain(m);
  bind_paper_arm(m);
  bind_kinematics_ik(m);
  bind_kinematics_batch(m);
}

}  // namespace mobmanip::python
