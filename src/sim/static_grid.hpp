#pragma once
// A uniform grid over the static obstacles, for the broad phase of moving geoms against them (internal).
//
// ODE's spaces do not fit this case: dSpaceCollide2 of one geom against a quadtree space visits every
// geom in it (the child-block overlap test is disabled in ODE 0.16), and hash and SAP spaces re-insert
// every geom on every call. Static geoms never move, so the grid is built once: each geom is listed in the
// cells its bounding box covers; a query visits the cells of the moving geom's box, tests each candidate
// box once (a stamp per geom) and calls back on overlaps. Geoms without a useful box (planes,
// heightfields, boxes larger than `max_cells` cells) are always candidates. No allocation after build().
// Memory is bounded whatever the world's extent: the cell grows (doubling from `cell`) until the grid has
// at most kMaxGridCells cells and kMaxGridItems (geom, cell) entries.

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace mobmanip::sim::detail {

class StaticGrid {
 public:
  static constexpr double kMaxGridCells = 1 << 20;  // 4 MB of row starts
  static constexpr double kMaxGridItems = 1 << 22;  // 16 MB of entries

  /// Lists the geoms (their boxes as they are now) in cells of `cell` metres.
  void build(const std::vector<dGeomID>& geoms, double cell = 0.5, int max_cells = 4096) {
    cell_ = cell;
    always_.clear();
    always_boxes_.clear();
    boxes_.clear();
    bounded_.clear();
    double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
    for (dGeomID g : geoms) {
      std::array<dReal, 6> b;
      dGeomGetAABB(g, b.data());
      const bool finite = std::isfinite(b[0]) && std::isfinite(b[1]) && std::isfinite(b[2]) && std::isfinite(b[3]);
      const double cells = finite ? std::ceil((b[1] - b[0]) / cell) * std::ceil((b[3] - b[2]) / cell) : 1e300;
      const int cls = dGeomGetClass(g);
      if (!finite || cells > max_cells || cls == dPlaneClass || cls == dHeightfieldClass) {
        always_.push_back(g);
        always_boxes_.push_back(b);  // infinite sides overlap everything
        continue;
      }
      bounded_.push_back(g);
      boxes_.push_back(b);
      lo_x = std::min(lo_x, static_cast<double>(b[0]));
      hi_x = std::max(hi_x, static_cast<double>(b[1]));
      lo_y = std::min(lo_y, static_cast<double>(b[2]));
      hi_y = std::max(hi_y, static_cast<double>(b[3]));
    }
    nx_ = ny_ = 0;
    start_.assign(1, 0);
    items_.clear();
    stamp_.assign(bounded_.size(), 0);
    if (bounded_.empty()) return;
    x0_ = lo_x;
    y0_ = lo_y;
    while (grid_cells(hi_x - lo_x, hi_y - lo_y) > kMaxGridCells || grid_items() > kMaxGridItems) cell_ *= 2.0;
    nx_ = static_cast<int>(std::ceil((hi_x - lo_x) / cell_)) + 1;
    ny_ = static_cast<int>(std::ceil((hi_y - lo_y) / cell_)) + 1;
    // counting pass, then fill (compressed rows: cell c holds items_[start_[c] .. start_[c + 1]))
    std::vector<int> count(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
    for_each_cell_of(boxes_, [&](int, int c) { ++count[static_cast<std::size_t>(c)]; });
    start_.assign(count.size() + 1, 0);
    for (std::size_t c = 0; c < count.size(); ++c) start_[c + 1] = start_[c] + count[c];
    items_.assign(static_cast<std::size_t>(start_.back()), 0);
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for_each_cell_of(boxes_,
                     [&](int i, int c) { items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = i; });
  }

  /// Calls `on_pair(static_geom)` for every static geom whose box overlaps g's (and every unbounded one).
  template <class OnPair>
  void query(dGeomID g, OnPair on_pair) {
    std::array<dReal, 6> b;
    dGeomGetAABB(g, b.data());
    for (std::size_t a = 0; a < always_.size(); ++a)
      if (overlap(always_boxes_[a], b)) on_pair(always_[a]);
    if (nx_ == 0) return;
    const int i0 = clamp_x(b[0]), i1 = clamp_x(b[1]), j0 = clamp_y(b[2]), j1 = clamp_y(b[3]);
    if (b[1] < x0_ || b[3] < y0_ || b[0] > x0_ + nx_ * cell_ || b[2] > y0_ + ny_ * cell_) return;
    ++epoch_;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const int c = j * nx_ + i;
        for (int k = start_[static_cast<std::size_t>(c)]; k < start_[static_cast<std::size_t>(c) + 1]; ++k) {
          const int item = items_[static_cast<std::size_t>(k)];
          if (stamp_[static_cast<std::size_t>(item)] == epoch_) continue;
          stamp_[static_cast<std::size_t>(item)] = epoch_;
          if (overlap(boxes_[static_cast<std::size_t>(item)], b)) on_pair(bounded_[static_cast<std::size_t>(item)]);
        }
      }
  }

  std::size_t bounded_count() const { return bounded_.size(); }
  /// The cell size the grid chose (m): `cell` of build(), or larger for a wide world.
  double cell_size() const { return cell_; }
  /// Cells of the grid.
  std::size_t cell_count() const { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_); }

 private:
  static bool overlap(const std::array<dReal, 6>& s, const std::array<dReal, 6>& b) {
    return !(s[0] > b[1] || s[1] < b[0] || s[2] > b[3] || s[3] < b[2] || s[4] > b[5] || s[5] < b[4]);
  }
  // the cell index of a coordinate, clamped in floating point first: no out-of-range conversion to int
  static int clamp_index(double u, int n) {
    return static_cast<int>(std::clamp(std::floor(u), 0.0, static_cast<double>(n - 1)));
  }
  int clamp_x(double x) const { return clamp_index((x - x0_) / cell_, nx_); }
  int clamp_y(double y) const { return clamp_index((y - y0_) / cell_, ny_); }
  double grid_cells(double width, double height) const {
    return (std::ceil(width / cell_) + 1.0) * (std::ceil(height / cell_) + 1.0);
  }
  double grid_items() const {  // (geom, cell) entries at the current cell size
    double n = 0.0;
    for (const auto& b : boxes_)
      n += (std::floor((b[1] - b[0]) / cell_) + 2.0) * (std::floor((b[3] - b[2]) / cell_) + 2.0);
    return n;
  }
  template <class F>
  void for_each_cell_of(const std::vector<std::array<dReal, 6>>& boxes, F f) const {
    for (std::size_t n = 0; n < boxes.size(); ++n) {
      const auto& b = boxes[n];
      for (int j = clamp_y(b[2]); j <= clamp_y(b[3]); ++j)
        for (int i = clamp_x(b[0]); i <= clamp_x(b[1]); ++i) f(static_cast<int>(n), j * nx_ + i);
    }
  }

  double cell_ = 0.5, x0_ = 0.0, y0_ = 0.0;
  int nx_ = 0, ny_ = 0;
  unsigned epoch_ = 0;
  std::vector<dGeomID> always_, bounded_;
  std::vector<std::array<dReal, 6>> boxes_, always_boxes_;
  std::vector<int> start_, items_;
  std::vector<unsigned> stamp_;
};

}  // namespace mobmanip::sim::detail
