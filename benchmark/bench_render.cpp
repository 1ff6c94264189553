// Rendering throughput: 640x480 frames of a rocks-like scene (a 257 x 257 heightfield, 60 rocks and a
// 20-mesh rover) with shadows, a chase camera following the rover, read-back included.
// Reports frames per second ("fps"). llvmpipe threads: LP_NUM_THREADS (default here: 2, the machine's cores).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "mobmanip/render/heightfield_mesh.hpp"
#include "mobmanip/render/primitives.hpp"
#include "mobmanip/render/renderer.hpp"

namespace {

namespace mr = mobmanip::render;
namespace ms = mobmanip::sim;

// Smooth value noise: a few octaves of bilinearly interpolated random lattices.
float terrain_height(float x, float y) {
  float h = 0.0f, amplitude = 0.6f, frequency = 0.08f;
  for (int octave = 0; octave < 4; ++octave) {
    h += amplitude * std::sin(frequency * x + 1.7f * static_cast<float>(octave)) *
         std::cos(frequency * 1.3f * y + 0.9f * static_cast<float>(octave));
    amplitude *= 0.45f;
    frequency *= 2.1f;
  }
  return h;
}

struct RocksScene {
  ms::SceneDescription scene;
  int rover_body = 0;
};

RocksScene make_rocks_scene() {
  RocksScene r;
  ms::SceneDescription& s = r.scene;
  ms::SceneHeightfield hf;
  hf.samples_x = hf.samples_y = 257;
  hf.size_x = hf.size_y = 64.0;  // 0.25 m cells
  for (int iy = 0; iy < 257; ++iy) {
    for (int ix = 0; ix < 257; ++ix) {
      hf.heights.push_back(
          terrain_height(-32.0f + 0.25f * static_cast<float>(ix), -32.0f + 0.25f * static_cast<float>(iy)));
    }
  }
  s.heightfields.push_back(hf);

  std::mt19937 rng(42);
  std::uniform_real_distribution<float> where(-20.0f, 20.0f), size(0.12f, 0.45f);
  for (int i = 0; i < 60; ++i) {
    s.meshes.push_back(mr::make_rock(size(rng), static_cast<std::uint32_t>(i), 2));
    ms::SceneObject rock;
    rock.mesh = static_cast<int>(s.meshes.size()) - 1;
    const float x = where(rng), y = where(rng);
    double z = 0.0;
    mr::heightfield_height_at(hf, x, y, &z);
    rock.local.translation = Eigen::Vector3d(x, y, z);
    rock.rgba = Eigen::Vector4f(0.52f, 0.47f, 0.42f, 1.0f);
    s.objects.push_back(rock);
  }

  // the rover: chassis, mast, 3 arm links, 2 rockers, 2 bogies, 6 wheels, 4 wheel forks = 20 meshes on 1 body
  auto add = [&](ms::SceneMesh mesh, const Eigen::Vector3d& at, const Eigen::Matrix3d& rotation, Eigen::Vector4f rgba) {
    s.meshes.push_back(std::move(mesh));
    ms::SceneObject o;
    o.mesh = static_cast<int>(s.meshes.size()) - 1;
    o.body = r.rover_body;
    o.local.translation = at;
    o.local.rotation = rotation;
    o.rgba = rgba;
    s.objects.push_back(o);
  };
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d wheel_axis = Eigen::AngleAxisd(1.5707963, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector4f body_rgb(0.85f, 0.82f, 0.75f, 1.0f), dark(0.18f, 0.18f, 0.2f, 1.0f),
      metal(0.6f, 0.6f, 0.62f, 1.0f);
  add(mr::make_box(Eigen::Vector3f(0.45f, 0.3f, 0.12f)), Eigen::Vector3d(0, 0, 0.0), I, body_rgb);
  add(mr::make_cylinder(0.03f, 0.5f, 12), Eigen::Vector3d(0.3, 0.15, 0.37), I, metal);
  add(mr::make_box(Eigen::Vector3f(0.2f, 0.03f, 0.03f)), Eigen::Vector3d(0.25, -0.1, 0.2), I, metal);
  add(mr::make_box(Eigen::Vector3f(0.15f, 0.025f, 0.025f)), Eigen::Vector3d(0.55, -0.1, 0.3), I, metal);
  add(mr::make_box(Eigen::Vector3f(0.05f, 0.04f, 0.04f)), Eigen::Vector3d(0.72, -0.1, 0.3), I, dark);
  for (int side = -1; side <= 1; side += 2) {
    add(mr::make_box(Eigen::Vector3f(0.35f, 0.025f, 0.03f)), Eigen::Vector3d(0.1, side * 0.36, -0.1), I, metal);
    add(mr::make_box(Eigen::Vector3f(0.22f, 0.025f, 0.03f)), Eigen::Vector3d(-0.25, side * 0.36, -0.2), I, metal);
  }
  for (int i = 0; i < 6; ++i) {
    const double x = -0.45 + 0.45 * (i % 3), y = (i < 3 ? 1 : -1) * 0.42;
    add(mr::make_cylinder(0.13f, 0.1f, 20), Eigen::Vector3d(x, y, -0.3), wheel_axis, dark);
  }
  for (int i = 0; i < 4; ++i) {
    const double x = i % 2 == 0 ? -0.45 : 0.45, y = (i < 2 ? 1 : -1) * 0.36;
    add(mr::make_box(Eigen::Vector3f(0.02f, 0.02f, 0.1f)), Eigen::Vector3d(x, y, -0.2), I, metal);
  }
  s.body_names = {"rover"};
  s.ground_plane = false;
  return r;
}

// CPU seconds used by the whole process (the calling thread and llvmpipe's rasteriser threads).
double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// The rover's pose at time t: a slow arc over the terrain.
ms::ScenePoses rover_poses(const ms::SceneHeightfield& hf, double t) {
  ms::ScenePoses p;
  p.time = t;
  const double yaw = 0.05 * t;
  const Eigen::Vector2d xy(-10.0 + 8.0 * std::sin(0.05 * t) * 10.0 / 8.0, -3.0 + 10.0 * (1.0 - std::cos(0.05 * t)));
  double z = 0.0;
  mr::heightfield_height_at(hf, xy.x(), xy.y(), &z);
  p.bodies.resize(1);
  p.bodies[0].translation = Eigen::Vector3d(xy.x(), xy.y(), z + 0.45);
  p.bodies[0].rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.focus = p.bodies[0].translation;
  p.focus_yaw = yaw;
  return p;
}

void BM_RenderRocks(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "2", 0);
  mr::RenderOptions options;  // 640 x 480, shadows, edge anti-aliasing, terrain LOD
  options.msaa_samples = static_cast<int>(state.range(0));
  options.shadows = state.range(1) != 0;
  std::string error;
  mr::GlContextOptions context_options;
  context_options.width = options.width;
  context_options.height = options.height;
  auto context = mr::create_osmesa_context(context_options, &error);
  if (!context) {
    state.SkipWithError(error.c_str());
    return;
  }
  auto renderer = mr::Renderer::create(*context, options, &error);
  if (!renderer) {
    state.SkipWithError(error.c_str());
    return;
  }
  const RocksScene rocks = make_rocks_scene();
  if (renderer->upload(rocks.scene) != mr::RenderStatus::kOk) {
    state.SkipWithError(renderer->message().c_str());
    return;
  }
  mr::CameraRig camera;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(options.width * options.height * 3));
  double t = 0.0;
  long long triangles = 0;
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) {
    const ms::ScenePoses poses = rover_poses(rocks.scene.heightfields[0], t);
    renderer->render(poses, camera.update(poses));
    renderer->read_rgb(rgb.data());
    benchmark::DoNotOptimize(rgb.data());
    triangles += renderer->stats().triangles + renderer->stats().shadow_triangles;
    t += 1.0 / 30.0;
  }
  const double frames = static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // load-independent cost: CPU ms per frame over all threads (2 idle cores give about 2000 / this fps)
  state.counters["cpu_ms"] = 1e3 * (process_cpu_seconds() - cpu_start) / frames;
  state.counters["triangles"] = static_cast<double>(triangles) / frames;
}
// msaa:1 is the default path (edge-filter anti-aliasing); msaa:4 is 4x multisampling.
BENCHMARK(BM_RenderRocks)
    ->ArgNames({"msaa", "shadows"})
    ->Args({1, 1})
    ->Args({4, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

}  // namespace
