#pragma once
/// \file
/// Uniform-grid traversal (Amanatides & Woo 1987, "A fast voxel traversal
/// algorithm for ray tracing") and the two-level grid geometry that the coast
/// and boat indexes share: cells grouped into square blocks, so a ray skips a
/// whole empty block in one step (the idea of Stage's Region / SuperRegion).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "asvsim/world/geometry.hpp"

namespace asvsim {

/// Geometry of a uniform grid: cell (ix, iy) covers
/// [origin.x + ix*cell, origin.x + (ix+1)*cell) x [origin.y + iy*cell, ...).
struct GridGeometry {
  Vec2 origin;        ///< south-west corner [m]
  double cell_m = 1;  ///< side of a cell [m]
  int nx = 0;         ///< cells along x (north)
  int ny = 0;         ///< cells along y (east)

  int cellX(double x) const { return std::clamp(static_cast<int>(std::floor((x - origin.x) / cell_m)), 0, nx - 1); }
  int cellY(double y) const { return std::clamp(static_cast<int>(std::floor((y - origin.y) / cell_m)), 0, ny - 1); }
};

/// Visits, in order along the ray o + t d (d a unit vector), every cell of g
/// that the part t in [t0, t1] crosses. visit(ix, iy, t_enter, t_exit)
/// returns true to stop. Returns true when a visit stopped the walk.
template <class Visit>
bool traverseGrid(const GridGeometry& g, Vec2 o, Vec2 d, double t0, double t1, Visit&& visit) {
  if (g.nx <= 0 || g.ny <= 0) return false;
  // clip the ray to the grid's box (slab test)
  const double lo[2] = {g.origin.x, g.origin.y};
  const double hi[2] = {g.origin.x + g.nx * g.cell_m, g.origin.y + g.ny * g.cell_m};
  const double oc[2] = {o.x, o.y};
  const double dc[2] = {d.x, d.y};
  for (int a = 0; a < 2; ++a) {
    if (dc[a] == 0.0) {
      if (oc[a] < lo[a] || oc[a] >= hi[a]) return false;
    } else {
      double ta = (lo[a] - oc[a]) / dc[a];
      double tb = (hi[a] - oc[a]) / dc[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
  }
  if (t0 > t1) return false;
  const Vec2 p = o + t0 * d;
  int ix = g.cellX(p.x), iy = g.cellY(p.y);
  const int step_x = d.x > 0 ? 1 : -1;
  const int step_y = d.y > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double delta_x = d.x != 0.0 ? g.cell_m / std::abs(d.x) : kInf;
  const double delta_y = d.y != 0.0 ? g.cell_m / std::abs(d.y) : kInf;
  double next_x = kInf, next_y = kInf;
  if (d.x != 0.0) next_x = (g.origin.x + (ix + (step_x > 0 ? 1 : 0)) * g.cell_m - o.x) / d.x;
  if (d.y != 0.0) next_y = (g.origin.y + (iy + (step_y > 0 ? 1 : 0)) * g.cell_m - o.y) / d.y;
  double t = t0;
  while (true) {
    const double t_exit = std::min({next_x, next_y, t1});
    if (visit(ix, iy, t, t_exit)) return true;
    if (t_exit >= t1) return false;
    t = t_exit;
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
    } else {
      iy += step_y;
      next_y += delta_y;
    }
    if (ix < 0 || ix >= g.nx || iy < 0 || iy >= g.ny) return false;
  }
}

/// A grid of cells grouped into blocks of block x block cells.
struct BlockedGrid {
  GridGeometry cells;   ///< the fine grid
  GridGeometry blocks;  ///< the coarse grid (same origin, cell = block * cells.cell_m)
  int block = 8;        ///< cells per block side

  static BlockedGrid make(const Box2& bounds, double cell_m, int block_cells) {
    BlockedGrid b;
    b.block = block_cells;
    const double w = std::max(bounds.max_x - bounds.min_x, cell_m);
    const double h = std::max(bounds.max_y - bounds.min_y, cell_m);
    const int bx = static_cast<int>(std::ceil(w / (cell_m * block_cells)));
    const int by = static_cast<int>(std::ceil(h / (cell_m * block_cells)));
    b.blocks = {{bounds.min_x, bounds.min_y}, cell_m * block_cells, std::max(bx, 1), std::max(by, 1)};
    b.cells = {{bounds.min_x, bounds.min_y}, cell_m, b.blocks.nx * block_cells, b.blocks.ny * block_cells};
    return b;
  }
  int blockIndex(int bx, int by) const { return bx * blocks.ny + by; }
  /// index of a cell inside its block
  int localIndex(int ix, int iy) const { return (ix % block) * block + (iy % block); }
  /// The fine grid restricted to block (bx, by).
  GridGeometry blockCells(int bx, int by) const {
    return {{cells.origin.x + bx * blocks.cell_m, cells.origin.y + by * blocks.cell_m}, cells.cell_m, block, block};
  }

  /// Two-level walk: visit_cell(ix, iy, t_enter, t_exit) for each fine cell
  /// the ray crosses inside a block for which block_used(block_index) is
  /// true; empty blocks are crossed in one step. Returns true when stopped.
  template <class BlockUsed, class Visit>
  bool traverse(Vec2 o, Vec2 d, double t0, double t1, BlockUsed&& block_used, Visit&& visit_cell) const {
    return traverseGrid(blocks, o, d, t0, t1, [&](int bx, int by, double te, double tx) {
      if (!block_used(blockIndex(bx, by))) return false;
      const GridGeometry sub = blockCells(bx, by);
      return traverseGrid(sub, o, d, te, tx, [&](int lx, int ly, double ce, double cx) {
        return visit_cell(bx * block + lx, by * block + ly, ce, cx);
      });
    });
  }
};

}  // namespace asvsim
