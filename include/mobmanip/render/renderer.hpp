#pragma once
/// \file
/// \brief Draws a SceneDescription from per-frame ScenePoses into an off-screen RGB image.
///
/// Pipeline per frame: a depth-only shadow pass from the sun (orthographic, centred on the focus, snapped
/// to whole shadow texels so shadows do not shimmer as the camera moves; meshes, and heightfields when
/// terrain_casts_shadows), then the colour pass, roughly front to back so the early depth test skips
/// hidden fragments: meshes (frustum-culled by bounding sphere), heightfields (tiled, frustum-culled,
/// level of detail by projected cell size, full resolution near the focus, shaded with a full-resolution
/// normal texture), the ground plane with a 1 m / 10 m grid, overlay polylines, and last the sky gradient
/// where nothing else was drawn. Anti-aliasing: a post-process edge filter by default, or 4x MSAA
/// (msaa_samples = 4; about 4x the rasterisation cost on llvmpipe). Shading: Lambert from one directional
/// light plus a sky/ground hemisphere ambient, shadow lookups with a 3x3-texel tent PCF (four hardware
/// bilinear comparisons), distance haze, gamma 2.
///
/// The renderer never allocates on the per-frame path once the first frame has sized its scratch buffers
/// (overlay vertices grow to the largest frame seen).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "mobmanip/render/camera.hpp"
#include "mobmanip/render/gl_context.hpp"
#include "mobmanip/render/status.hpp"
#include "mobmanip/sim/scene.hpp"

namespace mobmanip::render {

/// Image and quality options.
struct RenderOptions {
  int width = 640;   ///< px
  int height = 480;  ///< px
  /// Multisample anti-aliasing samples (1 = off). 4 gives the best edges but costs about 4x the
  /// rasterisation time on llvmpipe; the default uses the edge filter instead.
  int msaa_samples = 1;
  /// Post-process edge anti-aliasing (luma-edge-directed blend) when msaa_samples is 1.
  bool edge_antialiasing = true;
  bool shadows = true;
  /// Shadow-map comparisons per pixel: 4 (a 3 x 3 texel tent, soft edges) or 1 (one bilinear
  /// comparison, a 2 x 2 texel filter: about a sixth of a 1280 x 720 frame's CPU time less on llvmpipe).
  int shadow_taps = 4;
  int shadow_map_size = 1024;          ///< texels per side
  bool terrain_casts_shadows = false;  ///< heightfields in the shadow pass (self-shadowing relief)
  double shadow_radius = 10.0;         ///< m, half-width of the square around the focus that receives shadows
  bool terrain_lod = true;             ///< coarser terrain tiles far from the eye
  double terrain_lod_pixels = 16.0;    ///< px, the largest projected cell size a coarse level may have
  double terrain_exact_radius = 4.0;   ///< m, tiles this close to the focus (horizontally) stay at full resolution
  int terrain_tile_cells = 16;         ///< cells per terrain tile side
  /// Slope exaggeration in the terrain's shading (not its geometry): under a high sun, gentle relief
  /// otherwise shades almost flat. 1 = physically true slopes.
  double terrain_relief = 1.5;
  bool ground_grid = true;  ///< 1 m grid lines on the ground plane and the heightfields
  Eigen::Vector3f sky_zenith{0.22f, 0.42f, 0.78f};
  Eigen::Vector3f sky_horizon{0.78f, 0.85f, 0.93f};
  Eigen::Vector3f ground_rgb{0.62f, 0.60f, 0.56f};
  Eigen::Vector3f overlay_rgb{1.0f, 0.35f, 0.1f};
  double overlay_width_px = 3.0;  ///< px, width of overlay polylines
  double haze_distance = 100.0;   ///< m, distance d at which the haze reaches 50 % (haze = d^2 / (d^2 + this^2))
};

/// What the last frame drew (for tests, benchmarks and tuning).
struct RenderStats {
  int objects_drawn = 0, objects_culled = 0;
  int terrain_tiles_drawn = 0, terrain_tiles_culled = 0;
  long long triangles = 0;         ///< colour pass
  long long shadow_triangles = 0;  ///< shadow pass
};

/// \brief Off-screen renderer bound to one GlContext (which must outlive it).
///
/// Usage: `create`, `upload` the scene once, then per frame `render` and `read_rgb`.
class Renderer {
 public:
  /// \brief Makes the context current, loads GL, compiles shaders and creates the framebuffers.
  /// \param[out] error Why it failed (when null is returned).
  static std::unique_ptr<Renderer> create(GlContext& context, const RenderOptions& options, std::string* error);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// \brief Uploads the static scene (meshes, heightfields) to GPU buffers; replaces a previous upload.
  /// \return kBadInput (with message()) for an object whose mesh index is out of range or a malformed heightfield.
  RenderStatus upload(const sim::SceneDescription& scene);
  /// Draws one frame. Objects attached to a body index missing from poses.bodies are skipped.
  void render(const sim::ScenePoses& poses, const CameraView& view);
  /// \brief Reads the last frame back.
  /// \param[out] rgb width * height * 3 bytes, top row first.
  void read_rgb(std::uint8_t* rgb);
  /// \brief Reads the last frame's depth: each pixel's distance from the eye along the viewing direction
  /// (m; the camera's z, not the ray length), +inf where nothing was drawn. Needs msaa_samples = 1. In a
  /// scene with heightfields the ground plane is drawn pushed back (polygon offset) so that terrain level
  /// with it wins: there the visible ground plane reads farther than it is; every other surface is exact.
  /// \param[out] metres width * height floats, top row first (as read_rgb).
  /// \return kOk; kBadInput (with message()) for a multisampled renderer.
  RenderStatus read_depth(float* metres);

  const RenderOptions& options() const;
  const RenderStats& stats() const;
  /// The message of the last failed call.
  const std::string& message() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace mobmanip::render
