// Pixel checks of a known scene: a raised box (a rover body) on the ground plane under a low sun.
#include "mobmanip/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mobmanip/render/primitives.hpp"

namespace mr = mobmanip::render;
namespace ms = mobmanip::sim;

namespace {

constexpr int kWidth = 160, kHeight = 120;
const Eigen::Vector3d kBoxHalf(0.5, 0.3, 0.2);
const Eigen::Vector3d kBoxCentre(0.0, 0.0, 0.5);  // 0.3 m of clearance under the box

struct Rgb {
  int r, g, b;
  int sum() const { return r + g + b; }
};

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    mr::GlContextOptions co;
    co.width = kWidth;
    co.height = kHeight;
    context_ = mr::create_osmesa_context(co, &error);
    ASSERT_TRUE(context_) << error;
    scene_.meshes.push_back(mr::make_box(kBoxHalf.cast<float>()));
    ms::SceneObject box;
    box.mesh = 0;
    box.body = 0;
    box.rgba = Eigen::Vector4f(0.85f, 0.15f, 0.1f, 1.0f);
    scene_.objects.push_back(box);
    scene_.sun_direction = Eigen::Vector3d(-1.0, -0.5, -1.0);  // light from +x, +y, above
    scene_.body_names = {"chassis"};
    poses_.bodies.resize(1);
    poses_.bodies[0].translation = kBoxCentre;
    poses_.focus = kBoxCentre;
    view_.eye = Eigen::Vector3d(4.0, -4.0, 2.2);
    view_.target = Eigen::Vector3d(0.0, 0.0, 0.3);
  }

  std::vector<std::uint8_t> render(const mr::RenderOptions& options) {
    std::string error;
    auto renderer = mr::Renderer::create(*context_, options, &error);
    EXPECT_TRUE(renderer) << error;
    if (!renderer) return {};
    EXPECT_EQ(renderer->upload(scene_), mr::RenderStatus::kOk) << renderer->message();
    renderer->render(poses_, view_);
    std::vector<std::uint8_t> rgb(static_cast<std::size_t>(kWidth * kHeight * 3));
    renderer->read_rgb(rgb.data());
    stats_ = renderer->stats();
    return rgb;
  }

  static mr::RenderOptions small_options() {
    mr::RenderOptions o;
    o.width = kWidth;
    o.height = kHeight;
    o.shadow_map_size = 1024;
    o.shadow_radius = 6.0;
    return o;
  }

  static Rgb pixel(const std::vector<std::uint8_t>& rgb, int x, int y) {
    const std::size_t i = static_cast<std::size_t>((y * kWidth + x) * 3);
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }

  // mean over a 3x3 patch around the projection of a world point
  Rgb at(const std::vector<std::uint8_t>& rgb, const Eigen::Vector3d& world) const {
    Eigen::Vector2d p;
    EXPECT_TRUE(mr::project_to_pixel(view_, kWidth, kHeight, world, &p));
    const int cx = static_cast<int>(p.x()), cy = static_cast<int>(p.y());
    Rgb s{0, 0, 0};
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Rgb q = pixel(rgb, std::clamp(cx + dx, 0, kWidth - 1), std::clamp(cy + dy, 0, kHeight - 1));
        s = {s.r + q.r, s.g + q.g, s.b + q.b};
      }
    }
    return {s.r / 9, s.g / 9, s.b / 9};
  }

  // The unit ray through pixel (px, py), from the camera basis (independent of the GL path).
  Eigen::Vector3d pixel_ray(double px, double py) const {
    const Eigen::Vector3d forward = (view_.target - view_.eye).normalized();
    const Eigen::Vector3d right = forward.cross(view_.up).normalized();
    const Eigen::Vector3d up = right.cross(forward);
    const double t = std::tan(0.5 * view_.fov_y);
    const double sx = (2.0 * px / kWidth - 1.0) * t * kWidth / kHeight;
    const double sy = (1.0 - 2.0 * py / kHeight) * t;
    return (forward + sx * right + sy * up).normalized();
  }

  // Does the ray through pixel (px, py) hit the box? Built from the camera basis, independent of the GL path.
  bool ray_hits_box(double px, double py) const {
    const Eigen::Vector3d d = pixel_ray(px, py);
    double t0 = 0.0, t1 = 1e9;
    for (int a = 0; a < 3; ++a) {
      const double lo = kBoxCentre[a] - kBoxHalf[a], hi = kBoxCentre[a] + kBoxHalf[a];
      double ta = (lo - view_.eye[a]) / d[a], tb = (hi - view_.eye[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t0 <= t1;
  }

  static bool is_box_red(const Rgb& c) { return c.r > c.g + 30 && c.r > c.b + 30; }

  std::unique_ptr<mr::GlContext> context_;
  ms::SceneDescription scene_;
  ms::ScenePoses poses_;
  mr::CameraView view_;
  mr::RenderStats stats_;
};

TEST_F(RendererTest, SilhouetteIsWhereTheProjectionPutsIt) {
  const auto rgb = render(small_options());
  ASSERT_FALSE(rgb.empty());
  int inside = 0, outside = 0, checked = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const double cx = x + 0.5, cy = y + 0.5;
      const bool hit = ray_hits_box(cx, cy);
      // skip pixels within 3 px of the silhouette edge (the edge filter blends up to 3 px along edges)
      bool edge = false;
      for (double o : {-3.0, -1.5, 1.5, 3.0}) {
        edge = edge || ray_hits_box(cx + o, cy) != hit || ray_hits_box(cx, cy + o) != hit;
      }
      if (edge) continue;
      ++checked;
      const bool red = is_box_red(pixel(rgb, x, y));
      const Rgb c = pixel(rgb, x, y);
      EXPECT_EQ(red, hit) << "pixel " << x << ", " << y << " = " << c.r << " " << c.g << " " << c.b;
      (hit ? inside : outside)++;
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 10000);
  EXPECT_EQ(stats_.objects_drawn, 1);
}

// Depth: where a pixel's ray meets the ground plane z = 0, the distance along the view axis is the ray's
// length to the plane times its cosine to the axis; the sky (rays above the horizon) is infinitely far.
TEST_F(RendererTest, DepthIsTheGroundsDistanceAlongTheViewAxis) {
  std::string error;
  auto renderer = mr::Renderer::create(*context_, small_options(), &error);
  ASSERT_TRUE(renderer) << error;
  ASSERT_EQ(renderer->upload(scene_), mr::RenderStatus::kOk);
  renderer->render(poses_, view_);
  std::vector<float> depth(static_cast<std::size_t>(kWidth * kHeight));
  ASSERT_EQ(renderer->read_depth(depth.data()), mr::RenderStatus::kOk) << renderer->message();
  const Eigen::Vector3d forward = (view_.target - view_.eye).normalized();
  int ground = 0, sky = 0;
  for (int y = 0; y < kHeight; y += 7) {
    for (int x = 0; x < kWidth; x += 7) {
      const double cx = x + 0.5, cy = y + 0.5;
      bool near_box = false;
      for (double o : {-2.0, 0.0, 2.0}) near_box = near_box || ray_hits_box(cx + o, cy) || ray_hits_box(cx, cy + o);
      if (near_box) continue;  // the box and its silhouette: the ground test is about the plane
      const Eigen::Vector3d d = pixel_ray(cx, cy);
      const float got = depth[static_cast<std::size_t>(y * kWidth + x)];
      if (d.z() >= -1e-3) {
        if (d.z() > 0.02) {
          EXPECT_TRUE(std::isinf(got)) << x << ", " << y;
          ++sky;
        }
        continue;
      }
      const double along_axis = (-view_.eye.z() / d.z()) * d.dot(forward);
      if (along_axis > 0.5 * view_.far_clip) continue;
      EXPECT_NEAR(got, along_axis, 2e-3 * along_axis) << x << ", " << y;
      ++ground;
    }
  }
  EXPECT_GT(ground, 100);
  EXPECT_GT(sky, 10);
  mr::RenderOptions msaa = small_options();
  msaa.msaa_samples = 4;
  auto multisampled = mr::Renderer::create(*context_, msaa, &error);
  ASSERT_TRUE(multisampled) << error;
  EXPECT_EQ(multisampled->read_depth(depth.data()), mr::RenderStatus::kBadInput);
}

TEST_F(RendererTest, SkyAboveGroundBelow) {
  const auto rgb = render(small_options());
  ASSERT_FALSE(rgb.empty());
  // a direction 5 deg above the horizon, straight ahead
  Eigen::Vector3d ahead = view_.target - view_.eye;
  ahead.z() = 0.0;
  const Eigen::Vector3d up_sky =
      view_.eye + 100.0 * ahead.normalized() + Eigen::Vector3d(0, 0, 100.0 * std::tan(0.087));
  const Rgb sky = at(rgb, up_sky);
  EXPECT_GT(sky.b, sky.r + 20) << "blue sky above the horizon";
  // ground far from the box and its shadow: grey, not sky blue
  const Rgb ground = at(rgb, Eigen::Vector3d(1.5, -2.5, 0.0));
  EXPECT_LT(std::abs(ground.r - ground.b), 40);
  EXPECT_GT(ground.sum(), 200);
}

TEST_F(RendererTest, LitFaceIsBrighterThanTheFaceAwayFromTheSun) {
  const auto rgb = render(small_options());
  ASSERT_FALSE(rgb.empty());
  const Rgb lit = at(rgb, kBoxCentre + Eigen::Vector3d(kBoxHalf.x(), 0.0, 0.0));    // +x faces the sun
  const Rgb dark = at(rgb, kBoxCentre + Eigen::Vector3d(0.0, -kBoxHalf.y(), 0.0));  // -y faces away
  EXPECT_TRUE(is_box_red(lit));
  EXPECT_TRUE(is_box_red(dark));
  EXPECT_GT(lit.sum(), dark.sum() + 60) << "lit " << lit.sum() << " dark " << dark.sum();
}

TEST_F(RendererTest, BoxCastsAShadowOnTheGround) {
  // the ground point whose ray towards the sun passes through the box centre, and a lit one beside it
  const Eigen::Vector3d to_light = -scene_.sun_direction.normalized();
  const Eigen::Vector3d shadowed = kBoxCentre - to_light * (kBoxCentre.z() / to_light.z());
  const Eigen::Vector3d lit = shadowed + Eigen::Vector3d(0.0, -1.5, 0.0);
  const auto with = render(small_options());
  ASSERT_FALSE(with.empty());
  const Rgb s = at(with, shadowed), l = at(with, lit);
  EXPECT_LT(s.sum(), 0.75 * l.sum()) << "shadow " << s.sum() << " lit " << l.sum();

  auto no_shadow_options = small_options();
  no_shadow_options.shadows = false;
  const auto without = render(no_shadow_options);
  const Rgb s2 = at(without, shadowed), l2 = at(without, lit);
  EXPECT_GT(s2.sum(), 0.9 * l2.sum()) << "without shadows both points are lit";
}

// One bilinear comparison instead of the 3 x 3 tent: the same shadow, only its edge drawn differently;
// without the edge filter the frame is read where it was drawn (no resolve pass) and is otherwise the same.
TEST_F(RendererTest, OneTapShadowsDifferOnlyAtTheShadowsEdge) {
  const Eigen::Vector3d to_light = -scene_.sun_direction.normalized();
  const Eigen::Vector3d shadowed = kBoxCentre - to_light * (kBoxCentre.z() / to_light.z());
  const Eigen::Vector3d lit = shadowed + Eigen::Vector3d(0.0, -1.5, 0.0);
  auto options = small_options();
  options.edge_antialiasing = false;
  const auto tent = render(options);
  options.shadow_taps = 1;
  const auto one = render(options);
  ASSERT_FALSE(tent.empty());
  ASSERT_FALSE(one.empty());
  const Rgb s = at(one, shadowed), l = at(one, lit);
  EXPECT_LT(s.sum(), 0.75 * l.sum()) << "shadow " << s.sum() << " lit " << l.sum();
  EXPECT_EQ(at(tent, shadowed).sum(), s.sum());  // inside the shadow and in the light: the same
  EXPECT_EQ(at(tent, lit).sum(), l.sum());
  long differ = 0;
  for (std::size_t i = 0; i < one.size(); i += 3) differ += one[i] != tent[i] || one[i + 1] != tent[i + 1];
  EXPECT_GT(differ, 0) << "the filter changed";
  EXPECT_LT(differ, kWidth * kHeight / 50) << "only along the shadow's outline";

  options.shadow_taps = 2;
  std::string error;
  EXPECT_FALSE(mr::Renderer::create(*context_, options, &error));
  EXPECT_EQ(error, "render: shadow_taps must be 1 or 4, not 2");
}

TEST_F(RendererTest, ObjectsOutsideTheViewAreCulled) {
  poses_.bodies[0].translation = view_.eye + 3.0 * (view_.eye - view_.target).normalized();  // behind the eye
  const auto rgb = render(small_options());
  ASSERT_FALSE(rgb.empty());
  EXPECT_EQ(stats_.objects_drawn, 0);
  EXPECT_EQ(stats_.objects_culled, 1);
}

TEST_F(RendererTest, OverlayLineIsDrawn) {
  poses_.overlay_lines.push_back({Eigen::Vector3d(1.0, -1.5, 0.0), Eigen::Vector3d(2.5, -1.5, 0.0)});
  auto options = small_options();
  options.overlay_width_px = 4.0;
  const auto rgb = render(options);
  ASSERT_FALSE(rgb.empty());
  Eigen::Vector2d p;
  ASSERT_TRUE(mr::project_to_pixel(view_, kWidth, kHeight, Eigen::Vector3d(1.75, -1.5, 0.0), &p));
  const Rgb c = pixel(rgb, static_cast<int>(p.x()), static_cast<int>(p.y()));
  EXPECT_GT(c.r, 200);
  EXPECT_LT(c.b, 80);

  // a second line in its own colour (the arm's target line, say)
  poses_.overlay_lines.push_back({Eigen::Vector3d(1.0, -2.5, 0.0), Eigen::Vector3d(2.5, -2.5, 0.0)});
  poses_.overlay_rgb = {options.overlay_rgb, Eigen::Vector3f(0.1f, 0.8f, 1.0f)};
  const auto two = render(options);
  ASSERT_TRUE(mr::project_to_pixel(view_, kWidth, kHeight, Eigen::Vector3d(1.75, -2.5, 0.0), &p));
  const Rgb cyan = pixel(two, static_cast<int>(p.x()), static_cast<int>(p.y()));
  EXPECT_GT(cyan.b, 200);
  EXPECT_LT(cyan.r, 80);
}

TEST_F(RendererTest, MultisampledImageAgrees) {
  auto options = small_options();
  options.msaa_samples = 4;
  const auto rgb = render(options);
  ASSERT_FALSE(rgb.empty());
  EXPECT_TRUE(is_box_red(at(rgb, kBoxCentre + Eigen::Vector3d(0.0, 0.0, kBoxHalf.z()))));
  const Rgb sky = pixel(rgb, kWidth / 2, 2);  // the top row looks above the horizon
  EXPECT_GT(sky.b, sky.r + 20);
  const Rgb lit = at(rgb, kBoxCentre + Eigen::Vector3d(kBoxHalf.x(), 0.0, 0.0));
  const Rgb dark = at(rgb, kBoxCentre + Eigen::Vector3d(0.0, -kBoxHalf.y(), 0.0));
  EXPECT_GT(lit.sum(), dark.sum() + 60);
}

// A Gaussian hill lit from +x: the slope facing the sun is brighter, the hill is where the projection puts it.
TEST_F(RendererTest, HeightfieldIsShadedFromItsSlopes) {
  ms::SceneHeightfield hf;
  hf.samples_x = hf.samples_y = 41;
  hf.size_x = hf.size_y = 8.0;
  for (int iy = 0; iy < 41; ++iy) {
    for (int ix = 0; ix < 41; ++ix) {
      const double x = -4.0 + 0.2 * ix, y = -4.0 + 0.2 * iy;
      hf.heights.push_back(static_cast<float>(1.2 * std::exp(-(x * x + y * y) / 2.0)));
    }
  }
  hf.rgba = Eigen::Vector4f(0.3f, 0.7f, 0.3f, 1.0f);
  scene_.heightfields.push_back(hf);
  scene_.objects.clear();
  scene_.sun_direction = Eigen::Vector3d(-1.0, 0.0, -1.0);
  view_.eye = Eigen::Vector3d(0.0, -7.0, 3.5);
  view_.target = Eigen::Vector3d(0.0, 0.0, 0.5);
  const auto rgb = render(small_options());
  ASSERT_FALSE(rgb.empty());
  auto hill = [](double x) { return Eigen::Vector3d(x, 0.0, 1.2 * std::exp(-x * x / 2.0)); };
  const Rgb top = at(rgb, hill(0.0)), sunny = at(rgb, hill(1.0)), away = at(rgb, hill(-1.0));
  for (const Rgb& c : {top, sunny, away}) EXPECT_GT(c.g, c.r + 20) << "green terrain";
  EXPECT_GT(sunny.sum(), away.sum() + 60) << "sunny " << sunny.sum() << " away " << away.sum();
  EXPECT_GT(stats_.terrain_tiles_drawn, 0);
}

// What is drawn is what collides: one cell with only its (+x, +y) corner raised 1 m. With ODE's cut the
// surface at the cell centre is at 0 and a small box there shows from above; with the mirrored cut the
// surface there is at 0.5 m and buries it.
TEST_F(RendererTest, DrawnHeightfieldFollowsTheRequestedDiagonal) {
  ms::SceneHeightfield hf;
  hf.samples_x = hf.samples_y = 2;
  hf.size_x = hf.size_y = 2.0;
  hf.heights = {0.0f, 0.0f, 0.0f, 1.0f};
  hf.rgba = Eigen::Vector4f(0.3f, 0.7f, 0.3f, 1.0f);
  scene_.heightfields.push_back(hf);
  scene_.ground_plane = false;
  scene_.meshes[0] = mr::make_box(Eigen::Vector3f(0.1f, 0.1f, 0.1f));
  poses_.bodies[0].translation = Eigen::Vector3d(0.0, 0.0, 0.25);  // top at 0.35 m
  view_.eye = Eigen::Vector3d(0.0, 0.0, 5.0);
  view_.target = Eigen::Vector3d::Zero();
  view_.up = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d box_top(0.0, 0.0, 0.35);
  auto options = small_options();
  options.edge_antialiasing = false;

  scene_.heightfields[0].diagonal = ms::HeightfieldDiagonal::kOde;
  EXPECT_TRUE(is_box_red(at(render(options), box_top))) << "ODE's cut: the box stands above the surface";
  scene_.heightfields[0].diagonal = ms::HeightfieldDiagonal::kMirrored;
  const Rgb buried = at(render(options), box_top);
  EXPECT_FALSE(is_box_red(buried));
  EXPECT_GT(buried.g, buried.r) << "mirrored cut: terrain (green) covers the box";
}

TEST_F(RendererTest, DistantTerrainUsesCoarserLevels) {
  ms::SceneHeightfield hf;
  hf.samples_x = hf.samples_y = 257;
  hf.size_x = hf.size_y = 64.0;
  hf.heights.assign(257u * 257u, 0.0f);
  scene_.heightfields.push_back(hf);
  view_.eye = Eigen::Vector3d(-4.0, 0.0, 2.0);
  view_.target = Eigen::Vector3d(10.0, 0.0, 0.0);
  auto options = small_options();
  options.terrain_lod = false;
  render(options);
  const long long full = stats_.triangles;
  options.terrain_lod = true;
  render(options);
  EXPECT_LT(stats_.triangles, full / 2) << "lod " << stats_.triangles << " full " << full;
  EXPECT_GT(stats_.terrain_tiles_culled, 0) << "tiles behind the eye are culled";
}

TEST_F(RendererTest, GridLinesOnObjectsThatAskForThem) {
  // a 3 x 3 m slab (a stair tread) seen from above: the x = 1 m grid line crosses its top
  scene_.meshes[0] = mr::make_box(Eigen::Vector3f(1.5f, 1.5f, 0.25f));
  scene_.objects[0].body = -1;
  scene_.objects[0].local.translation = Eigen::Vector3d(0.5, 0.5, 0.25);
  scene_.objects[0].rgba = Eigen::Vector4f(0.8f, 0.8f, 0.8f, 1.0f);
  view_.eye = Eigen::Vector3d(0.5, 0.5, 6.0);
  view_.target = Eigen::Vector3d(0.5, 0.5, 0.0);
  view_.up = Eigen::Vector3d::UnitY();
  auto options = small_options();
  options.shadows = false;
  const Eigen::Vector3d on_line(1.0, 0.3, 0.5), between(0.5, 0.3, 0.5);
  auto rgb = render(options);
  EXPECT_NEAR(at(rgb, on_line).sum(), at(rgb, between).sum(), 6) << "no grid by default";
  scene_.objects[0].grid_lines = true;
  rgb = render(options);
  EXPECT_LT(at(rgb, on_line).sum() + 20, at(rgb, between).sum());
}

// A tilted red box seen against the sky: without anti-aliasing every pixel is box or sky; the edge filter
// and MSAA both leave blended pixels along the slanted silhouette.
TEST_F(RendererTest, AntiAliasingBlendsSilhouetteEdges) {
  scene_.ground_plane = false;
  poses_.bodies[0].rotation = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX()).toRotationMatrix();
  view_.eye = Eigen::Vector3d(3.0, -1.0, 0.2);
  view_.target = kBoxCentre;
  auto blended = [&](const mr::RenderOptions& options) {
    const auto rgb = render(options);
    int count = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const Rgb c = pixel(rgb, x, y);
        if (c.g > 110 && c.g < 150 && c.r > c.g) ++count;  // between the box (g < 80) and the sky (g > 180)
      }
    }
    return count;
  };
  auto options = small_options();
  options.edge_antialiasing = false;
  const int none = blended(options);
  options.edge_antialiasing = true;
  const int filtered = blended(options);
  options.msaa_samples = 4;
  const int multisampled = blended(options);
  std::printf("blended pixels: none %d, edge filter %d, msaa %d\n", none, filtered, multisampled);
  EXPECT_LE(none, 2);
  EXPECT_GT(filtered, none + 8) << "none " << none << " edge filter " << filtered;
  EXPECT_GT(multisampled, none + 8) << "none " << none << " msaa " << multisampled;
}

TEST_F(RendererTest, BadMeshIndexIsRejected) {
  std::string error;
  auto renderer = mr::Renderer::create(*context_, small_options(), &error);
  ASSERT_TRUE(renderer) << error;
  scene_.objects[0].mesh = 3;
  EXPECT_EQ(renderer->upload(scene_), mr::RenderStatus::kBadInput);
  EXPECT_NE(renderer->message().find("mesh 3"), std::string::npos);
}

}  // namespace
