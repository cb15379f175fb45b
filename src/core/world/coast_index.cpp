#include "asvsim/world/coast_index.hpp"

#include <algorithm>
#include <cassert>

namespace asvsim {

CoastIndex::CoastIndex(std::vector<Segment> edges, const Box2& bounds, double cell_m, int block_cells)
    : edges_(std::move(edges)), grid_(BlockedGrid::make(bounds, cell_m, block_cells)) {
  const GridGeometry& g = grid_.cells;
  const std::size_t n_blocks = static_cast<std::size_t>(grid_.blocks.nx) * static_cast<std::size_t>(grid_.blocks.ny);
  const std::size_t per_block = static_cast<std::size_t>(block_cells) * static_cast<std::size_t>(block_cells);

  // 1. which fine cells each edge crosses (walked with the same DDA the rays use)
  std::vector<std::pair<std::uint64_t, std::uint32_t>> cell_edge;  // (global cell index, edge)
  cell_edge.reserve(edges_.size() * 4);
  for (std::uint32_t e = 0; e < edges_.size(); ++e) {
    const Segment& s = edges_[e];
    const Vec2 v = s.b - s.a;
    const double len = norm(v);
    auto add = [&](int ix, int iy) {
      cell_edge.emplace_back(static_cast<std::uint64_t>(ix) * static_cast<std::uint64_t>(g.ny) + static_cast<std::uint64_t>(iy), e);
    };
    if (len == 0.0) {
      add(g.cellX(s.a.x), g.cellY(s.a.y));
      continue;
    }
    const Vec2 d = (1.0 / len) * v;
    add(g.cellX(s.a.x), g.cellY(s.a.y));
    add(g.cellX(s.b.x), g.cellY(s.b.y));
    traverseGrid(g, s.a, d, 0.0, len, [&](int ix, int iy, double, double) {
      add(ix, iy);
      return false;
    });
  }
  std::sort(cell_edge.begin(), cell_edge.end());
  cell_edge.erase(std::unique(cell_edge.begin(), cell_edge.end()), cell_edge.end());

  // 2. used blocks and their cell lists (CSR per block)
  block_slot_.assign(n_blocks, -1);
  block_land_.assign(n_blocks, 0);
  auto blockOfCell = [&](std::uint64_t c) {
    const int ix = static_cast<int>(c / static_cast<std::uint64_t>(g.ny));
    const int iy = static_cast<int>(c % static_cast<std::uint64_t>(g.ny));
    return std::pair<int, int>{ix, iy};
  };
  for (const auto& ce : cell_edge) {
    const auto [ix, iy] = blockOfCell(ce.first);
    const std::size_t b = static_cast<std::size_t>(grid_.blockIndex(ix / block_cells, iy / block_cells));
    if (block_slot_[b] < 0) {
      block_slot_[b] = static_cast<std::int32_t>(blocks_.size());
      blocks_.push_back({static_cast<std::uint32_t>(blocks_.size() * (per_block + 1))});
    }
  }
  used_blocks_ = blocks_.size();
  // count edges per cell
  std::vector<std::uint32_t> counts(blocks_.size() * per_block, 0);
  auto slotIndex = [&](int ix, int iy) {
    const std::size_t b = static_cast<std::size_t>(grid_.blockIndex(ix / block_cells, iy / block_cells));
    return static_cast<std::size_t>(block_slot_[b]) * per_block + static_cast<std::size_t>(grid_.localIndex(ix, iy));
  };
  for (const auto& ce : cell_edge) {
    const auto [ix, iy] = blockOfCell(ce.first);
    ++counts[slotIndex(ix, iy)];
  }
  cell_offsets_.assign(blocks_.size() * (per_block + 1), 0);
  std::uint32_t running = 0;
  for (std::size_t s = 0; s < blocks_.size(); ++s) {
    for (std::size_t l = 0; l < per_block; ++l) {
      cell_offsets_[s * (per_block + 1) + l] = running;
      running += counts[s * per_block + l];
    }
    cell_offsets_[s * (per_block + 1) + per_block] = running;
  }
  cell_edges_.assign(running, 0);
  std::vector<std::uint32_t> fill(blocks_.size() * per_block, 0);
  for (const auto& ce : cell_edge) {
    const auto [ix, iy] = blockOfCell(ce.first);
    const std::size_t si = slotIndex(ix, iy);
    const std::size_t s = si / per_block, l = si % per_block;
    cell_edges_[cell_offsets_[s * (per_block + 1) + l] + fill[si]++] = ce.second;
  }

  // 3. land flags of the cell centres by scanlines (even-odd rule): for each row
  // of cells (constant x), the edges crossing the line x = x_centre, sorted in y
  cell_land_.assign(blocks_.size() * per_block, 0);
  std::vector<std::vector<double>> row_crossings(static_cast<std::size_t>(g.nx));
  for (const Segment& s : edges_) {
    const double lo = std::min(s.a.x, s.b.x), hi = std::max(s.a.x, s.b.x);
    int r0 = static_cast<int>(std::ceil((lo - g.origin.x) / g.cell_m - 0.5));
    int r1 = static_cast<int>(std::floor((hi - g.origin.x) / g.cell_m - 0.5));
    r0 = std::max(r0, 0);
    r1 = std::min(r1, g.nx - 1);
    for (int r = r0; r <= r1; ++r) {
      const double xc = g.origin.x + (r + 0.5) * g.cell_m;
      // half-open rule so a shared vertex counts once
      if ((s.a.x <= xc) == (s.b.x <= xc)) continue;
      const double y = s.a.y + (xc - s.a.x) / (s.b.x - s.a.x) * (s.b.y - s.a.y);
      row_crossings[static_cast<std::size_t>(r)].push_back(y);
    }
  }
  // only the cells that are stored need a flag: every cell of a used block, and
  // the centre cell of an empty one (an empty block is all land or all water)
  const int bc = block_cells;
  for (int r = 0; r < g.nx; ++r) {
    auto& ys = row_crossings[static_cast<std::size_t>(r)];
    std::sort(ys.begin(), ys.end());
    std::size_t k = 0;
    auto landAt = [&](int c) {  // c must not decrease between calls
      const double yc = g.origin.y + (c + 0.5) * g.cell_m;
      while (k < ys.size() && ys[k] < yc) ++k;
      return (k % 2) == 1;
    };
    const bool centre_row = r % bc == bc / 2;
    for (int by = 0; by < grid_.blocks.ny; ++by) {
      const std::size_t b = static_cast<std::size_t>(grid_.blockIndex(r / bc, by));
      if (block_slot_[b] >= 0) {
        const int c_end = std::min(g.ny, (by + 1) * bc);
        for (int c = by * bc; c < c_end; ++c) cell_land_[slotIndex(r, c)] = landAt(c) ? 1 : 0;
      } else if (centre_row) {
        const int c = by * bc + bc / 2;
        if (c < g.ny) block_land_[b] = landAt(c) ? 1 : 0;
      }
    }
  }
}

bool CoastIndex::mayHaveEdgesIn(const Box2& b) const {
  if (edges_.empty() || b.empty()) return false;
  const GridGeometry& g = grid_.cells;
  const int bx0 = g.cellX(b.min_x) / grid_.block, bx1 = g.cellX(b.max_x) / grid_.block;
  const int by0 = g.cellY(b.min_y) / grid_.block, by1 = g.cellY(b.max_y) / grid_.block;
  for (int bx = bx0; bx <= bx1; ++bx)
    for (int by = by0; by <= by1; ++by)
      if (block_slot_[static_cast<std::size_t>(grid_.blockIndex(bx, by))] >= 0) return true;
  return false;
}

bool CoastIndex::isLand(Vec2 p) const {
  if (grid_.cells.nx == 0) return false;
  const GridGeometry& g = grid_.cells;
  const int ix = g.cellX(p.x), iy = g.cellY(p.y);
  const std::size_t b = static_cast<std::size_t>(grid_.blockIndex(ix / grid_.block, iy / grid_.block));
  const std::int32_t slot = block_slot_[b];
  if (slot < 0) return block_land_[b] != 0;
  const std::size_t per_block = static_cast<std::size_t>(grid_.block) * static_cast<std::size_t>(grid_.block);
  bool land = cell_land_[static_cast<std::size_t>(slot) * per_block + static_cast<std::size_t>(grid_.localIndex(ix, iy))] != 0;
  // parity of the edges crossed between the cell centre and p
  const Vec2 c{g.origin.x + (ix + 0.5) * g.cell_m, g.origin.y + (iy + 0.5) * g.cell_m};
  const Vec2 d = p - c;
  if (d.x == 0.0 && d.y == 0.0) return land;
  const CellRange r = cellEdges(ix, iy);
  for (const std::uint32_t* e = r.begin; e != r.end; ++e) {
    const double t = raySegment(c, d, edges_[*e]);
    if (t <= 1.0) land = !land;
  }
  return land;
}

}  // namespace asvsim
