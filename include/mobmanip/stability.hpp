#pragma once
/// \file
/// \brief Force-angle tip-over stability measure (Papadopoulos & Rey, ICRA 1996) over the support polygon of
/// the wheel contacts, with the combined centre of mass of body, arm and payload.
///
/// All vectors in the world frame (z up), m, kg, N, N m. Formulas (docs/kinematics-mobile.md, section 3):
///   contacts p_1..p_n ordered counter-clockwise around their convex hull seen from above (+z);
///   edge i from p_i to p_{i+1}: tip-over axis a_i = unit(p_{i+1} - p_i) (interior on its left);
///   axis normal l_i = (I - a_i a_i^T)(p_{i+1} - p_c): shortest vector from the COM p_c to the axis;
///   net force f_r = m g + f_ext, net moment n_r = n_ext (about the COM);
///   part acting about axis i: f_i = (I - a_i a_i^T) f_r + unit(l_i) x (a_i a_i^T n_r) / |l_i|
///     (the moment replaced by the equivalent force couple, one force at the COM);
///   force angle theta_i = atan2((l_i x f_i) . a_i, l_i . f_i): the angle between f_i and l_i, positive
///     when the force line through the COM passes inside edge i, negative when it passes outside (tipping);
///   d_i = -l_i + (l_i . f^_i) f^_i: shortest vector from the axis to the force line, |d_i| in m;
///   measure beta_i = theta_i |d_i| |f_i|   (this library's variant, see below), beta = min_i beta_i.
/// Variant: the 1996 paper ranks edges by theta_i |f_r|; the later form (Papadopoulos & Rey, Vehicle System
/// Dynamics 2000) multiplies by |d_i| so that a higher COM at the same angle scores lower. Here the force
/// is the part that acts about the axis, f_i; with gravity only and a horizontal axis |f_i| = |f_r| = m g.
/// Units of beta_i: N m rad. The force angle theta_i (rad) is returned too: it is dimensionless and
/// compares between robots.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>

#include "mobmanip/dh.hpp"

namespace mobmanip {

/// Largest number of contact points a stability call takes.
inline constexpr int kMaxContacts = 16;

/// One rigid part of the robot for the combined centre of mass.
struct MassPoint {
  double mass = 0.0;                                   ///< kg, >= 0
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, world frame, the part's own centre of mass
};

/// \brief Total mass (kg) and combined centre of mass (m, world): sum m_j p_j / sum m_j. A zero total
/// mass gives NaN position.
inline MassPoint combined_center_of_mass(const MassPoint* parts, int count) {
  MassPoint out;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int j = 0; j < count; ++j) {
    out.mass += parts[j].mass;
    moment += parts[j].mass * parts[j].position;
  }
  out.position = out.mass > 0.0 ? Eigen::Vector3d(moment / out.mass)
                                : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  return out;
}

/// \brief Centre of mass of a serial chain's links at configuration q, combined with a base part.
///
/// \param[in] chain The arm (its base frame places it in the reference frame, e.g. the world).
/// \param[in] q Joint values (rad or m).
/// \param[in] links Mass (kg) and centre of mass of link i in DH frame i (m), for i = 1..N (index i - 1).
/// \param[in] base A part that does not move with the chain (e.g. the rover body), in the reference frame.
/// \return The total mass and combined COM in the reference frame: the input of force_angle_stability when
///         the arm's pose shifts the rover's centre of mass (the paper's tip-over risk).
template <class Chain, std::size_t N>
MassPoint chain_center_of_mass(const Chain& chain, const Eigen::Matrix<double, static_cast<int>(N), 1>& q,
                               const std::array<MassPoint, N>& links, const MassPoint& base = MassPoint{}) {
  std::array<MassPoint, N + 1> parts;
  Frame f = chain.base();
  for (std::size_t i = 0; i < N; ++i) {
    chain.apply_joint(static_cast<int>(i), q[static_cast<Eigen::Index>(i)], f);
    parts[i].mass = links[i].mass;
    parts[i].position = f.rotation * links[i].position + f.translation;
  }
  parts[N] = base;
  return combined_center_of_mass(parts.data(), static_cast<int>(N + 1));
}

