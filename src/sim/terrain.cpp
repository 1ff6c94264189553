// Terrain and shape generation (no ODE): value-noise and PNG heightfields, rock hulls, primitive meshes.

#include "terrain.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "mobmanip/angles.hpp"
#include "mobmanip/sim/error.hpp"

namespace mobmanip::sim::detail {
namespace {

// a lattice value in [-1, 1] for integer cell (i, j) of one octave, from a hash of (seed, octave, i, j)
double lattice(std::uint64_t seed, int octave, long i, long j) {
  std::uint64_t h = seed * 0x9e3779b97f4a7c15ULL ^ (static_cast<std::uint64_t>(octave) << 56);
  h ^= static_cast<std::uint64_t>(i) * 0xbf58476d1ce4e5b9ULL;
  h ^= static_cast<std::uint64_t>(j) * 0x94d049bb133111ebULL;
  mobmanip::detail::SplitMix64 r(h);
  return 2.0 * r.uniform() - 1.0;
}

double smooth(double t) {
  return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// value noise with quintic interpolation, in [-1, 1]
double value_noise(std::uint64_t seed, int octave, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const long i = static_cast<long>(fx), j = static_cast<long>(fy);
  const double tx = smooth(x - fx), ty = smooth(y - fy);
  const double a = lattice(seed, octave, i, j), b = lattice(seed, octave, i + 1, j);
  const double c = lattice(seed, octave, i, j + 1), d = lattice(seed, octave, i + 1, j + 1);
  return (a + (b - a) * tx) + ((c + (d - c) * tx) - (a + (b - a) * tx)) * ty;
}

void read_png(const HeightfieldSpec& spec, const std::string& world_path, HeightGrid& g) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  auto fail = [&](const std::string& why) {
    png_image_free(&image);
    throw InputError(world_path + ":" + std::to_string(spec.line) + ": heightmap '" + spec.png + "': " + why);
  };
  if (!png_image_begin_read_from_file(&image, spec.png.c_str())) fail(image.message);
  image.format = PNG_FORMAT_GRAY;
  if (image.width < 2 || image.height < 2 || image.width > 4096 || image.height > 4096)
    fail("the image must be between 2x2 and 4096x4096 pixels");
  std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) fail(image.message);
  g.nx = static_cast<int>(image.width);
  g.ny = static_cast<int>(image.height);
  g.heights.resize(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny));
  // image row 0 is the far (+y) edge: world row iy reads image row ny - 1 - iy
  for (int iy = 0; iy < g.ny; ++iy)
    for (int ix = 0; ix < g.nx; ++ix)
      g.heights[static_cast<std::size_t>(iy * g.nx + ix)] =
          spec.amplitude * pixels[static_cast<std::size_t>((g.ny - 1 - iy) * g.nx + ix)] / 255.0;
  png_image_free(&image);
}

}  // namespace

double HeightGrid::height_at(double x, double y) const {
  const double u = (x - centre.x() + 0.5 * size_x) / size_x * (nx - 1);
  const double v = (y - centre.y() + 0.5 * size_y) / size_y * (ny - 1);
  if (!(u >= 0.0 && v >= 0.0 && u <= nx - 1 && v <= ny - 1)) return -std::numeric_limits<double>::infinity();
  const int i = std::min(static_cast<int>(u), nx - 2), j = std::min(static_cast<int>(v), ny - 2);
  const double tu = u - i, tv = v - j;
  auto h = [&](int a, int b) { return heights[static_cast<std::size_t>(b * nx + a)]; };
  const double lo = h(i, j) + (h(i + 1, j) - h(i, j)) * tu;
  const double hi = h(i, j + 1) + (h(i + 1, j + 1) - h(i, j + 1)) * tu;
  return centre.z() + lo + (hi - lo) * tv;
}

