// The passes of one frame: objects placed, terrain levels chosen, the shadow pass from the sun, the colour
// pass (objects and terrain front to back, the ground plane, overlays, the sky), anti-aliasing, read-back.
#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer_impl.hpp"

namespace mobmanip::render {

using detail::box_visible;
using detail::Frustum;
using detail::frustum_planes;
using detail::MeshRange;
using detail::orthographic;
using detail::sphere_visible;
using detail::to_linear;
using detail::to_matrix;

void Renderer::Impl::render(const sim::ScenePoses& poses, const CameraView& view) {
  stats = RenderStats{};
  last_view = view;
  if (!context.make_current()) return;
  place_objects(poses);
  choose_terrain_levels(view, poses.focus);
  if (options.shadows) shadow_pass(poses, view);

  const double aspect = static_cast<double>(options.width) / options.height;
  const Eigen::Matrix4f view_proj = projection_matrix(view, aspect) * view_matrix(view);
  const Eigen::Vector3f eye = view.eye.cast<float>();

  gl.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
  gl.Viewport(0, 0, options.width, options.height);
  gl.ClearColor(options.sky_horizon.x(), options.sky_horizon.y(), options.sky_horizon.z(), 1.0f);
  gl.ClearDepth(1.0);
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);

  set_scene_uniforms(view_proj, eye);
  draw_objects_and_terrain(frustum_planes(view_proj));
  if (ground_plane) draw_ground_plane(view);
  draw_overlays(poses, view, view_proj);
  draw_sky(view_proj, eye);
  resolve_frame();
}

void Renderer::Impl::place_objects(const sim::ScenePoses& poses) {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto& o = objects[i];
    if (o.body < 0) {
      object_world[i] = to_matrix(o.local);
      object_valid[i] = 1;
    } else if (static_cast<std::size_t>(o.body) < poses.bodies.size()) {
      object_world[i] = to_matrix(poses.bodies[static_cast<std::size_t>(o.body)] * o.local);
      object_valid[i] = 1;
    } else {
      object_valid[i] = 0;
    }
  }
}

void Renderer::Impl::choose_terrain_levels(const CameraView& view, const Eigen::Vector3d& focus_point) {
  const Eigen::Vector2f focus = focus_point.head<2>().cast<float>();
  const float exact = static_cast<float>(options.terrain_exact_radius);
  const float pixels_per_radian = static_cast<float>(options.height / (2.0 * std::tan(0.5 * view.fov_y)));
  const Eigen::Vector3f eye = view.eye.cast<float>();
  for (auto& t : terrains) {
    for (std::size_t k = 0; k < t.mesh.tiles.size(); ++k) {
      const auto& tile = t.mesh.tiles[k];
      const Eigen::Vector3f nearest = eye.cwiseMax(tile.box_min).cwiseMin(tile.box_max);
      const float distance = std::max((nearest - eye).norm(), 1e-3f);
      const float cell_pixels = t.mesh.cell_size * pixels_per_radian / distance;
      const Eigen::Vector2f near_focus = focus.cwiseMax(tile.box_min.head<2>()).cwiseMin(tile.box_max.head<2>());
      int level = 0;
      while ((near_focus - focus).norm() > exact && level + 1 < t.mesh.levels &&
             cell_pixels * static_cast<float>(1 << (level + 1)) <= static_cast<float>(options.terrain_lod_pixels)) {
        ++level;
      }
      t.level[k] = level;
      t.order[k] = {distance, static_cast<int>(k)};
    }
    std::sort(t.order.begin(), t.order.end());
  }
}

void Renderer::Impl::draw_mesh(std::size_t object_index, GLint model_location) {
  const MeshRange& r = meshes[static_cast<std::size_t>(objects[object_index].mesh)];
  gl.UniformMatrix4fv(model_location, 1, GL_FALSE, object_world[object_index].data());
  gl.DrawElementsBaseVertex(GL_TRIANGLES, r.index_count, GL_UNSIGNED_INT,
                            reinterpret_cast<const void*>(r.first_index * sizeof(std::uint32_t)), r.base_vertex);
}

