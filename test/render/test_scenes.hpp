#pragma once
// Small scenes shared by the render tests.

#include "mobmanip/render/primitives.hpp"
#include "mobmanip/sim/scene.hpp"

namespace mobmanip::render::testing {

/// A 1.0 x 0.6 x 0.4 m box on body 0 ("chassis"), optionally beside a rock and over a flat heightfield.
inline sim::SceneDescription box_scene(bool with_rock_and_terrain = false) {
  sim::SceneDescription scene;
  scene.meshes.push_back(make_box(Eigen::Vector3f(0.5f, 0.3f, 0.2f)));
  sim::SceneObject box;
  box.mesh = 0;
  box.body = 0;
  scene.objects.push_back(box);
  scene.body_names = {"chassis"};
  if (with_rock_and_terrain) {
    scene.meshes.push_back(make_rock(0.3f, 1));
    sim::SceneObject rock;
    rock.mesh = 1;
    rock.local.translation = Eigen::Vector3d(2.0, 1.0, 0.2);
    scene.objects.push_back(rock);
    sim::SceneHeightfield hf;
    hf.samples_x = hf.samples_y = 33;
    hf.size_x = hf.size_y = 16.0;
    hf.heights.assign(33u * 33u, 0.1f);
    scene.heightfields.push_back(hf);
  }
  return scene;
}

/// The box driving along +x at `speed` m/s, 0.5 m up, the cameras' focus on it; with an overlay polyline.
inline sim::ScenePoses box_poses(double t, double speed = 0.5) {
  sim::ScenePoses p;
  p.time = t;
  p.bodies.resize(1);
  p.bodies[0].translation = Eigen::Vector3d(speed * t, 0.0, 0.5);
  p.focus = p.bodies[0].translation;
  p.overlay_lines.push_back({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(2, 1, 0)});
  return p;
}

}  // namespace mobmanip::render::testing
