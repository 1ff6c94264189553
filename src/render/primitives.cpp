// Box, cylinder and rock meshes.
#include "mobmanip/render/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>

namespace mobmanip::render {
namespace {

constexpr float kTwoPi = 6.28318530717958647692f;

void push_triangle(sim::SceneMesh* m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m->indices.insert(m->indices.end(), {a, b, c});
}

}  // namespace

sim::SceneMesh make_box(const Eigen::Vector3f& h) {
  sim::SceneMesh m;
  // each face: its normal n and two in-plane axes u, v with u x v = n (counter-clockwise seen from outside)
  for (int face = 0; face < 6; ++face) {
    const int n_axis = face / 2;
    const float sign = face % 2 == 0 ? 1.0f : -1.0f;
    Eigen::Vector3f n = Eigen::Vector3f::Zero();
    n[n_axis] = sign;
    Eigen::Vector3f u = Eigen::Vector3f::Zero();
    u[(n_axis + 1) % 3] = 1.0f;
    const Eigen::Vector3f v = n.cross(u);
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      const Eigen::Vector3f p = n + c[0] * u + c[1] * v;
      m.vertices.push_back(p.cwiseProduct(h));
      m.normals.push_back(n);
    }
    push_triangle(&m, base, base + 1, base + 2);
    push_triangle(&m, base, base + 2, base + 3);
  }
  return m;
}

sim::SceneMesh make_cylinder(float radius, float length, int segments) {
  sim::SceneMesh m;
  const float hz = 0.5f * length;
  const auto s = static_cast<std::uint32_t>(segments);
  for (std::uint32_t i = 0; i < s; ++i) {  // side: two rings with radial normals
    const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(s);
    const Eigen::Vector3f r(std::cos(a), std::sin(a), 0.0f);
    m.vertices.push_back(radius * r + Eigen::Vector3f(0, 0, -hz));
    m.vertices.push_back(radius * r + Eigen::Vector3f(0, 0, hz));
    m.normals.push_back(r);
    m.normals.push_back(r);
  }
  for (std::uint32_t i = 0; i < s; ++i) {
    const std::uint32_t j = (i + 1) % s;
    push_triangle(&m, 2 * i, 2 * j, 2 * j + 1);
    push_triangle(&m, 2 * i, 2 * j + 1, 2 * i + 1);
  }
  for (int cap = 0; cap < 2; ++cap) {  // caps: a fan around a centre vertex
    const float z = cap == 0 ? -hz : hz;
    const Eigen::Vector3f n(0, 0, cap == 0 ? -1.0f : 1.0f);
    const auto centre = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.emplace_back(0.0f, 0.0f, z);
    m.normals.push_back(n);
    for (std::uint32_t i = 0; i < s; ++i) {
      const float a = kTwoPi * static_cast<float>(i) / static_cast<float>(s);
      m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
      m.normals.push_back(n);
    }
    for (std::uint32_t i = 0; i < s; ++i) {
      const std::uint32_t a = centre + 1 + i, b = centre + 1 + (i + 1) % s;
      if (cap == 0) {
        push_triangle(&m, centre, b, a);
      } else {
        push_triangle(&m, centre, a, b);
      }
    }
  }
  return m;
}

sim::SceneMesh make_rock(float radius, std::uint32_t seed, int subdivisions, float roughness) {
  // icosahedron
  const float t = (1.0f + std::sqrt(5.0f)) * 0.5f;
  std::vector<Eigen::Vector3f> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : p) v.normalize();
  std::vector<std::uint32_t> tri = {0, 11, 5,  0, 5,  1, 0, 1, 7, 0, 7,  10, 0, 10, 11, 1, 5, 9, 5, 11,
                                    4, 11, 10, 2, 10, 7, 6, 7, 1, 8, 3,  9,  4, 3,  4,  2, 3, 2, 6, 3,
                                    6, 8,  3,  8, 9,  4, 9, 5, 2, 4, 11, 6,  2, 10, 8,  6, 7, 9, 8, 1};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      p.push_back((p[a] + p[b]).normalized());
      const auto k = static_cast<std::uint32_t>(p.size() - 1);
      midpoints.emplace(key, k);
      return k;
    };
    std::vector<std::uint32_t> next;
    for (std::size_t i = 0; i < tri.size(); i += 3) {
      const std::uint32_t a = tri[i], b = tri[i + 1], c = tri[i + 2];
      const std::uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    tri.swap(next);
  }
  // a few random lobes make the shape irregular but smooth
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  Eigen::Vector3f lobes[5];
  float weights[5];
  for (int i = 0; i < 5; ++i) {
    lobes[i] = Eigen::Vector3f(unit(rng), unit(rng), unit(rng)).normalized();
    weights[i] = roughness * unit(rng);
  }
  sim::SceneMesh m;
  for (const auto& v : p) {
    float r = 1.0f;
    for (int i = 0; i < 5; ++i) r += weights[i] * std::pow(std::max(v.dot(lobes[i]), 0.0f), 3.0f);
    Eigen::Vector3f q = radius * r * v;
    q.z() = std::max(q.z(), -0.3f * radius);  // flat-ish base
    m.vertices.push_back(q);
  }
  // outward winding: the shape is star-shaped about the origin
  for (std::size_t i = 0; i < tri.size(); i += 3) {
    const Eigen::Vector3f& a = m.vertices[tri[i]];
    const Eigen::Vector3f n = (m.vertices[tri[i + 1]] - a).cross(m.vertices[tri[i + 2]] - a);
    if (n.dot(a + m.vertices[tri[i + 1]] + m.vertices[tri[i + 2]]) < 0.0f) std::swap(tri[i + 1], tri[i + 2]);
  }
  m.indices = tri;
  m.normals.assign(m.vertices.size(), Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i < tri.size(); i += 3) {
    const Eigen::Vector3f& a = m.vertices[tri[i]];
    const Eigen::Vector3f n = (m.vertices[tri[i + 1]] - a).cross(m.vertices[tri[i + 2]] - a);
    for (int k = 0; k < 3; ++k) m.normals[tri[i + static_cast<std::size_t>(k)]] += n;
  }
  for (auto& n : m.normals) n.normalize();
  return m;
}

}  // namespace mobmanip::render
