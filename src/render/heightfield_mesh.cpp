// Heightfield triangulation matching ODE's cell split, tiled with levels of detail and skirts.
#include "mobmanip/render/heightfield_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace mobmanip::render {
namespace {

float spacing_x(const sim::SceneHeightfield& hf) {
  return static_cast<float>(hf.size_x / (hf.samples_x - 1));
}
float spacing_y(const sim::SceneHeightfield& hf) {
  return static_cast<float>(hf.size_y / (hf.samples_y - 1));
}
float height(const sim::SceneHeightfield& hf, int ix, int iy) {
  return hf
      .heights[static_cast<std::size_t>(iy) * static_cast<std::size_t>(hf.samples_x) + static_cast<std::size_t>(ix)];
}

// The sample indices kept along one axis of a tile at a level: a, a + step, ..., always ending at b.
void level_samples(int a, int b, int step, std::vector<int>* out) {
  out->clear();
  for (int i = a; i < b; i += step) out->push_back(i);
  out->push_back(b);
}

// Two counter-clockwise triangles of the cell with corners a (x0, y0), b (x1, y0), c (x0, y1), d (x1, y1).
void push_cell(sim::HeightfieldDiagonal diagonal, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d,
               std::vector<std::uint32_t>* indices) {
  if (diagonal == sim::HeightfieldDiagonal::kOde) {
    indices->insert(indices->end(), {a, b, c, d, c, b});  // cut b-c, as ODE
  } else {
    indices->insert(indices->end(), {a, b, d, a, d, c});  // cut a-d
  }
}

}  // namespace

Eigen::Vector3f heightfield_sample(const sim::SceneHeightfield& hf, int ix, int iy) {
  return Eigen::Vector3f(static_cast<float>(hf.centre.x() - 0.5 * hf.size_x) + static_cast<float>(ix) * spacing_x(hf),
                         static_cast<float>(hf.centre.y() - 0.5 * hf.size_y) + static_cast<float>(iy) * spacing_y(hf),
                         static_cast<float>(hf.centre.z()) + height(hf, ix, iy));
}

bool heightfield_height_at(const sim::SceneHeightfield& hf, double x, double y, double* z) {
  const double u = (x - (hf.centre.x() - 0.5 * hf.size_x)) / (hf.size_x / (hf.samples_x - 1));
  const double v = (y - (hf.centre.y() - 0.5 * hf.size_y)) / (hf.size_y / (hf.samples_y - 1));
  if (u < 0.0 || v < 0.0 || u > hf.samples_x - 1 || v > hf.samples_y - 1) return false;
  const int ix = std::min(static_cast<int>(u), hf.samples_x - 2);
  const int iy = std::min(static_cast<int>(v), hf.samples_y - 2);
  const double fu = u - ix, fv = v - iy;
  const double h00 = height(hf, ix, iy), h10 = height(hf, ix + 1, iy);
  const double h01 = height(hf, ix, iy + 1), h11 = height(hf, ix + 1, iy + 1);
  double h;
  if (hf.diagonal == sim::HeightfieldDiagonal::kOde) {
    h = fu + fv < 1.0 ? h00 + (h10 - h00) * fu + (h01 - h00) * fv
                      : h11 + (h10 - h11) * (1.0 - fv) + (h01 - h11) * (1.0 - fu);
  } else {
    h = fu >= fv ? h00 + (h10 - h00) * fu + (h11 - h10) * fv : h00 + (h01 - h00) * fv + (h11 - h01) * fu;
  }
  *z = hf.centre.z() + h;
  return true;
}

void triangulate_heightfield(const sim::SceneHeightfield& hf, std::vector<std::uint32_t>* indices) {
  const auto nx = static_cast<std::uint32_t>(hf.samples_x);
  for (int iy = 0; iy + 1 < hf.samples_y; ++iy) {
    for (int ix = 0; ix + 1 < hf.samples_x; ++ix) {
      const std::uint32_t a = static_cast<std::uint32_t>(iy) * nx + static_cast<std::uint32_t>(ix);
      push_cell(hf.diagonal, a, a + 1, a + nx, a + nx + 1, indices);
    }
  }
}