bool Renderer::Impl::object_in(const Frustum& f, std::size_t i) const {
  const MeshRange& r = meshes[static_cast<std::size_t>(objects[i].mesh)];
  const Eigen::Matrix4f& m = object_world[i];
  const Eigen::Vector3f c = m.topLeftCorner<3, 3>() * r.centre + m.topRightCorner<3, 1>();
  return sphere_visible(f, c, r.radius);
}

long long Renderer::Impl::draw_terrain(const Frustum& f, GLint model_location, bool colour_pass) {
  long long triangles = 0;
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  for (auto& t : terrains) {
    gl.BindVertexArray(t.vao);
    if (colour_pass) {
      set_albedo(t.rgba);
      gl.Uniform1i(su.normal_map, 1);
      gl.Uniform4f(su.normals_uv, t.normals_uv.x(), t.normals_uv.y(), t.normals_uv.z(), t.normals_uv.w());
      gl.ActiveTexture(GL_TEXTURE1);
      gl.BindTexture(GL_TEXTURE_2D, t.normal_texture);
    }
    gl.UniformMatrix4fv(model_location, 1, GL_FALSE, identity.data());
    for (const auto& entry : t.order) {
      const auto k = static_cast<std::size_t>(entry.second);
      const auto& tile = t.mesh.tiles[k];
      if (!box_visible(f, tile.box_min, tile.box_max)) {
        if (colour_pass) ++stats.terrain_tiles_culled;
        continue;
      }
      const auto level = static_cast<std::size_t>(t.level[k]);
      gl.DrawElements(
          GL_TRIANGLES, static_cast<GLsizei>(tile.count[level]), GL_UNSIGNED_INT,
          reinterpret_cast<const void*>(static_cast<std::size_t>(tile.first[level]) * sizeof(std::uint32_t)));
      triangles += tile.count[level] / 3;
      if (colour_pass) ++stats.terrain_tiles_drawn;
    }
  }
  if (colour_pass) gl.Uniform1i(su.normal_map, 0);
  return triangles;
}

void Renderer::Impl::shadow_pass(const sim::ScenePoses& poses, const CameraView& view) {
  // light space: a rotation looking along the sun, the square snapped to whole texels around the focus,
  // shifted a little along the view so more of what the camera sees in front of the focus is covered
  CameraView light;
  light.eye = Eigen::Vector3d::Zero();
  light.target = -to_light.cast<double>();
  light.up = std::abs(to_light.z()) > 0.99f ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix4f light_view = view_matrix(light);
  const float radius = static_cast<float>(options.shadow_radius);
  const float texel = 2.0f * radius / static_cast<float>(options.shadow_map_size);
  Eigen::Vector3d ahead = view.target - view.eye;
  ahead.z() = 0.0;
  const double ahead_norm = ahead.norm();
  const Eigen::Vector3d middle = ahead_norm > 1e-6
                                     ? Eigen::Vector3d(poses.focus + (0.4 * options.shadow_radius / ahead_norm) * ahead)
                                     : poses.focus;
  Eigen::Vector4f centre = light_view * Eigen::Vector4f(static_cast<float>(middle.x()), static_cast<float>(middle.y()),
                                                        static_cast<float>(middle.z()), 1.0f);
  centre.x() = std::round(centre.x() / texel) * texel;
  centre.y() = std::round(centre.y() / texel) * texel;
  const float depth = 60.0f;  // m towards and away from the sun
  light_view_proj = orthographic(centre.x() - radius, centre.x() + radius, centre.y() - radius, centre.y() + radius,
                                 -centre.z() - depth, -centre.z() + depth) *
                    light_view;
  const Frustum f = frustum_planes(light_view_proj);

  gl.BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  gl.Viewport(0, 0, options.shadow_map_size, options.shadow_map_size);
  gl.ClearDepth(1.0);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_POLYGON_OFFSET_FILL);
  gl.PolygonOffset(1.5f, 2.0f);
  gl.UseProgram(shadow_program);
  gl.UniformMatrix4fv(shu.light_view_proj, 1, GL_FALSE, light_view_proj.data());
  stats.shadow_triangles = options.terrain_casts_shadows ? draw_terrain(f, shu.model, false) : 0;
  if (mesh_vao != 0) {
    gl.BindVertexArray(mesh_vao);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (!object_valid[i] || !objects[i].cast_shadow || !object_in(f, i)) continue;
      draw_mesh(i, shu.model);
      stats.shadow_triangles += meshes[static_cast<std::size_t>(objects[i].mesh)].index_count / 3;
    }
  }
  gl.Disable(GL_POLYGON_OFFSET_FILL);
}

