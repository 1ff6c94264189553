#pragma once
/// \file
/// \brief Serial chains in standard Denavit-Hartenberg form: forward kinematics and Jacobians.
///
/// Convention (standard DH, as in the paper's Table 1): the transform from frame i-1 to frame i is
///   T_i = Rz(theta_i) * Tz(d_i) * Tx(a_i) * Rx(alpha_i),
/// with, for a revolute (or continuous) joint, theta_i = q_i + theta_offset_i, for a prismatic joint,
/// d_i = q_i + d_offset_i, and for a fixed joint both constant (q_i ignored). Joint i moves about (or along)
/// the z axis of frame i-1.
///
/// Frames: "base" is frame 0 of the chain, given in the caller's reference frame (the "world" of the
/// returned poses) by `DhChain::base()`; the tool frame is frame N followed by `DhChain::tool()`.
/// Units: m and rad.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "mobmanip/constants.hpp"
#include "mobmanip/detail/sincos.hpp"
#include "mobmanip/joint_type.hpp"

namespace mobmanip {

/// \brief One row of a DH table plus the joint's limits.
///
/// A Continuous joint is a revolute one without limits and a Fixed joint has no joint variable: DhChain's
/// constructor sets their limits to (-inf, inf) and [0, 0] respectively.
struct DhJoint {
  JointType type = JointType::Revolute;
  double theta = 0.0;  ///< rad; the offset added to q for a revolute or continuous joint, the fixed angle otherwise
  double d = 0.0;      ///< m; the offset added to q for a prismatic joint, the fixed length otherwise
  double a = 0.0;      ///< m; link length along x_i
  double alpha = 0.0;  ///< rad; link twist about x_i
  double lower = -std::numeric_limits<double>::infinity();        ///< joint lower limit (rad or m)
  double upper = std::numeric_limits<double>::infinity();         ///< joint upper limit (rad or m)
  double max_velocity = std::numeric_limits<double>::infinity();  ///< rad/s or m/s
};

/// A rigid transform as a rotation and a translation (cheaper to compose than a 4x4 matrix).
struct Frame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  /// The same transform as an Eigen isometry.
  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = rotation;
    t.translation() = translation;
    return t;
  }
  /// From an Eigen isometry.
  static Frame from_isometry(const Eigen::Isometry3d& t) { return Frame{t.linear(), t.translation()}; }
  /// Composition: (this * other) maps other's child frame into this frame's parent.
  Frame operator*(const Frame& other) const {
    return Frame{rotation * other.rotation, rotation * other.translation + translation};
  }
};

/// The DH transform of one joint at joint value q (rad or m), eqs. (1)-(5) in the paper's notation.
///
/// \note The paper's eq. (4) (printed as a second "T23") is not this matrix for alpha = -90 deg: its
///       first column (0, 0, -1) and third column (c4, s4, 0) belong to a different rotation. The correct
///       T34 is [c4 0 -s4 l4 c4; s4 0 c4 l4 s4; 0 -1 0 0] (docs/kinematics.md, correction K1).
inline Frame dh_transform(const DhJoint& j, double q) {
  const double theta = is_rotational(j.type) ? j.theta + q : j.theta;
  const double d = j.type == JointType::Prismatic ? j.d + q : j.d;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(j.alpha), sa = std::sin(j.alpha);
  Frame f;
  f.rotation << ct, -st * ca, st * sa,  //
      st, ct * ca, -ct * sa,            //
      0.0, sa, ca;
  f.translation << j.a * ct, j.a * st, d;
  return f;
}

/// \brief Mutable workspace for a DhChain: every intermediate of FK and the Jacobian.
///
/// frames[0] is frame 0 (the base) and frames[i] is frame i in the reference frame; `tool` is the tool
/// frame. Sized at compile time: evaluating into it never allocates.
template <int N>
struct DhData {
  std::array<Frame, N + 1> frames{};
  Frame tool{};
};

/// \brief A read-only serial chain of N joints in standard DH form.
///
/// Invariant: the cosines and sines of every alpha (and of every fixed theta) are cached at construction,
/// so the evaluation functions do one sincos per revolute joint and nothing else transcendental.
template <int N>
class DhChain {
  static_assert(N > 0, "a chain has at least one joint");

 public:
  static constexpr int kDof = N;
  using JointVector = Eigen::Matrix<double, N, 1>;
  using Jacobian = Eigen::Matrix<double, 6, N>;
  using PositionJacobian = Eigen::Matrix<double, 3, N>;

