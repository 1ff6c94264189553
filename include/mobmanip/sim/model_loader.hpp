#pragma once
/// \file
/// \brief Loads urdf/rover.urdf (or any URDF with the same link and joint names) into a RoverModel.
///
/// The URDF is parsed with urdfdom and its meshes with assimp (triangulated, normals generated where the
/// file has none, identical vertices joined). Neither library appears in this header.

#include <string>

#include "mobmanip/sim/rover_model.hpp"

namespace mobmanip::sim {

/// \name Limits of a rover model (docs/robot.md, "Loading"): the sizes and distances ODE can take. A URDF
/// beyond them is an InputError naming the element, never an abort inside ODE later.
///@{
/// m, the smallest box side, cylinder radius or length, and sphere radius; also the smallest |factor| of
/// a mesh `scale`
inline constexpr double kMinModelSize = 1e-6;
/// m, the largest box side, cylinder radius or length, and sphere radius; also the largest |factor| of a
/// mesh `scale`, and the largest |x|, |y| or |z| of a mesh vertex once scaled (in the link frame)
inline constexpr double kMaxModelSize = 1e4;
/// m, the largest |x|, |y| or |z| of an `<origin xyz>`: of a joint, a visual, a collision, an inertial
inline constexpr double kMaxModelOffset = 1e5;
///@}

/// \brief Reads a rover URDF, its meshes, and derives the semantic parts of the model.
///
/// Mesh filenames are resolved relative to the URDF file's folder; `file://` is stripped, and
/// `package://mobmanip/` names the folder above the URDF's folder (the package root, e.g. the repository
/// or `share/mobmanip`).
///
/// Derived parts (docs/robot.md):
/// - `links` in topological order, `links[0]` = `base_link`; `joints[k]` is the parent joint of
///   `links[k + 1]`.
/// - `arm`: Table 1's DH rows read from the arm joint origins: each `arm_joint_i` turns about +z of its
///   joint frame, and the origin of the next joint (`arm_joint_{i+1}`, or `tool_joint` after joint 5) must
///   be Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i). The chain's base and tool frames are the identity:
///   it maps DH frame 5 (= the `tool` link frame) into DH frame 0, and `arm_base` places frame 0 (the
///   frame of `arm_joint_1` at q = 0) in the body frame.
/// - `geometry`: a, b, c from the wheel centres at the all-zero configuration, the radii from the wheels'
///   collision cylinders, the steering range as the intersection of the four steer joints' limits.
/// - `total_mass`, `com_zero`: over all links, at the all-zero configuration, in the body frame.
///
/// \note Not safe to call from two threads at once: urdfdom reports through console_bridge's global log
///       handler, which the loader swaps while it parses.
/// \param[in] urdf_path Path of the URDF file.
/// \return The model; `urdf_path` holds the path as given.
/// \throws InputError one line, "FILE:LINE: message" (or "FILE: message" when the problem has no single
///         element, e.g. a missing joint), naming the element: malformed XML, unknown or duplicate links,
///         a link with two parents, a cycle, non-finite numbers, non-positive mass, an inertia that is not
///         positive definite or violates the triangle inequality, a missing or unreadable mesh file, a
///         missing or mistyped wheel / steer / rocker / bogie / arm joint, an arm that is not DH form,
///         a size, mesh scale, mesh vertex or origin beyond the limits above, a mesh face with a vertex
///         index out of range.
RoverModel load_rover_model(const std::string& urdf_path);

}  // namespace mobmanip::sim