/// How a stability evaluation ended.
enum class StabilityStatus {
  Ok,                 ///< at least three contacts span a polygon; the measure is valid
  DegenerateSupport,  ///< fewer than three non-collinear contacts (seen from above; detail::kCollinearTolerance)
  ZeroForce,          ///< the net force acting about some edge vanishes: no force angle
  InvalidInput,       ///< NaN / inf, a count outside [0, kMaxContacts], or a non-positive mass
};

/// Human-readable name of a stability status.
inline const char* to_string(StabilityStatus s) {
  switch (s) {
    case StabilityStatus::Ok: return "ok";
    case StabilityStatus::DegenerateSupport: return "degenerate_support";
    case StabilityStatus::ZeroForce: return "zero_force";
    case StabilityStatus::InvalidInput: return "invalid_input";
  }
  return "unknown";
}

/// One tip-over axis of the support polygon.
struct StabilityEdge {
  int from = -1;                                     ///< index into the contact list of the edge's first point
  int to = -1;                                       ///< index of its second point (counter-clockwise next)
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();    ///< a_i, unit
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< l_i, m, from the COM to the axis
  double force_angle = 0.0;                          ///< rad, theta_i, < 0 when the force line passes outside this edge
  double distance = 0.0;                             ///< m, |d_i|
  double measure = 0.0;                              ///< beta_i = theta_i |d_i| |f_i|, N m rad
};

/// Result of a force-angle evaluation.
struct StabilityResult {
  StabilityStatus status = StabilityStatus::InvalidInput;
  int edge_count = 0;                               ///< number of hull vertices = number of edges
  std::array<StabilityEdge, kMaxContacts> edges{};  ///< edges[0..edge_count), counter-clockwise
  double min_measure = 0.0;                         ///< beta = min_i beta_i; < 0: tipping over
  double min_force_angle = 0.0;                     ///< rad, min_i theta_i
  int weakest_edge = -1;                            ///< index into edges of the minimum beta_i
  bool ok() const { return status == StabilityStatus::Ok; }
  bool tipping() const { return ok() && min_measure < 0.0; }
};