  /// N revolute joints with all DH parameters zero (a valid, if useless, chain).
  DhChain() : DhChain(std::array<DhJoint, N>{}) {}
  /// \param[in] joints The DH rows, base to tip. A Continuous row's limits become (-inf, inf) and a Fixed
  ///                   row's [0, 0] (its q is ignored).
  /// \param[in] base Frame 0 in the reference ("world") frame.
  /// \param[in] tool The tool frame in frame N.
  explicit DhChain(const std::array<DhJoint, N>& joints, const Frame& base = Frame{}, const Frame& tool = Frame{})
      : joints_(joints), base_(base), tool_(tool) {
    for (int i = 0; i < N; ++i) {
      DhJoint& j = joints_[static_cast<std::size_t>(i)];
      if (j.type == JointType::Continuous) {
        j.lower = -std::numeric_limits<double>::infinity();
        j.upper = std::numeric_limits<double>::infinity();
      } else if (j.type == JointType::Fixed) {
        j.lower = 0.0;
        j.upper = 0.0;
      }
      motion_[static_cast<std::size_t>(i)] = is_rotational(j.type)            ? Motion::Turn
                                             : j.type == JointType::Prismatic ? Motion::Slide
                                                                              : Motion::None;
      cos_alpha_[i] = std::cos(joints_[i].alpha);
      sin_alpha_[i] = std::sin(joints_[i].alpha);
      cos_theta_[i] = std::cos(joints_[i].theta);
      sin_theta_[i] = std::sin(joints_[i].theta);
    }
  }

  const DhJoint& joint(int i) const { return joints_[static_cast<std::size_t>(i)]; }
  const std::array<DhJoint, N>& joints() const { return joints_; }
  const Frame& base() const { return base_; }
  const Frame& tool() const { return tool_; }
  /// \brief Centre of the reach_bound() sphere (m, reference frame): the origin of frame 0, moved by d_1
  /// along z_0 when joint 1 is revolute (that offset does not move with any joint).
  Eigen::Vector3d reach_centre() const {
    if (joints_[0].type == JointType::Prismatic) return base_.translation;
    return base_.translation + joints_[0].d * base_.rotation.col(2);
  }

  /// Lower joint limits (rad or m).
  JointVector lower_limits() const {
    JointVector v;
    for (int i = 0; i < N; ++i) v[i] = joints_[i].lower;
    return v;
  }
  /// Upper joint limits (rad or m).
  JointVector upper_limits() const {
    JointVector v;
    for (int i = 0; i < N; ++i) v[i] = joints_[i].upper;
    return v;
  }
  /// True when every q_i is finite and within [lower_i, upper_i] (+ tol).
  bool within_limits(const JointVector& q, double tol = 0.0) const {
    for (int i = 0; i < N; ++i) {
      if (!std::isfinite(q[i]) || q[i] < joints_[i].lower - tol || q[i] > joints_[i].upper + tol) return false;
    }
    return true;
  }
  /// \brief An upper bound of the distance from reach_centre() to the tool point (m).
  ///
  /// Link i moves the frame origin by d_i z_{i-1} + a_i x_i with x_i normal to z_{i-1}, i.e. by
  /// sqrt(a_i^2 + d_i^2) (d_i at its largest for a prismatic joint); the first revolute joint's d_1 is
  /// already in the centre. The sum of those lengths and the tool offset bounds the reach.
  double reach_bound() const {
    double r = tool_.translation.norm();
    for (int i = 0; i < N; ++i) {
      const DhJoint& j = joints_[static_cast<std::size_t>(i)];
      double d = std::fabs(j.d);
      if (j.type == JointType::Prismatic) d = std::max(std::fabs(j.d + j.lower), std::fabs(j.d + j.upper));
      if (i == 0 && j.type != JointType::Prismatic) d = 0.0;
      r += std::sqrt(j.a * j.a + d * d);
    }
    return r;
  }

  /// \brief Forward kinematics to every joint frame and the tool, stored in `data`.
  void forward_kinematics(const JointVector& q, DhData<N>& data) const {
    data.frames[0] = base_;
    for (int i = 0; i < N; ++i) {
      data.frames[static_cast<std::size_t>(i) + 1] = data.frames[static_cast<std::size_t>(i)];
      apply_joint(i, q[i], data.frames[static_cast<std::size_t>(i) + 1]);
    }
    data.tool = data.frames[N] * tool_;
  }