HeightGrid make_height_grid(const HeightfieldSpec& spec, const Eigen::Vector2d& spawn_xy,
                            const std::string& world_path) {
  HeightGrid g;
  g.size_x = spec.size.x();
  g.size_y = spec.size.y();
  g.centre = spec.position;
  if (!spec.png.empty()) {
    read_png(spec, world_path, g);
  } else {
    g.nx = spec.samples_x;
    g.ny = spec.samples_y;
    g.heights.assign(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny), 0.0);
    double norm = 0.0;
    for (int o = 0; o < spec.octaves; ++o) norm += std::pow(0.5, o);
    for (int iy = 0; iy < g.ny; ++iy) {
      const double y = g.centre.y() - 0.5 * g.size_y + g.size_y * iy / (g.ny - 1);
      for (int ix = 0; ix < g.nx; ++ix) {
        const double x = g.centre.x() - 0.5 * g.size_x + g.size_x * ix / (g.nx - 1);
        double n = 0.0, amp = 1.0, freq = 1.0 / spec.feature;
        for (int o = 0; o < spec.octaves; ++o) {
          n += amp * value_noise(spec.seed, o, x * freq, y * freq);
          amp *= 0.5;
          freq *= 2.0;
        }
        // peak-to-peak amplitude; fade to flat around the spawn point so the rover starts level
        double h = 0.5 * spec.amplitude * n / norm;
        if (spec.flat_radius > 0.0) {
          const double r = (Eigen::Vector2d(x, y) - spawn_xy).norm() / spec.flat_radius;
          if (r < 2.0) h *= r <= 1.0 ? 0.0 : smooth(r - 1.0);
        }
        g.heights[static_cast<std::size_t>(iy * g.nx + ix)] = h;
      }
    }
  }
  g.min_height = *std::min_element(g.heights.begin(), g.heights.end());
  g.max_height = *std::max_element(g.heights.begin(), g.heights.end());
  return g;
}

ConvexShape convex_hull(const std::vector<Eigen::Vector3d>& points) {
  ConvexShape s;
  s.points = points;
  const int n = static_cast<int>(points.size());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= n;
  double scale = 0.0;
  for (const auto& p : points) scale = std::max(scale, (p - centroid).norm());
  const double eps = 1e-9 * scale;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        Eigen::Vector3d nrm = (points[j] - points[i]).cross(points[k] - points[i]);
        if (nrm.norm() < 1e-12 * scale * scale) continue;
        int above = 0, below = 0;
        for (int m = 0; m < n; ++m) {
          if (m == i || m == j || m == k) continue;
          const double d = nrm.dot(points[m] - points[i]);
          above += d > eps;
          below += d < -eps;
        }
        if (above && below) continue;
        std::array<int, 3> f{i, j, k};
        if (above) {  // the others are on the +n side: flip so that n points outwards
          std::swap(f[1], f[2]);
          nrm = -nrm;
        }
        nrm.normalize();
        s.faces.push_back(f);
        s.planes.emplace_back(nrm.x(), nrm.y(), nrm.z(), nrm.dot(points[i]));
      }
  for (const auto& f : s.faces)  // divergence theorem over the triangles, relative to the centroid
    s.volume += (points[f[0]] - centroid).dot((points[f[1]] - centroid).cross(points[f[2]] - centroid)) / 6.0;
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  s.half_extents = 0.5 * (hi - lo);
  return s;
}

ConvexShape make_rock(mobmanip::detail::SplitMix64& rng, double size) {
  const double r = 0.5 * size;
  const Eigen::Vector3d radii(r * rng.uniform(0.75, 1.0), r * rng.uniform(0.6, 1.0), r * rng.uniform(0.45, 0.8));
  std::vector<Eigen::Vector3d> pts;
  // points spread over the ellipsoid: a jittered Fibonacci sphere, so the hull has no slivers
  const int n = 14;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n + rng.uniform(-0.04, 0.04);
    const double phi = i * 2.399963229728653 + rng.uniform(-0.2, 0.2);
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    pts.emplace_back(radii.x() * rho * std::cos(phi), radii.y() * rho * std::sin(phi), radii.z() * z);
  }
  return convex_hull(pts);
}

