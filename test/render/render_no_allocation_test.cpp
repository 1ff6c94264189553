// The per-frame path allocates nothing once warmed up: Renderer::render + read_rgb, FrameWriter::frame,
// SensorCameraRenderer::render.
// Counts C++ allocations (operator new) in this process; Mesa and libpng use malloc internally and are
// not counted. Each test also makes one allocation on purpose in its counted region, which must be counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "mobmanip/render/frame_writer.hpp"
#include "mobmanip/render/sensor_camera_renderer.hpp"
#include "test_scenes.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace mr = mobmanip::render;
namespace ms = mobmanip::sim;

namespace {

ms::SceneDescription scene_with_everything() {
  return mr::testing::box_scene(true);
}
ms::ScenePoses poses_at(double t) {
  return mr::testing::box_poses(t, 1.0);
}

// The operator new calls f makes.
template <class F>
long allocations_of(F&& f) {
  const long before = g_allocations.load();
  f();
  return g_allocations.load() - before;
}

// One operator new (and its delete) that the optimiser cannot remove.
void allocate_on_purpose() {
  int* volatile p = new int(3);
  delete p;
}

TEST(NoAllocation, RendererFrame) {
  std::string error;
  mr::GlContextOptions co;
  co.width = 96;
  co.height = 64;
  auto context = mr::create_offscreen_context(co, &error);
  ASSERT_TRUE(context) << error;
  mr::RenderOptions options;
  options.width = 96;
  options.height = 64;
  options.shadow_map_size = 256;
  auto renderer = mr::Renderer::create(*context, options, &error);
  ASSERT_TRUE(renderer) << error;
  ASSERT_EQ(renderer->upload(scene_with_everything()), mr::RenderStatus::kOk);
  std::vector<std::uint8_t> rgb(96 * 64 * 3);
  mr::CameraRig camera;
  std::vector<ms::ScenePoses> frames;
  for (int i = 0; i < 5; ++i) frames.push_back(poses_at(0.1 * i));
  renderer->render(frames[0], camera.update(frames[0]));  // warm-up sizes the scratch buffers
  renderer->read_rgb(rgb.data());
  EXPECT_EQ(allocations_of([&] {
              for (const auto& p : frames) {
                renderer->render(p, camera.update(p));
                renderer->read_rgb(rgb.data());
              }
            }),
            0);
  // the counter counts: the same frames with one allocation of our own in the middle report exactly it
  EXPECT_EQ(allocations_of([&] {
              for (std::size_t i = 0; i < frames.size(); ++i) {
                renderer->render(frames[i], camera.update(frames[i]));
                if (i == 2) allocate_on_purpose();
                renderer->read_rgb(rgb.data());
              }
            }),
            1);
}

// A sensor camera's image (render, RGB and depth read back) allocates nothing after its first.
TEST(NoAllocation, SensorCameraImage) {
  std::string error;
  if (!mr::create_offscreen_context(mr::GlContextOptions{}, &error)) GTEST_SKIP() << error;
  ms::CameraSensorSpec spec;
  spec.name = "cam";
  spec.width = 80;
  spec.height = 60;
  mr::SensorCameraRenderer cameras;
  cameras.begin(scene_with_everything(), {spec}, "test.world");
  ms::CameraImage image;
  image.width = spec.width;
  image.height = spec.height;
  image.rgb.resize(3 * spec.pixels());
  image.depth.resize(spec.pixels());
  image.pose.translation = Eigen::Vector3d(-3.0, 0.0, 1.0);
  std::vector<ms::ScenePoses> frames;
  for (int i = 0; i < 5; ++i) frames.push_back(poses_at(0.1 * i));
  cameras.render(0, frames[0], image);  // warm-up
  EXPECT_EQ(allocations_of([&] {
              for (const auto& p : frames) cameras.render(0, p, image);
            }),
            0);
  EXPECT_EQ(allocations_of([&] {
              for (std::size_t i = 0; i < frames.size(); ++i) {
                cameras.render(0, frames[i], image);
                if (i == 2) allocate_on_purpose();
              }
            }),
            1);
}

TEST(NoAllocation, FrameWriterFrame) {
  const auto dir = std::filesystem::temp_directory_path() / "mobmanip_no_alloc_frames";
  std::filesystem::remove_all(dir);
  mr::FrameWriterOptions options;
  options.frames_dir = dir.string();
  options.render.width = 96;
  options.render.height = 64;
  options.render.shadow_map_size = 256;
  mr::FrameWriter sink(options);
  ASSERT_EQ(sink.begin(scene_with_everything()), mr::RenderStatus::kOk) << sink.message();
  std::vector<ms::ScenePoses> frames;
  for (int i = 0; i < 5; ++i) frames.push_back(poses_at(0.1 * i));
  ASSERT_EQ(sink.frame(frames[0]), mr::RenderStatus::kOk);
  EXPECT_EQ(allocations_of([&] {
              for (std::size_t i = 1; i < 3; ++i) ASSERT_EQ(sink.frame(frames[i]), mr::RenderStatus::kOk);
            }),
            0);
  // the counter counts: two more frames with one allocation of our own between them report exactly it
  EXPECT_EQ(allocations_of([&] {
              ASSERT_EQ(sink.frame(frames[3]), mr::RenderStatus::kOk);
              allocate_on_purpose();
              ASSERT_EQ(sink.frame(frames[4]), mr::RenderStatus::kOk);
            }),
            1);
  EXPECT_EQ(sink.finish(), 5);
  std::filesystem::remove_all(dir);
}

}  // namespace