  /// \brief Geometric Jacobian of the tool frame from frames computed by forward_kinematics().
  ///
  /// Rows 0-2: linear velocity of the tool origin; rows 3-5: angular velocity; both in the reference
  /// frame. Column i: revolute [z_{i-1} x (p_tool - o_{i-1}); z_{i-1}], prismatic [z_{i-1}; 0], fixed 0.
  void jacobian_from_frames(const DhData<N>& data, Jacobian& J) const {
    const Eigen::Vector3d& p = data.tool.translation;
    for (int i = 0; i < N; ++i) {
      const Frame& f = data.frames[static_cast<std::size_t>(i)];
      const Eigen::Vector3d z = f.rotation.col(2);
      const Motion m = motion_[static_cast<std::size_t>(i)];
      if (m == Motion::Turn) {
        J.template block<3, 1>(0, i) = z.cross(p - f.translation);
        J.template block<3, 1>(3, i) = z;
      } else {
        J.template block<3, 1>(0, i) = m == Motion::Slide ? z : Eigen::Vector3d::Zero();
        J.template block<3, 1>(3, i).setZero();
      }
    }
  }

  /// \brief Tool pose and geometric Jacobian at q (the interface the IK solvers use).
  /// \param[out] pose Tool frame in the reference frame.
  /// \param[out] J 6 x N, rows: linear velocity of the tool origin, then angular velocity.
  void pose_and_jacobian(const JointVector& q, Frame& pose, Jacobian& J) const {
    DhData<N> data;
    forward_kinematics(q, data);
    jacobian_from_frames(data, J);
    pose = data.tool;
  }
  /// Tool pose at q (reference frame).
  Frame tool_pose(const JointVector& q) const {
    Frame f = base_;
    for (int i = 0; i < N; ++i) apply_joint(i, q[i], f);
    return f * tool_;
  }

  // ---- evaluation (used by the free functions below) ----

  /// Composes parent * T_i(q_i) in place; the DH product written out with cached alpha terms.
  void apply_joint(int i, double q, Frame& f) const {
    const DhJoint& j = joints_[static_cast<std::size_t>(i)];
    double ct, st, d = j.d;
    const Motion m = motion_[static_cast<std::size_t>(i)];
    if (m == Motion::Turn) {
      detail::sincos(j.theta + q, st, ct);
    } else {
      ct = cos_theta_[i];
      st = sin_theta_[i];
      if (m == Motion::Slide) d += q;
    }
    const double ca = cos_alpha_[i], sa = sin_alpha_[i];
    const Eigen::Vector3d x0 = f.rotation.col(0), y0 = f.rotation.col(1), z0 = f.rotation.col(2);
    const Eigen::Vector3d x1 = ct * x0 + st * y0;  // Rz(theta) then x stays under Rx(alpha)
    const Eigen::Vector3d yr = ct * y0 - st * x0;
    f.translation += d * z0 + j.a * x1;
    f.rotation.col(0) = x1;
    f.rotation.col(1) = ca * yr + sa * z0;
    f.rotation.col(2) = ca * z0 - sa * yr;
  }

 private:
  /// What q_i does to row i, classified once from its JointType.
  enum class Motion : unsigned char { Turn, Slide, None };

  std::array<DhJoint, N> joints_{};
  std::array<Motion, N> motion_{};
  Frame base_{};
  Frame tool_{};
  std::array<double, N> cos_alpha_{}, sin_alpha_{}, cos_theta_{}, sin_theta_{};
};

/// \brief Tool pose in the reference frame (eq. 6: T05 = T01 T12 T23 T34 T45, with T34 corrected).
/// \param[in] chain The chain.
/// \param[in] q Joint values (rad or m), dim N.
template <int N>
Frame tool_pose(const DhChain<N>& chain, const typename DhChain<N>::JointVector& q) {
  return chain.tool_pose(q);
}

/// \brief Forward kinematics to every joint frame and the tool, stored in `data`.
template <int N>
void forward_kinematics(const DhChain<N>& chain, DhData<N>& data, const typename DhChain<N>::JointVector& q) {
  chain.forward_kinematics(q, data);
}

/// \brief Geometric Jacobian (6 x N, reference frame) from frames already computed by forward_kinematics().
template <int N>
void jacobian_from_frames(const DhChain<N>& chain, const DhData<N>& data, typename DhChain<N>::Jacobian& J) {
  chain.jacobian_from_frames(data, J);
}

/// \brief FK and the geometric Jacobian (6 x N, reference frame) at q in one pass.
template <int N>
void jacobian(const DhChain<N>& chain, DhData<N>& data, const typename DhChain<N>::JointVector& q,
              typename DhChain<N>::Jacobian& J) {
  chain.forward_kinematics(q, data);
  chain.jacobian_from_frames(data, J);
}

/// \brief FK and the position Jacobian (3 x N, reference frame) of the tool origin at q.
template <int N>
void position_jacobian(const DhChain<N>& chain, DhData<N>& data, const typename DhChain<N>::JointVector& q,
                       typename DhChain<N>::PositionJacobian& Jp) {
  typename DhChain<N>::Jacobian J;
  jacobian(chain, data, q, J);
  Jp = J.template topRows<3>();
}

}  // namespace mobmanip