void Renderer::Impl::set_albedo(const Eigen::Vector4f& rgba) {
  const Eigen::Vector3f c = to_linear(rgba.head<3>());
  gl.Uniform4f(su.albedo, c.x(), c.y(), c.z(), rgba.w());
}

void Renderer::Impl::set_scene_uniforms(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& eye) {
  const Eigen::Vector3f horizon = options.sky_horizon;
  gl.UseProgram(scene_program);
  gl.UniformMatrix4fv(su.view_proj, 1, GL_FALSE, view_proj.data());
  gl.UniformMatrix4fv(su.light_view_proj, 1, GL_FALSE, light_view_proj.data());
  gl.Uniform3f(su.to_light, to_light.x(), to_light.y(), to_light.z());
  gl.Uniform3f(su.sun, 1.25f, 1.2f, 1.1f);
  gl.Uniform3f(su.sky_ambient, 0.20f, 0.24f, 0.32f);
  gl.Uniform3f(su.ground_ambient, 0.10f, 0.09f, 0.08f);
  gl.Uniform3f(su.eye, eye.x(), eye.y(), eye.z());
  const Eigen::Vector3f haze = to_linear(horizon);
  gl.Uniform3f(su.haze, haze.x(), haze.y(), haze.z());
  gl.Uniform1f(su.haze_distance, static_cast<float>(options.haze_distance));
  gl.Uniform1i(su.shadow_map, 0);
  gl.Uniform1i(su.normals, 1);
  gl.Uniform1f(su.relief, static_cast<float>(options.terrain_relief));
  gl.Uniform1i(su.normal_map, 0);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, shadow_texture);
  gl.Uniform1f(su.shadow_texel, 1.0f / static_cast<float>(options.shadow_map_size));
  gl.Uniform1f(su.normal_offset,
               3.0f * static_cast<float>(options.shadow_radius) / static_cast<float>(options.shadow_map_size));
}

void Renderer::Impl::draw_objects_and_terrain(const Frustum& f) {
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);
  if (mesh_vao != 0) {
    gl.BindVertexArray(mesh_vao);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (!object_valid[i]) continue;
      if (!object_in(f, i)) {
        ++stats.objects_culled;
        continue;
      }
      set_albedo(objects[i].rgba);
      gl.Uniform1i(su.grid, objects[i].grid_lines && options.ground_grid ? 1 : 0);
      draw_mesh(i, su.model);
      ++stats.objects_drawn;
      stats.triangles += meshes[static_cast<std::size_t>(objects[i].mesh)].index_count / 3;
    }
  }
  gl.Uniform1i(su.grid, options.ground_grid ? 1 : 0);
  stats.triangles += draw_terrain(f, su.model, true);
  gl.Disable(GL_CULL_FACE);
}

