#pragma once
/// \file
/// \brief Simple meshes (box, cylinder, rock) for tests, benchmarks and placeholder geometry; m.

#include <cstdint>

#include "mobmanip/sim/scene.hpp"

namespace mobmanip::render {

/// An axis-aligned box centred on the origin, flat-shaded (24 vertices), half extents in m.
sim::SceneMesh make_box(const Eigen::Vector3f& half_extents);
/// A closed cylinder along z centred on the origin (smooth sides, flat caps).
sim::SceneMesh make_cylinder(float radius, float length, int segments = 24);
/// A rock: an icosphere of `subdivisions` levels (20 * 4^s triangles) with its radius perturbed by up to
/// +-roughness (fraction), flattened at the bottom; deterministic for a seed.
sim::SceneMesh make_rock(float radius, std::uint32_t seed, int subdivisions = 2, float roughness = 0.3f);

}  // namespace mobmanip::render