TerrainMesh build_terrain_mesh(const sim::SceneHeightfield& hf, int tile_cells, int levels) {
  TerrainMesh mesh;
  const int sx = hf.samples_x, sy = hf.samples_y;
  const auto n = static_cast<std::uint32_t>(sx * sy);
  const float dx = spacing_x(hf), dy = spacing_y(hf);
  tile_cells = std::max(tile_cells, 1);
  mesh.levels = std::max(levels, 1);
  mesh.cell_size = std::max(dx, dy);
  const float skirt = std::max(0.05f, mesh.cell_size * static_cast<float>(1 << (mesh.levels - 1)));

  mesh.positions.resize(2u * n);
  mesh.normals.resize(2u * n);
  for (int iy = 0; iy < sy; ++iy) {
    for (int ix = 0; ix < sx; ++ix) {
      const std::uint32_t i = static_cast<std::uint32_t>(iy * sx + ix);
      mesh.positions[i] = heightfield_sample(hf, ix, iy);
      mesh.positions[i + n] = mesh.positions[i] - Eigen::Vector3f(0.0f, 0.0f, skirt);
      // central differences (one-sided at the border)
      const int xa = std::max(ix - 1, 0), xb = std::min(ix + 1, sx - 1);
      const int ya = std::max(iy - 1, 0), yb = std::min(iy + 1, sy - 1);
      const float dzdx = (height(hf, xb, iy) - height(hf, xa, iy)) / (static_cast<float>(xb - xa) * dx);
      const float dzdy = (height(hf, ix, yb) - height(hf, ix, ya)) / (static_cast<float>(yb - ya) * dy);
      mesh.normals[i] = Eigen::Vector3f(-dzdx, -dzdy, 1.0f).normalized();
      mesh.normals[i + n] = mesh.normals[i];
    }
  }

  std::vector<int> xs, ys, ring;
  for (int ty0 = 0; ty0 < sy - 1; ty0 += tile_cells) {
    for (int tx0 = 0; tx0 < sx - 1; tx0 += tile_cells) {
      TerrainTile tile;
      tile.x0 = tx0;
      tile.y0 = ty0;
      tile.x1 = std::min(tx0 + tile_cells, sx - 1);
      tile.y1 = std::min(ty0 + tile_cells, sy - 1);
      tile.box_min = Eigen::Vector3f::Constant(1e30f);
      tile.box_max = Eigen::Vector3f::Constant(-1e30f);
      for (int iy = tile.y0; iy <= tile.y1; ++iy) {
        for (int ix = tile.x0; ix <= tile.x1; ++ix) {
          const Eigen::Vector3f& p = mesh.positions[static_cast<std::size_t>(iy * sx + ix)];
          tile.box_min = tile.box_min.cwiseMin(p);
          tile.box_max = tile.box_max.cwiseMax(p);
        }
      }
      tile.box_min.z() -= skirt;
      for (int level = 0; level < mesh.levels; ++level) {
        const int step = 1 << level;
        tile.first.push_back(static_cast<std::uint32_t>(mesh.indices.size()));
        level_samples(tile.x0, tile.x1, step, &xs);
        level_samples(tile.y0, tile.y1, step, &ys);
        auto at = [sx](int ix, int iy) { return static_cast<std::uint32_t>(iy * sx + ix); };
        for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
          for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
            push_cell(hf.diagonal, at(xs[i], ys[j]), at(xs[i + 1], ys[j]), at(xs[i], ys[j + 1]),
                      at(xs[i + 1], ys[j + 1]), &mesh.indices);
          }
        }
        // skirts: the perimeter counter-clockwise from above, each edge hung down by `skirt`, facing out
        ring.clear();
        for (int x : xs) ring.push_back(static_cast<int>(at(x, tile.y0)));
        for (std::size_t j = 1; j < ys.size(); ++j) ring.push_back(static_cast<int>(at(tile.x1, ys[j])));
        for (std::size_t i = xs.size() - 1; i-- > 0;) ring.push_back(static_cast<int>(at(xs[i], tile.y1)));
        for (std::size_t j = ys.size() - 1; j-- > 0;) ring.push_back(static_cast<int>(at(tile.x0, ys[j])));
        for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
          const auto a = static_cast<std::uint32_t>(ring[k]), b = static_cast<std::uint32_t>(ring[k + 1]);
          mesh.indices.insert(mesh.indices.end(), {a, a + n, b + n, a, b + n, b});
        }
        tile.count.push_back(static_cast<std::uint32_t>(mesh.indices.size()) - tile.first.back());
      }
      mesh.tiles.push_back(std::move(tile));
    }
  }
  return mesh;
}

}  // namespace mobmanip::render
