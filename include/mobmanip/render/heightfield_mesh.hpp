#pragma once
/// \file
/// \brief Triangulation of a SceneHeightfield exactly as ODE's dGeomHeightfield cuts its cells, in tiles
///        with coarser levels of detail for distant terrain.
///
/// Sample (ix, iy) sits at world x = centre.x - size_x / 2 + ix * size_x / (samples_x - 1) (likewise y) and
/// z = centre.z + heights[iy * samples_x + ix]. Cell (ix, iy) spans samples ix..ix+1 and iy..iy+1. With the
/// ODE diagonal (HeightfieldDiagonal::kOde) its triangles are, counter-clockwise seen from above,
///   {(ix, iy), (ix+1, iy), (ix, iy+1)} and {(ix+1, iy+1), (ix, iy+1), (ix+1, iy)},
/// i.e. the cut joins (ix+1, iy) and (ix, iy+1): the same surface ODE's GetHeight and its colliders use
/// (u + v < 1 picks the first triangle). Level of detail l keeps every 2^l-th sample (and always the last
/// one) and cuts the coarse cells along the same diagonal, so level 0 is exact and coarser levels are
/// the same shape seen from far away.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "mobmanip/sim/scene.hpp"

namespace mobmanip::render {

/// One tile: a rectangle of cells with one index range per level of detail.
struct TerrainTile {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< sample index range [x0, x1] x [y0, y1]
  Eigen::Vector3f box_min, box_max;    ///< m, world axis-aligned bounds (including skirts)
  /// Per level: first index and index count in TerrainMesh::indices (surface followed by skirts).
  std::vector<std::uint32_t> first, count;
};

/// GPU-ready terrain: vertices 0..n-1 are the samples, n..2n-1 the same lowered by the skirt depth.
struct TerrainMesh {
  std::vector<Eigen::Vector3f> positions;  ///< m, world
  std::vector<Eigen::Vector3f> normals;    ///< unit, smooth (central differences of the samples)
  std::vector<std::uint32_t> indices;      ///< triangles, counter-clockwise from above
  std::vector<TerrainTile> tiles;
  int levels = 1;          ///< levels of detail per tile (0 = full resolution)
  float cell_size = 0.0f;  ///< m, the larger of the two sample spacings
};

/// World position of sample (ix, iy).
Eigen::Vector3f heightfield_sample(const sim::SceneHeightfield& hf, int ix, int iy);

/// \brief The surface height at world (x, y) by the same rule as ODE (z of the triangle under the point).
/// \return false outside the grid.
bool heightfield_height_at(const sim::SceneHeightfield& hf, double x, double y, double* z);

/// \brief Appends the full-resolution triangles of a heightfield (no tiles, no skirts) to indices,
///        with vertex index iy * samples_x + ix.
void triangulate_heightfield(const sim::SceneHeightfield& hf, std::vector<std::uint32_t>* indices);

/// \brief Builds the tiled terrain with `levels` levels of detail.
/// \param[in] tile_cells Cells per tile side.
/// \param[in] levels Levels of detail (1 = full resolution only).
TerrainMesh build_terrain_mesh(const sim::SceneHeightfield& hf, int tile_cells = 32, int levels = 4);

}  // namespace mobmanip::render