SceneMesh box_mesh(const Eigen::Vector3d& size) {
  SceneMesh m;
  const Eigen::Vector3f h = (0.5 * size).cast<float>();
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto base = static_cast<std::uint32_t>(m.vertices.size());
      const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int c = 0; c < 4; ++c) {
        Eigen::Vector3f p;
        p[axis] = sign * h[axis];
        p[u] = su[c] * h[u];
        p[v] = sv[c] * h[v] * static_cast<float>(sign);
        m.vertices.push_back(p);
        m.normals.push_back(n);
      }
      for (std::uint32_t t : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + t);
    }
  return m;
}

SceneMesh cylinder_mesh(double radius, double length, int segments) {
  SceneMesh m;
  const float r = static_cast<float>(radius), hl = static_cast<float>(0.5 * length);
  for (int i = 0; i <= segments; ++i) {  // the side, two rings
    const double a = 2.0 * kPi * i / segments;
    const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
    m.vertices.emplace_back(r * c, r * s, -hl);
    m.vertices.emplace_back(r * c, r * s, hl);
    m.normals.emplace_back(c, s, 0.0f);
    m.normals.emplace_back(c, s, 0.0f);
  }
  for (int i = 0; i < segments; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i);
    for (std::uint32_t t : {a, a + 2, a + 1, a + 1, a + 2, a + 3}) m.indices.push_back(t);
  }
  for (int cap = 0; cap < 2; ++cap) {
    const float z = cap ? hl : -hl, nz = cap ? 1.0f : -1.0f;
    const auto centre = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.emplace_back(0.0f, 0.0f, z);
    m.normals.emplace_back(0.0f, 0.0f, nz);
    for (int i = 0; i <= segments; ++i) {
      const double a = 2.0 * kPi * i / segments;
      m.vertices.emplace_back(r * static_cast<float>(std::cos(a)), r * static_cast<float>(std::sin(a)), z);
      m.normals.emplace_back(0.0f, 0.0f, nz);
    }
    for (int i = 0; i < segments; ++i) {
      const auto a = centre + 1 + static_cast<std::uint32_t>(i);
      if (cap) {
        for (std::uint32_t t : {centre, a, a + 1}) m.indices.push_back(t);
      } else {
        for (std::uint32_t t : {centre, a + 1, a}) m.indices.push_back(t);
      }
    }
  }
  return m;
}

SceneMesh sphere_mesh(double radius, int rings, int segments) {
  SceneMesh m;
  for (int i = 0; i <= rings; ++i) {
    const double th = kPi * i / rings;
    for (int j = 0; j <= segments; ++j) {
      const double ph = 2.0 * kPi * j / segments;
      const Eigen::Vector3f n(static_cast<float>(std::sin(th) * std::cos(ph)),
                              static_cast<float>(std::sin(th) * std::sin(ph)), static_cast<float>(std::cos(th)));
      m.vertices.push_back(static_cast<float>(radius) * n);
      m.normals.push_back(n);
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const auto a = static_cast<std::uint32_t>(i * (segments + 1) + j),
                 b = a + static_cast<std::uint32_t>(segments + 1);
      for (std::uint32_t t : {a, b, a + 1, a + 1, b, b + 1}) m.indices.push_back(t);
    }
  return m;
}

SceneMesh convex_mesh(const ConvexShape& shape) {
  SceneMesh m;
  for (std::size_t f = 0; f < shape.faces.size(); ++f) {
    const Eigen::Vector3f n = shape.planes[f].head<3>().cast<float>();
    for (int c = 0; c < 3; ++c) {
      m.indices.push_back(static_cast<std::uint32_t>(m.vertices.size()));
      m.vertices.push_back(
          shape.points[static_cast<std::size_t>(shape.faces[f][static_cast<std::size_t>(c)])].cast<float>());
      m.normals.push_back(n);
    }
  }
  return m;
}

}  // namespace mobmanip::sim::detail
