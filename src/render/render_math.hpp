#pragma once
// Internal to the renderer: view-frustum tests, an orthographic projection, frames as GL matrices, and
// display colours to the shaders' linear space.

#include <Eigen/Core>
#include <array>

#include "mobmanip/dh.hpp"

namespace mobmanip::render::detail {

// Six planes (a, b, c, d) with inside a x + b y + c z + d >= 0, from a view-projection matrix.
using Frustum = std::array<Eigen::Vector4f, 6>;

inline Frustum frustum_planes(const Eigen::Matrix4f& m) {
  Frustum f;
  for (int i = 0; i < 3; ++i) {
    f[static_cast<std::size_t>(2 * i)] = (m.row(3) + m.row(i)).transpose();
    f[static_cast<std::size_t>(2 * i + 1)] = (m.row(3) - m.row(i)).transpose();
  }
  for (auto& p : f) p /= p.head<3>().norm();
  return f;
}

inline bool sphere_visible(const Frustum& f, const Eigen::Vector3f& c, float r) {
  for (const auto& p : f) {
    if (p.head<3>().dot(c) + p.w() < -r) return false;
  }
  return true;
}

inline bool box_visible(const Frustum& f, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  for (const auto& p : f) {
    const Eigen::Vector3f corner((p.x() >= 0.0f) ? hi.x() : lo.x(), (p.y() >= 0.0f) ? hi.y() : lo.y(),
                                 (p.z() >= 0.0f) ? hi.z() : lo.z());
    if (p.head<3>().dot(corner) + p.w() < 0.0f) return false;
  }
  return true;
}

inline Eigen::Matrix4f orthographic(float left, float right, float bottom, float top, float near_plane,
                                    float far_plane) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 2.0f / (right - left);
  m(1, 1) = 2.0f / (top - bottom);
  m(2, 2) = -2.0f / (far_plane - near_plane);
  m(0, 3) = -(right + left) / (right - left);
  m(1, 3) = -(top + bottom) / (top - bottom);
  m(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
  return m;
}

inline Eigen::Matrix4f to_matrix(const Frame& f) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = f.rotation.cast<float>();
  m.topRightCorner<3, 1>() = f.translation.cast<float>();
  return m;
}

// Display colour to the shader's linear space (gamma 2, undone by a sqrt in the shader).
inline Eigen::Vector3f to_linear(const Eigen::Vector3f& c) {
  return c.cwiseProduct(c);
}

}  // namespace mobmanip::render::detail