void Renderer::Impl::draw_ground_plane(const CameraView& view) {
  // a large quad under the camera target; with heightfields it is pushed back so that coincident terrain
  // wins the depth test (its depth, read_depth, is then biased), else its depth is exact
  const float extent = static_cast<float>(std::max(200.0, 0.8 * view.far_clip));
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  model(0, 0) = model(1, 1) = extent;
  model(0, 3) = std::round(static_cast<float>(view.target.x()));
  model(1, 3) = std::round(static_cast<float>(view.target.y()));
  gl.UniformMatrix4fv(su.model, 1, GL_FALSE, model.data());
  set_albedo(Eigen::Vector4f(options.ground_rgb.x(), options.ground_rgb.y(), options.ground_rgb.z(), 1.0f));
  const bool offset = !terrains.empty();
  if (offset) {
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.0f, 4.0f);
  }
  gl.BindVertexArray(ground_vao);
  gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  if (offset) gl.Disable(GL_POLYGON_OFFSET_FILL);
  stats.triangles += 2;
}

void Renderer::Impl::draw_sky(const Eigen::Matrix4f& view_proj, const Eigen::Vector3f& eye) {
  const Eigen::Vector3f zenith = options.sky_zenith, horizon = options.sky_horizon;
  gl.DepthFunc(GL_LEQUAL);
  gl.DepthMask(GL_FALSE);
  gl.UseProgram(sky_program);
  const Eigen::Matrix4f inverse_view_proj = view_proj.inverse();
  gl.UniformMatrix4fv(sky.inverse_view_proj, 1, GL_FALSE, inverse_view_proj.data());
  gl.Uniform3f(sky.eye, eye.x(), eye.y(), eye.z());
  gl.Uniform3f(sky.zenith, zenith.x(), zenith.y(), zenith.z());
  gl.Uniform3f(sky.horizon, horizon.x(), horizon.y(), horizon.z());
  gl.Uniform3f(sky.to_light, to_light.x(), to_light.y(), to_light.z());
  gl.BindVertexArray(empty_vao);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  gl.DepthMask(GL_TRUE);
  gl.DepthFunc(GL_LESS);
  gl.BindVertexArray(0);
}

void Renderer::Impl::resolve_frame() {
  if (!resolves()) return;  // single samples without the filter: read_rgb reads draw_fbo itself
  if (options.msaa_samples <= 1) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(edge_program);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, draw_texture);
    gl.Uniform1i(eu.image, 0);
    gl.Uniform2f(eu.texel, 1.0f / static_cast<float>(options.width), 1.0f / static_cast<float>(options.height));
    gl.BindVertexArray(empty_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.BindVertexArray(0);
    gl.Enable(GL_DEPTH_TEST);
  } else {  // multisampled: resolved by a blit
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
    gl.BlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height, GL_COLOR_BUFFER_BIT,
                       GL_NEAREST);
  }
}

void Renderer::Impl::read_rgb(std::uint8_t* rgb) {
  if (!context.make_current()) return;
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolves() ? resolve_fbo : draw_fbo);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  context.read_framebuffer(options.width, options.height, rgb);
}

RenderStatus Renderer::Impl::read_depth(float* metres) {
  if (options.msaa_samples > 1) {
    message = "read_depth: the depth buffer is multisampled (read it with msaa_samples = 1)";
    return RenderStatus::kBadInput;
  }
  if (!context.make_current()) {
    message = "read_depth: the GL context cannot be made current";
    return RenderStatus::kContextFailed;
  }
  const int w = options.width, h = options.height;
  depth_scratch.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth_scratch.data());
  // window depth d -> NDC z = 2 d - 1 -> distance along the view axis, inverting the perspective of
  // projection_matrix(): z_eye = 2 n f / ((f + n) - z_ndc (f - n)); d = 1 is nothing drawn (the sky)
  const double n = last_view.near_clip, f = last_view.far_clip;
  for (int y = 0; y < h; ++y) {
    const float* row = depth_scratch.data() + static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w);
    float* out = metres + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) {
      const double d = row[x];
      out[x] = d >= 1.0 ? std::numeric_limits<float>::infinity()
                        : static_cast<float>(2.0 * n * f / ((f + n) - (2.0 * d - 1.0) * (f - n)));
    }
  }
  return RenderStatus::kOk;
}

}  // namespace mobmanip::render