namespace detail {

/// z component of (b - a) x (c - a) of the xy projections: > 0 when a, b, c turn counter-clockwise.
inline double turn_xy(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// A middle point b is collinear with a and c when its distance from the line through them is at most this
/// fraction of |c - a| (xy projections): far above the rounding of contact coordinates (eps times their
/// magnitude, up to about 1e5 m from the origin for 0.1 m edges), far below any physical offset.
inline constexpr double kCollinearTolerance = 1e-9;

/// True when a, b, c (xy projections) turn counter-clockwise by more than kCollinearTolerance: the turn
/// (b - a) x (c - a) = |c - a| times b's distance from the line a-c.
inline bool left_turn_xy(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double dx = c.x() - a.x(), dy = c.y() - a.y();
  return turn_xy(a, b, c) > kCollinearTolerance * (dx * dx + dy * dy);
}

/// Convex hull of the xy projections (Andrew's monotone chain), counter-clockwise, collinear points dropped
/// (collinear within kCollinearTolerance, relative to the edge, so that rounding does not keep them).
/// Writes indices into `hull` and returns their number (0 when count < 3 or all points collinear).
inline int convex_hull_xy(const Eigen::Vector3d* p, int count, std::array<int, kMaxContacts + 1>& hull) {
  std::array<int, kMaxContacts> order{};
  for (int i = 0; i < count; ++i) order[i] = i;
  for (int i = 1; i < count; ++i) {  // insertion sort by (x, y): count is small
    const int key = order[i];
    int j = i - 1;
    while (j >= 0 &&
           (p[order[j]].x() > p[key].x() || (p[order[j]].x() == p[key].x() && p[order[j]].y() > p[key].y()))) {
      order[j + 1] = order[j];
      --j;
    }
    order[j + 1] = key;
  }
  std::array<int, 2 * kMaxContacts + 1> chain{};
  int k = 0;
  for (int i = 0; i < count; ++i) {  // lower chain
    while (k >= 2 && !left_turn_xy(p[chain[k - 2]], p[chain[k - 1]], p[order[i]])) --k;
    chain[k++] = order[i];
  }
  for (int i = count - 2, lower = k + 1; i >= 0; --i) {  // upper chain
    while (k >= lower && !left_turn_xy(p[chain[k - 2]], p[chain[k - 1]], p[order[i]])) --k;
    chain[k++] = order[i];
  }
  const int n = k - 1;  // the last point repeats the first
  if (n < 3) return 0;
  for (int i = 0; i < n; ++i) hull[i] = chain[i];
  return n;
}

}  // namespace detail

/// \brief Force-angle stability of a robot on its contacts (formulas in the file comment).
///
/// \param[in] contacts Wheel-ground contact points, world frame (m), any order; only their convex hull seen
///                     from above (+z) matters. At most kMaxContacts.
/// \param[in] count Number of contacts.
/// \param[in] com Total mass (kg, > 0) and combined centre of mass (world, m), e.g. combined_center_of_mass.
/// \param[in] gravity m/s^2, world frame.
/// \param[in] extra_force N, world frame, acting at the COM (e.g. minus mass times acceleration, arm
///                        reaction forces); zero by default.
/// \param[in] extra_moment N m, world frame, about the COM; zero by default.
/// \return Status, every edge's theta_i, |d_i| and beta_i, the minimum and the weakest edge. Never allocates.
inline StabilityResult force_angle_stability(const Eigen::Vector3d* contacts, int count, const MassPoint& com,
                                             const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81),
                                             const Eigen::Vector3d& extra_force = Eigen::Vector3d::Zero(),
                                             const Eigen::Vector3d& extra_moment = Eigen::Vector3d::Zero()) {
  StabilityResult out;
  if (count < 0 || count > kMaxContacts || !(com.mass > 0.0) || !std::isfinite(com.mass) || !com.position.allFinite() ||
      !gravity.allFinite() || !extra_force.allFinite() || !extra_moment.allFinite())
    return out;
  for (int i = 0; i < count; ++i)
    if (!contacts[i].allFinite()) return out;
  std::array<int, kMaxContacts + 1> hull{};
  const int n = detail::convex_hull_xy(contacts, count, hull);
  if (n == 0) {
    out.status = StabilityStatus::DegenerateSupport;
    return out;
  }
  const Eigen::Vector3d force = com.mass * gravity + extra_force;
  out.edge_count = n;
  out.min_measure = std::numeric_limits<double>::infinity();
  out.min_force_angle = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    StabilityEdge& e = out.edges[i];
    e.from = hull[i];
    e.to = hull[(i + 1) % n];
    const Eigen::Vector3d& p0 = contacts[e.from];
    const Eigen::Vector3d& p1 = contacts[e.to];
    e.axis = (p1 - p0).normalized();
    const Eigen::Vector3d to_axis = p1 - com.position;
    e.normal = to_axis - e.axis * e.axis.dot(to_axis);
    const double l_norm = e.normal.norm();
    Eigen::Vector3d f = force - e.axis * e.axis.dot(force);
    if (l_norm > 0.0) f += (e.normal / l_norm).cross(e.axis * e.axis.dot(extra_moment)) / l_norm;
    const double f_norm = f.norm();
    if (!(f_norm > 0.0)) {
      out.status = StabilityStatus::ZeroForce;
      return out;
    }
    const Eigen::Vector3d f_unit = f / f_norm;
    e.force_angle = std::atan2(e.normal.cross(f).dot(e.axis), e.normal.dot(f));
    e.distance = (-e.normal + e.normal.dot(f_unit) * f_unit).norm();
    e.measure = e.force_angle * e.distance * f_norm;
    if (e.measure < out.min_measure) {
      out.min_measure = e.measure;
      out.weakest_edge = i;
    }
    out.min_force_angle = std::fmin(out.min_force_angle, e.force_angle);
  }
  out.status = StabilityStatus::Ok;
  return out;
}

/// \brief force_angle_stability for a fixed array of contacts (e.g. the six wheels).
template <std::size_t N>
inline StabilityResult force_angle_stability(const std::array<Eigen::Vector3d, N>& contacts, const MassPoint& com,
                                             const Eigen::Vector3d& gravity = Eigen::Vector3d(0.0, 0.0, -9.81),
                                             const Eigen::Vector3d& extra_force = Eigen::Vector3d::Zero(),
                                             const Eigen::Vector3d& extra_moment = Eigen::Vector3d::Zero()) {
  static_assert(N <= static_cast<std::size_t>(kMaxContacts), "too many contacts");
  return force_angle_stability(contacts.data(), static_cast<int>(N), com, gravity, extra_force, extra_moment);
}

}  // namespace mobmanip
