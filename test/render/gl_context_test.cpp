#include "mobmanip/render/gl_context.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "mobmanip/render/primitives.hpp"
#include "mobmanip/render/renderer.hpp"

namespace mr = mobmanip::render;

namespace {

// Draws a red box in front of the camera and checks the centre pixel: the same renderer on any backend.
void expect_renders(mr::GlContext& context) {
  mr::RenderOptions options;
  options.width = 64;
  options.height = 48;
  options.shadow_map_size = 256;
  std::string error;
  auto renderer = mr::Renderer::create(context, options, &error);
  ASSERT_TRUE(renderer) << error;
  mobmanip::sim::SceneDescription scene;
  scene.meshes.push_back(mr::make_box(Eigen::Vector3f(0.5f, 0.5f, 0.5f)));
  mobmanip::sim::SceneObject box;
  box.mesh = 0;
  box.local.translation = Eigen::Vector3d(0, 0, 1);
  box.rgba = Eigen::Vector4f(0.9f, 0.1f, 0.1f, 1.0f);
  scene.objects.push_back(box);
  ASSERT_EQ(renderer->upload(scene), mr::RenderStatus::kOk);
  mr::CameraView view;
  view.eye = Eigen::Vector3d(-4, -1, 2);
  view.target = Eigen::Vector3d(0, 0, 1);
  renderer->render(mobmanip::sim::ScenePoses{}, view);
  std::vector<std::uint8_t> rgb(64 * 48 * 3);
  renderer->read_rgb(rgb.data());
  const std::size_t centre = (24 * 64 + 32) * 3;
  EXPECT_GT(rgb[centre], rgb[centre + 1] + 50) << context.description();
}

TEST(GlContext, OsMesaGivesACoreContext) {
  mr::GlContextOptions options;
  std::string error;
  auto context = mr::create_osmesa_context(options, &error);
  if (!context && error.find("built without") != std::string::npos) GTEST_SKIP() << error;
  ASSERT_TRUE(context) << error;
  EXPECT_TRUE(context->make_current());
  EXPECT_NE(context->get_proc_address("glDrawElementsBaseVertex"), nullptr);
  EXPECT_NE(context->description().find("OSMesa"), std::string::npos);
  expect_renders(*context);
}

TEST(GlContext, OsMesaLegacyFallbackRendersToo) {
  mr::GlContextOptions options;
  options.core_profile = false;  // the path taken when OSMesaCreateContextAttribs is missing or fails
  std::string error;
  auto context = mr::create_osmesa_context(options, &error);
  if (!context && error.find("built without") != std::string::npos) GTEST_SKIP() << error;
  ASSERT_TRUE(context) << error;
  EXPECT_FALSE(context->is_core_profile());
  EXPECT_NE(context->description().find("legacy"), std::string::npos) << context->description();
  expect_renders(*context);
}

TEST(GlContext, EglSurfacelessRendersTheSameScene) {
  mr::GlContextOptions options;
  std::string error;
  auto context = mr::create_egl_context(options, &error);
  if (!context) GTEST_SKIP() << "no EGL surfaceless display here: " << error;
  std::printf("%s\n", context->description().c_str());
  EXPECT_TRUE(context->is_core_profile());
  EXPECT_NE(context->description().find("EGL"), std::string::npos);
  expect_renders(*context);
}

TEST(GlContext, BackendChoice) {
  mr::GlContextOptions options;
  options.backend = mr::GlBackend::kOsMesa;
  std::string error;
  auto context = mr::create_offscreen_context(options, &error);
  if (context) {
    EXPECT_NE(context->description().find("OSMesa"), std::string::npos);
  }
  options.backend = mr::GlBackend::kAuto;
  context = mr::create_offscreen_context(options, &error);
  EXPECT_TRUE(context) << error;
}

}  // namespace
