#pragma once
/// \file
/// \brief The narrow scene description the simulator publishes and the renderer reads (never ODE types).
///
/// Static data (meshes, the heightfield, colours) is described once by SceneDescription; each rendered
/// frame then only needs the world pose of every body (ScenePoses). World frame: x forward at spawn,
/// y left, z up; m.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mobmanip/dh.hpp"

namespace mobmanip::sim {

/// A triangle mesh in its own frame (vertex normals, counter-clockwise triangles).
struct SceneMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::uint32_t> indices;
};

/// One drawn object: a mesh placed in a body's frame.
struct SceneObject {
  int mesh = -1;  ///< index into SceneDescription::meshes
  int body = -1;  ///< index into ScenePoses::bodies; -1 = static, placed by `local` in the world
  Frame local;    ///< the mesh frame in the body frame (or in the world when static)
  Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};
  bool cast_shadow = true;
  bool grid_lines = false;  ///< draw the ground's 1 m grid on it too (stairs, ramps: steps read better)
};

/// Which diagonal cuts each grid cell (ix..ix+1, iy..iy+1) of a SceneHeightfield into two triangles.
///
/// ODE's dGeomHeightfield cuts every cell along the edge from sample (x+1, z) to (x, z+1) in its own
/// sample indices (heights data[x + z * width_samples]); a point with fractional cell coordinates
/// (u, v) lies on the triangle {(x, z), (x+1, z), (x, z+1)} when u + v < 1, else on the other one.
/// That is `kOde` here when the simulator maps ODE's x / z sample indices to ix / iy unchanged (or swaps
/// the two axes); `kMirrored` (the edge (ix, iy)-(ix+1, iy+1)) when it reverses one index, e.g. when
/// it turns ODE's y-up local frame to z-up with a +90 deg rotation about x and reorders the rows so that
/// iy grows with world y.
enum class HeightfieldDiagonal {
  kOde,       ///< cut along (ix+1, iy)-(ix, iy+1)
  kMirrored,  ///< cut along (ix, iy)-(ix+1, iy+1)
};

/// A heightfield on a regular grid, triangulated exactly as ODE's dGeomHeightfield splits each cell.
struct SceneHeightfield {
  int samples_x = 0, samples_y = 0;                  ///< grid samples along world x and y
  double size_x = 0.0, size_y = 0.0;                 ///< m, extents
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< m, world position of the grid centre (z offset)
  std::vector<float> heights;                        ///< m, row-major: heights[iy * samples_x + ix]
  Eigen::Vector4f rgba{0.55f, 0.45f, 0.35f, 1.0f};
  HeightfieldDiagonal diagonal = HeightfieldDiagonal::kOde;  ///< how cells are cut (see the enum)
};

/// Everything static about the scene.
struct SceneDescription {
  std::vector<SceneMesh> meshes;
  std::vector<SceneObject> objects;
  std::vector<SceneHeightfield> heightfields;
  bool ground_plane = true;                         ///< an infinite plane z = 0 with a grid
  Eigen::Vector3d sun_direction{-0.4, -0.3, -1.0};  ///< direction the light travels (world)
  std::vector<std::string> body_names;              ///< for ScenePoses::bodies
  int rover_bodies = 0;  ///< the first this many bodies are the rover's links (the rest: pushable obstacles)
};

/// The moving part of one frame: world pose of every body, plus optional overlay polylines.
struct ScenePoses {
  double time = 0.0;                                        ///< s
  std::vector<Frame> bodies;                                ///< same order as SceneDescription::body_names
  std::vector<std::vector<Eigen::Vector3d>> overlay_lines;  ///< e.g. the planned ICR arc, the arm's target line
  std::vector<Eigen::Vector3f> overlay_rgb;  ///< colour of each overlay line (0..1); missing: the renderer's default
  Eigen::Vector3d focus = Eigen::Vector3d::Zero();  ///< what chase / side / top cameras look at (rover body)
  double focus_yaw = 0.0;                           ///< rad, heading of the focus (for the chase camera)
  /// rad, the rover body's roll and pitch (RoverState) and the stability margin last computed (the telemetry's
  /// value); NaN when whoever filled these poses does not know them
  double roll = std::numeric_limits<double>::quiet_NaN(), pitch = std::numeric_limits<double>::quiet_NaN();
  double stability_margin = std::numeric_limits<double>::quiet_NaN();
  /// The rover's support (the live viewer's overlays), empty / NaN when whoever filled these poses does not
  /// know it: each wheel in contact, its last contact point (m, world) and the ground's force on it (N,
  /// world), in the same order; the whole rover's centre of mass (m, world).
  std::vector<Eigen::Vector3d> contact_points, contact_forces;
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

}  // namespace mobmanip::sim
