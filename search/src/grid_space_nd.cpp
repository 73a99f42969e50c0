#include "hsig/search/grid_space_nd.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hsig/kernel/exact.hpp"

namespace hsig::search {

GridMoves grid_moves(int S, bool chebyshev, bool with_wait, bool with_origin) {
  GridMoves m;
  std::vector<int> o(S, -1);
  while (true) {
    int nz = 0;
    for (int x : o) nz += x != 0;
    if ((nz == 0 && with_wait) || nz == 1 || (chebyshev && nz > 1)) m.offsets.push_back(o);
    int d = 0;
    while (d < S && o[d] == 1) o[d++] = -1;
    if (d == S) break;
    ++o[d];
  }
  for (const auto& off : m.offsets) {
    std::vector<int> axes;
    for (int d = 0; d < S; ++d)
      if (off[d]) axes.push_back(d);
    std::vector<std::vector<int>> box;
    for (unsigned mask = with_origin ? 0 : 1; mask < (1u << axes.size()); ++mask) {
      std::vector<int> sub(S, 0);
      for (std::size_t i = 0; i < axes.size(); ++i)
        if (mask >> i & 1u) sub[axes[i]] = off[axes[i]];
      box.push_back(sub);
    }
    m.boxes.push_back(box);
    m.lengths.push_back(std::sqrt(static_cast<double>(axes.size())));
  }
  return m;
}

MoveOffsets move_offsets(const GridMoves& moves, const std::vector<int>& shape) {
  MoveOffsets out;
  auto linear = [&](const std::vector<int>& offset) {
    std::int64_t k = 0, stride = 1;
    for (std::size_t d = 0; d < offset.size(); ++d) {
      k += offset[d] * stride;
      stride *= shape[d];
    }
    return k;
  };
  out.box_begin.push_back(0);
  for (std::size_t o = 0; o < moves.offsets.size(); ++o) {
    out.target.push_back(linear(moves.offsets[o]));
    for (const auto& sub : moves.boxes[o]) out.box.push_back(linear(sub));
    out.box_begin.push_back(out.box.size());
  }
  // Box masks over the move targets, when every box cell is a move target and there are at most 64 moves (D <= 3
  // with all moves; any D with axis moves only, whose boxes are the targets; time grids, whose waiting move makes
  // the origin a target).
  if (moves.offsets.size() > 64) return out;
  std::vector<std::uint64_t> masks;
  for (std::size_t o = 0; o < moves.offsets.size(); ++o) {
    std::uint64_t m = 0;
    for (const auto& sub : moves.boxes[o]) {
      const auto at = std::find(moves.offsets.begin(), moves.offsets.end(), sub);
      if (at == moves.offsets.end()) return out;
      m |= std::uint64_t{1} << (at - moves.offsets.begin());
    }
    masks.push_back(m);
  }
  out.box_mask = std::move(masks);
  for (std::size_t o = 0; o < moves.offsets.size(); ++o) {
    const int dx = moves.offsets[o][0];
    const std::int64_t row = out.target[o] - dx;
    auto at = std::find(out.row_offset.begin(), out.row_offset.end(), row);
    if (at == out.row_offset.end()) {
      out.row_offset.push_back(row);
      out.row_masks.resize(out.row_masks.size() + 8, 0);
      at = out.row_offset.end() - 1;
    }
    const auto r = static_cast<std::size_t>(at - out.row_offset.begin());
    for (unsigned p = 0; p < 8; ++p)
      if (p >> (dx + 1) & 1u) out.row_masks[8 * r + p] |= std::uint64_t{1} << o;
  }
  return out;
}

GridSpaceND::GridSpaceND(std::shared_ptr<const kernel::GridND> grid, const kernel::Chain& skeleton, bool chebyshev,
                         double resolution, int attempt, EdgeSignatureKind kind, bool shadow_cells)
    : grid_(std::move(grid)), chebyshev_(chebyshev), edges_(skeleton, kind, attempt), resolution_(resolution) {
  if (!grid_) throw kernel::InputError("GridSpaceND: no grid");
  const int D = dims();
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw kernel::InputError("GridSpaceND: the resolution must be positive and finite");
  if (D < 2) throw kernel::InputError("grids need at least 2 dimensions");
  if (skeleton.dimension != D)
    throw kernel::InputError("the skeleton is in R^" + std::to_string(skeleton.dimension) + " but the grid is " +
                             std::to_string(D) + "-dimensional");
  if (grid_->size() >= 0xFFFFFFFFull) throw kernel::LimitExceeded("grid too large for 32-bit vertex ids");
  if (grid_->occupied.size() != grid_->size())
    throw kernel::InputError("GridSpaceND: occupancy does not match the shape");
  moves_ = grid_moves(D, chebyshev, false, false);
  if (D > kernel::kMaxGridDimensions) throw kernel::InputError("grids have at most 8 axes");
  axis_ = kernel::AxisDividers(grid_->shape, "GridSpaceND");
  MoveOffsets offsets = move_offsets(moves_, grid_->shape);
  move_offset_ = std::move(offsets.target);
  box_offsets_ = std::move(offsets.box);
  box_begin_ = std::move(offsets.box_begin);
  box_mask_ = std::move(offsets.box_mask);
  row_offset_ = std::move(offsets.row_offset);
  row_masks_ = std::move(offsets.row_masks);
  for (std::size_t o = 0; o < moves_.offsets.size(); ++o) {
    std::vector<int> back = moves_.offsets[o];
    for (int& x : back) x = -x;
    reverse_.push_back(static_cast<std::size_t>(std::find(moves_.offsets.begin(), moves_.offsets.end(), back) -
                                                moves_.offsets.begin()));
  }
  if (kind == EdgeSignatureKind::Exact && shadow_cells) {
    near_.emplace(ShadowCells(grid_->shape, skeleton, kernel::shadow_direction(D, attempt)), moves_.offsets.size());
  } else {
    labels_.reset(grid_->size() * moves_.offsets.size());
  }
}

template <class Wanted, class Emit>
void GridSpaceND::label_near_moves(Vertex v, Wanted&& wanted, Emit&& emit) const {
  // Scratch kept per thread (the up-front labelling runs cells on several threads): no allocation per cell.
  thread_local std::vector<std::pair<std::size_t, Vertex>> pending;
  thread_local std::vector<int> offsets;
  thread_local std::vector<SparseSignature> increments;
  pending.clear();
  offsets.clear();
  moves(v, [&](Vertex u, double, std::size_t o) {
    if (!near_->near(u) || !wanted(o, u)) return;
    pending.emplace_back(o, u);
    for (const int x : moves_.offsets[o]) offsets.push_back(x);  // a few entries: cheaper than a range insert
  });
  if (pending.empty()) return;
  cell_fan_increments(edges_, grid_->shape, v, offsets.data(), pending.size(), increments);
  for (std::size_t i = 0; i < pending.size(); ++i) emit(pending[i].first, pending[i].second, std::move(increments[i]));
}

Eigen::VectorXd GridSpaceND::point(Vertex v) const {
  const std::vector<int> c = grid_->cell(v);
  Eigen::VectorXd p(static_cast<Eigen::Index>(c.size()));
  for (std::size_t d = 0; d < c.size(); ++d) p(static_cast<Eigen::Index>(d)) = c[d] + 0.5;
  return p;
}

std::size_t GridSpaceND::crossing_edges() const { return near_ ? near_->crossing() : labels_.crossing(); }

std::uint32_t GridSpaceND::increment(Vertex v, std::size_t o, Vertex u) const {
  if (near_) {
    // Far from the shadow: no crossing, by construction (ShadowCells).
    if (!near_->near(v)) return 0;
    std::uint32_t& id = near_->slot(v, o);
    if (id == detail::EdgeLabelStore::kUnknown) {
      // An edge with an end away from the shadow crosses nothing (both ends of a crossing edge are near).
      if (!near_->near(u)) return id = 0;
      // All of v's undecided moves to near cells at once (the search asks for each of them in this expansion),
      // from one index query, each with its reverse.
      std::uint32_t* ids = near_->slots(v);
      label_near_moves(
          v, [&](std::size_t m, Vertex) { return ids[m] == detail::EdgeLabelStore::kUnknown; },
          [&](std::size_t m, Vertex w, SparseSignature&& inc) {
            ids[m] = table_.add_increment(inc);
            near_->slot(w, reverse_[m]) = table_.negation(ids[m]);
          });
      if (id == detail::EdgeLabelStore::kUnknown) throw std::logic_error("GridSpaceND: a move the cell does not list");
    }
    return id;
  }
  const std::uint64_t key = static_cast<std::uint64_t>(v) * moves_.offsets.size() + o;
  const std::uint32_t known = labels_.find(key);
  if (known != detail::EdgeLabelStore::kUnknown) return known;
  const std::uint32_t id = table_.add_increment(cell_segment_increment(edges_, grid_->shape, v, u));
  labels_.set(key, id);
  return id;
}

void GridSpaceND::precompute_increments(int threads) {
  if (near_) {
    // Each edge between near cells once, from its lower end, the reverse getting the increment's negation; an edge
    // to a cell away from the shadow crosses nothing.
    near_->precompute(threads, table_, [&](Vertex v, auto&& emit) {
      moves(v, [&](Vertex u, double, std::size_t o) {
        if (!near_->near(u)) emit(v, o, SparseSignature{});
      });
      label_near_moves(
          v, [&](std::size_t, Vertex u) { return u > v; },
          [&](std::size_t o, Vertex u, SparseSignature&& inc) { emit(v, o, std::move(inc), u, reverse_[o]); });
    });
    return;
  }
  detail::precompute_edge_labels(
      grid_->size(), moves_.offsets.size(), threads, table_, labels_, [&](std::size_t i, auto&& emit) {
        const auto v = static_cast<Vertex>(i);
        moves(v, [&](Vertex u, double, std::size_t o) { emit(o, cell_segment_increment(edges_, grid_->shape, v, u)); });
      });
}

SparseSignature cell_segment_increment(const EdgeIncrements& edges, const std::vector<int>& a,
                                       const std::vector<int>& b) {
  const std::size_t D = a.size();
  std::vector<double> pa(D), pb(D);
  for (std::size_t d = 0; d < D; ++d) {
    pa[d] = a[d] + 0.5;
    pb[d] = b[d] + 0.5;
  }
  return edges.segment(pa.data(), pb.data());
}

void cell_fan_increments(const EdgeIncrements& edges, const std::vector<int>& shape, std::uint32_t v,
                         const int* offsets, std::size_t count, std::vector<SparseSignature>& out) {
  const std::size_t D = shape.size();
  thread_local std::vector<double> centres;
  thread_local std::vector<const double*> points;
  // Cell centres: v's, then each target's (v's cell plus its offset).
  centres.resize((count + 1) * D);
  std::uint64_t r = v;
  for (std::size_t d = 0; d < D; ++d) {
    centres[d] = static_cast<double>(r % static_cast<std::uint64_t>(shape[d])) + 0.5;
    r /= static_cast<std::uint64_t>(shape[d]);
  }
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t d = 0; d < D; ++d) centres[(i + 1) * D + d] = centres[d] + offsets[i * D + d];
  points.resize(count);
  for (std::size_t i = 0; i < count; ++i) points[i] = centres.data() + (i + 1) * D;
  edges.fan(centres.data(), points.data(), static_cast<int>(count), out);
}

SparseSignature cell_segment_increment(const EdgeIncrements& edges, const std::vector<int>& shape, std::uint32_t v,
                                       std::uint32_t u) {
  constexpr std::size_t kMaxAxes = kernel::kMaxGridDimensions + 1;
  if (shape.size() > kMaxAxes) throw std::invalid_argument("cell_segment_increment: too many axes");
  double pa[kMaxAxes], pb[kMaxAxes];
  std::uint64_t a = v, b = u;
  for (std::size_t d = 0; d < shape.size(); ++d) {
    const auto n = static_cast<std::uint64_t>(shape[d]);
    pa[d] = static_cast<double>(a % n) + 0.5;
    pb[d] = static_cast<double>(b % n) + 0.5;
    a /= n;
    b /= n;
  }
  return edges.segment(pa, pb);
}

}  // namespace hsig::search
