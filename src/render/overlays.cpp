// Overlay polylines: camera-facing ribbons of a fixed width in pixels, streamed each frame and drawn on
// top of the geometry they lie on.
#include <cmath>

#include "renderer_impl.hpp"

namespace mobmanip::render {

void Renderer::Impl::build_overlay(const sim::ScenePoses& poses, const CameraView& view) {
  overlay_vertices.clear();
  overlay_ends.clear();
  const float world_per_pixel_at_1m = static_cast<float>(2.0 * std::tan(0.5 * view.fov_y) / options.height);
  const Eigen::Vector3f eye = view.eye.cast<float>();
  const Eigen::Vector3f lift(0.0f, 0.0f, 0.01f);
  for (const auto& line : poses.overlay_lines) {
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      const Eigen::Vector3f a = line[k].cast<float>() + lift, b = line[k + 1].cast<float>() + lift;
      const Eigen::Vector3f along = b - a;
      if (along.norm() < 1e-6f) continue;
      const Eigen::Vector3f mid = 0.5f * (a + b);
      const Eigen::Vector3f side_dir = along.cross(mid - eye);
      if (side_dir.norm() < 1e-9f) continue;
      const float half = 0.5f * static_cast<float>(options.overlay_width_px) * world_per_pixel_at_1m;
      const Eigen::Vector3f sa = side_dir.normalized() * half * (a - eye).norm();
      const Eigen::Vector3f sb = side_dir.normalized() * half * (b - eye).norm();
      const Eigen::Vector3f ea = -along.normalized() * sa.norm(), eb = along.normalized() * sb.norm();
      const Eigen::Vector3f p0 = a + ea - sa, p1 = a + ea + sa, p2 = b + eb - sb, p3 = b + eb + sb;
      overlay_vertices.insert(overlay_vertices.end(), {p0, p2, p1, p1, p2, p3});
    }
    overlay_ends.push_back(overlay_vertices.size());
  }
}

void Renderer::Impl::draw_overlays(const sim::ScenePoses& poses, const CameraView& view,
                                   const Eigen::Matrix4f& view_proj) {
  build_overlay(poses, view);
  if (!overlay_vertices.empty()) {
    gl.BindVertexArray(overlay_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, overlay_vbo);
    if (overlay_vertices.size() > overlay_capacity) {
      overlay_capacity = overlay_vertices.size() * 2;
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(overlay_capacity * sizeof(Eigen::Vector3f)), nullptr,
                    GL_STREAM_DRAW);
    }
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(overlay_vertices.size() * sizeof(Eigen::Vector3f)),
                     overlay_vertices.data());
    gl.UseProgram(overlay_program);
    gl.UniformMatrix4fv(ou.view_proj, 1, GL_FALSE, view_proj.data());
    gl.DepthFunc(GL_LEQUAL);
    std::size_t begin = 0;
    for (std::size_t line = 0; line < overlay_ends.size(); ++line) {
      const Eigen::Vector3f& c = line < poses.overlay_rgb.size() ? poses.overlay_rgb[line] : options.overlay_rgb;
      gl.Uniform3f(ou.colour, c.x(), c.y(), c.z());
      gl.DrawArrays(GL_TRIANGLES, static_cast<GLint>(begin), static_cast<GLsizei>(overlay_ends[line] - begin));
      begin = overlay_ends[line];
    }
  }
}

}  // namespace mobmanip::render
