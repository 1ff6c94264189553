#pragma once
/// \file
/// \brief The live viewer's support overlays as polylines for the renderer: the wheels' contact points and
/// the ground's forces on them, the support polygon (the convex hull of the contact points, coloured by
/// the stability margin) and the centre of mass with its plumb line.

#include <Eigen/Core>
#include <vector>

#include "mobmanip/sim/scene.hpp"

namespace mobmanip::viewer {

/// Which support overlays to draw.
struct SupportOverlays {
  bool contacts = false;  ///< a small cross at each contact point and its force as a segment
  bool support = false;   ///< the support polygon, green at a margin of 30 deg and more, red at 0
  bool com = false;       ///< a cross at the centre of mass and a plumb line to the support's height
};

/// m per N: the contact force segments' length.
inline constexpr double kForceScale = 0.01;

/// \brief The convex hull of points in the xy plane (their z kept), counter-clockwise from the lowest x,
/// closed (the first point again at the end); fewer than three distinct points: those points.
std::vector<Eigen::Vector3d> support_polygon(const std::vector<Eigen::Vector3d>& points);

/// \brief Appends the chosen overlays of `poses` (its contact points, forces, centre of mass and stability
/// margin) to `lines`, with their colours in `rgb` (resized first to lines' size with `default_rgb`).
void add_support_overlays(const sim::ScenePoses& poses, const SupportOverlays& which,
                          const Eigen::Vector3f& default_rgb, std::vector<std::vector<Eigen::Vector3d>>& lines,
                          std::vector<Eigen::Vector3f>& rgb);

}  // namespace mobmanip::viewer
