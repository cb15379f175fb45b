#pragma once
/// \file
/// Static spatial index of the coast: every land edge (polygon rings, or the
/// land/water boundary of a raster mask after vectorisation) is listed in the
/// fine grid cells it crosses; cells are grouped into blocks and only blocks
/// holding an edge are stored (docs/world.md). A ray walks the grid with
/// a DDA and tests only the edges of the cells it crosses, so it costs what it
/// crosses, not what the map holds. Each cell also remembers whether its
/// centre is on land, which makes the point-in-land test local too.

#include <cstdint>
#include <vector>

#include "asvsim/world/geometry.hpp"
#include "asvsim/world/grid.hpp"

namespace asvsim {

class CoastIndex {
 public:
  CoastIndex() = default;
  /// Builds the index of closed land boundaries given as edges (rings, in any
  /// order and orientation; inside = odd number of crossings, the even-odd
  /// rule). bounds is the map's extent; cell_m the fine cell side.
  CoastIndex(std::vector<Segment> edges, const Box2& bounds, double cell_m = 10.0, int block_cells = 8);

  const std::vector<Segment>& edges() const { return edges_; }
  const BlockedGrid& grid() const { return grid_; }
  /// Number of blocks that hold at least one edge.
  std::size_t usedBlocks() const { return used_blocks_; }

  /// True when p is on land (even-odd rule over all rings).
  bool isLand(Vec2 p) const;
  /// True when some coast edge may lie in the box: a used block of the grid
  /// overlaps it. False means the box holds no coast edge (a cheap broad phase).
  bool mayHaveEdgesIn(const Box2& b) const;

  /// Calls f(t, edge_index) for each crossing of the ray o + t d (d a unit
  /// vector) with an edge, for t in [0, t_max], in increasing t. f returns
  /// true to stop the walk.
  template <class F>
  void forEachCrossing(Vec2 o, Vec2 d, double t_max, F&& f) const;

  /// Appends to out the indices of the edges listed in the cells that
  /// overlap b, sorted and without duplicates (for sensors that gather the
  /// edges around them once per scan).
  void edgesInBox(const Box2& b, std::vector<std::uint32_t>& out) const {
    out.clear();
    if (edges_.empty() || b.empty()) return;
    const GridGeometry& g = grid_.cells;
    const int bx0 = g.cellX(b.min_x) / grid_.block, bx1 = g.cellX(b.max_x) / grid_.block;
    const int by0 = g.cellY(b.min_y) / grid_.block, by1 = g.cellY(b.max_y) / grid_.block;
    for (int bx = bx0; bx <= bx1; ++bx)
      for (int by = by0; by <= by1; ++by) {
        if (block_slot_[static_cast<std::size_t>(grid_.blockIndex(bx, by))] < 0) continue;  // empty block: skipped whole
        const int ix0 = std::max(g.cellX(b.min_x), bx * grid_.block), ix1 = std::min(g.cellX(b.max_x), bx * grid_.block + grid_.block - 1);
        const int iy0 = std::max(g.cellY(b.min_y), by * grid_.block), iy1 = std::min(g.cellY(b.max_y), by * grid_.block + grid_.block - 1);
        for (int ix = ix0; ix <= ix1; ++ix)
          for (int iy = iy0; iy <= iy1; ++iy) {
            const CellRange r = cellEdges(ix, iy);
            out.insert(out.end(), r.begin, r.end);
          }
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

 private:
  struct Block {
    std::uint32_t first_offset = 0;  ///< index into cell_offsets_ of this block's first cell
  };
  std::vector<Segment> edges_;
  BlockedGrid grid_;
  std::vector<std::int32_t> block_slot_;    ///< per block: index into blocks_, or -1 when empty
  std::vector<std::uint8_t> block_land_;    ///< per block: land flag of an empty block (whole block)
  std::vector<Block> blocks_;
  std::vector<std::uint32_t> cell_offsets_;  ///< per used block, block^2 + 1 offsets into cell_edges_
  std::vector<std::uint32_t> cell_edges_;    ///< edge indices, grouped per cell
  std::vector<std::uint8_t> cell_land_;      ///< per used block, block^2 land flags of the cell centres
  std::size_t used_blocks_ = 0;

  struct CellRange {
    const std::uint32_t* begin = nullptr;
    const std::uint32_t* end = nullptr;
  };
  CellRange cellEdges(int ix, int iy) const {
    const int b = grid_.blockIndex(ix / grid_.block, iy / grid_.block);
    const std::int32_t slot = block_slot_[static_cast<std::size_t>(b)];
    if (slot < 0) return {};
    const std::size_t base = blocks_[static_cast<std::size_t>(slot)].first_offset;
    const std::size_t local = static_cast<std::size_t>(grid_.localIndex(ix, iy));
    return {cell_edges_.data() + cell_offsets_[base + local], cell_edges_.data() + cell_offsets_[base + local + 1]};
  }
};

template <class F>
void CoastIndex::forEachCrossing(Vec2 o, Vec2 d, double t_max, F&& f) const {
  if (edges_.empty()) return;
  // crossings of one cell, sorted before delivery; an edge crossing a cell
  // boundary may be found from both cells, so recently delivered edges are remembered
  struct Hit {
    double t;
    std::uint32_t edge;
  };
  Hit hits[64];
  std::uint32_t recent[8];
  int n_recent = 0;
  auto seen = [&](std::uint32_t e) {
    for (int i = 0; i < n_recent && i < 8; ++i)
      if (recent[i] == e) return true;
    return false;
  };
  grid_.traverse(
      o, d, 0.0, t_max, [&](int b) { return block_slot_[static_cast<std::size_t>(b)] >= 0; },
      [&](int ix, int iy, double te, double tx) {
        const CellRange r = cellEdges(ix, iy);
        int n = 0;
        for (const std::uint32_t* p = r.begin; p != r.end; ++p) {
          const double t = raySegment(o, d, edges_[*p]);
          // closed cell interval with a small tolerance; duplicates removed below
          if (t <= t_max && t >= te - 1e-9 && t <= tx + 1e-9 && !seen(*p)) {
            if (n < 64) hits[n++] = {t, *p};
          }
        }
        if (n == 0) return false;
        std::sort(hits, hits + n, [](const Hit& a, const Hit& b) { return a.t < b.t; });
        for (int i = 0; i < n; ++i) {
          recent[n_recent % 8] = hits[i].edge;
          ++n_recent;
          if (f(hits[i].t, hits[i].edge)) return true;
        }
        return false;
      });
}

}  // namespace asvsim
