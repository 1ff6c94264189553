// The per-frame path allocates nothing once warmed up: Renderer::render + read_rgb, FrameWriter::frame.
// Counts C++ allocations (operator new) in this process; Mesa and libpng use malloc internally and are
// not counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "mobmanip/render/frame_writer.hpp"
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
  const long before = g_allocations.load();
  for (const auto& p : frames) {
    renderer->render(p, camera.update(p));
    renderer->read_rgb(rgb.data());
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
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
  const long before = g_allocations.load();
  for (std::size_t i = 1; i < frames.size(); ++i) ASSERT_EQ(sink.frame(frames[i]), mr::RenderStatus::kOk);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(sink.finish(), 5);
  std::filesystem::remove_all(dir);
}

}  // namespace
