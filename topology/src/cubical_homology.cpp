#include "hsig/topology/cubical_homology.hpp"

#include <phat/algorithms/twist_reduction.h>
#include <phat/boundary_matrix.h>
#include <phat/compute_persistence_pairs.h>
#include <phat/persistence_pairs.h>
#include <phat/representations/default_representations.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "hsig/kernel/large_array.hpp"
#include "hsig/kernel/sparse_merge.hpp"

namespace hsig::topology {

namespace {

using kernel::CheckFailed;
using kernel::Component;
using kernel::InputError;

// A cubical complex on a lattice, cells in doubled coordinates: along axis d a coordinate c in [0, E_d) is a lattice
// point (c even, at c / 2) or the interval between two (c odd).  A cell's dimension is its number of odd coordinates.
class Lattice {
 public:
  Lattice(std::vector<long long> extents, double offset) : extents_(std::move(extents)), offset_(offset) {
    stride_.resize(extents_.size());
    std::uint64_t s = 1;
    for (std::size_t d = 0; d < extents_.size(); ++d) {
      stride_[d] = s;
      s *= static_cast<std::uint64_t>(extents_[d]);
    }
    size_ = s;
  }
  int dims() const { return static_cast<int>(extents_.size()); }
  std::uint64_t size() const { return size_; }
  long long extent(int d) const { return extents_[d]; }
  std::uint64_t stride(int d) const { return stride_[d]; }
  std::uint64_t key(const std::vector<long long>& c) const {
    std::uint64_t k = 0;
    for (int d = 0; d < dims(); ++d) k += stride_[d] * static_cast<std::uint64_t>(c[d]);
    return k;
  }
  void coords(std::uint64_t k, std::vector<long long>& c) const {
    c.resize(extents_.size());
    for (int d = 0; d < dims(); ++d) {
      c[d] = static_cast<long long>(k % static_cast<std::uint64_t>(extents_[d]));
      k /= static_cast<std::uint64_t>(extents_[d]);
    }
  }
  int dimension(const std::vector<long long>& c) const {
    int n = 0;
    for (long long x : c) n += static_cast<int>(x & 1);
    return n;
  }
  // The real coordinate (cell units) of an even doubled coordinate.
  double position(long long c) const { return static_cast<double>(c / 2) + offset_; }

 private:
  std::vector<long long> extents_;
  std::vector<std::uint64_t> stride_;
  std::uint64_t size_ = 0;
  double offset_;
};

// The membership of every cell of dimension <= kmax in the chosen complex.
struct Complex {
  Lattice lattice;
  std::vector<std::vector<std::uint64_t>> cells;  // by dimension, sorted keys
  std::uint64_t shell_key = ~0ull;                // a vertex of the shell (ObstaclesWithShell), else none
  std::size_t full_cells = 0;                     // cells of every dimension before the collapses
};

// Elementary collapses until none is left: a cell with exactly one coface (a free face) is removed with that
// coface.  The remaining cells form a subcomplex onto which the complex deformation-retracts, so it has the same
// homology in every degree and its cycles are cycles of the complex — and it is small (a solid block collapses to a
// point, a thick ring to a loop), which keeps the boundary reduction short: on the 64^3 benchmark grid the
// obstacles' generators take 3.5x less time this way and the free space's ~25x less.  (The shell around the grid
// is a thick sphere and does not collapse: it stays the bulk of what is left.)  `keep` (the shell's vertex) is never
// removed.
void collapse(const Lattice& L, kernel::LargeArray<std::uint8_t>& alive, std::uint64_t keep,
              const CubicalOptions& opt) {
  const int D = L.dims();
  kernel::LargeArray<std::uint8_t> cofaces(alive.size(), 0);
  std::vector<long long> c;
  std::vector<std::uint64_t> stack;
  // The alive cofaces (one dimension up) of a cell: along each even axis, one step either way.
  auto for_cofaces = [&](std::uint64_t key, auto&& f) {
    L.coords(key, c);
    for (int d = 0; d < D; ++d) {
      if (c[d] & 1) continue;
      if (c[d] > 0 && alive[key - L.stride(d)]) f(key - L.stride(d));
      if (c[d] + 1 < L.extent(d) && alive[key + L.stride(d)]) f(key + L.stride(d));
    }
  };
  auto for_faces = [&](std::uint64_t key, auto&& f) {
    L.coords(key, c);
    for (int d = 0; d < D; ++d) {
      if (!(c[d] & 1)) continue;
      if (alive[key - L.stride(d)]) f(key - L.stride(d));
      if (alive[key + L.stride(d)]) f(key + L.stride(d));
    }
  };
  for (std::uint64_t k = 0; k < L.size(); ++k) {
    if (!alive[k]) continue;
    std::uint8_t n = 0;
    for_cofaces(k, [&](std::uint64_t) { ++n; });
    cofaces[k] = n;
    if (n == 1 && k != keep) stack.push_back(k);
  }
  std::size_t removed = 0;
  while (!stack.empty()) {
    const std::uint64_t face = stack.back();
    stack.pop_back();
    if (!alive[face] || cofaces[face] != 1 || face == keep) continue;
    std::uint64_t top = ~0ull;
    for_cofaces(face, [&](std::uint64_t t) { top = t; });
    // A free face's coface is maximal (a coface of it would contain the face twice over), so removing the pair
    // leaves a complex.
    alive[face] = alive[top] = 0;
    removed += 2;
    if (opt.progress && (removed & 0x3FFFFF) == 0) opt.progress("collapses: " + std::to_string(removed) + " cells");
    auto lose = [&](std::uint64_t f) {
      if (--cofaces[f] == 1 && f != keep) stack.push_back(f);
    };
    for_faces(top, lose);
    for_faces(face, lose);
  }
}

Complex build(const kernel::GridND& g, VoxelComplex which, int kmax, const CubicalOptions& opt) {
  const int D = g.dims();
  const bool shell = which == VoxelComplex::ObstaclesWithShell;
  const bool free = which == VoxelComplex::FreeSpace || which == VoxelComplex::FreeSpaceUnbounded;
  const int free_pad = which == VoxelComplex::FreeSpaceUnbounded ? 1 : 0;  // a layer of free voxels around
  std::vector<long long> ext(D);
  for (int d = 0; d < D; ++d) {
    // Obstacles: corner points of the (padded) voxels; free space: the voxel centres themselves.
    const long long points = free ? g.shape[d] + 2 * free_pad : g.shape[d] + 1 + (shell ? 2 : 0);
    ext[d] = 2 * points - 1;
  }
  Complex cx{Lattice(ext, free ? 0.5 - free_pad : (shell ? -1.0 : 0.0)),
             std::vector<std::vector<std::uint64_t>>(kmax + 1)};
  const Lattice& L = cx.lattice;
  if (L.size() > std::min<std::uint64_t>(opt.max_cells, std::uint64_t{1} << 34))
    throw kernel::LimitExceeded("the cubical subdivision of this grid has " + std::to_string(L.size()) +
                                " cells, more than " + opt.bound_name + " = " + std::to_string(opt.max_cells));
  kernel::LargeArray<std::uint8_t> member(static_cast<std::size_t>(L.size()), 0);
  std::vector<long long> c(D);
  std::vector<int> v(D);
  // A voxel of the (padded) grid is occupied: shell voxels are.
  auto occupied = [&](const std::vector<int>& p) {
    for (int d = 0; d < D; ++d) {
      const int lo = shell ? -1 : 0, hi = g.shape[d] + (shell ? 0 : -1);
      if (p[d] < lo || p[d] > hi) return false;
    }
    for (int d = 0; d < D; ++d)
      if (p[d] < 0 || p[d] >= g.shape[d]) return true;  // the shell
    return g.occupied[g.index(p)] != 0;
  };
  const int pad = shell ? 1 : 0;
  std::vector<int> lo(D), hi(D);
  for (int d = 0; d < D; ++d) {
    lo[d] = free ? -free_pad : -pad;
    hi[d] = free ? g.shape[d] - 1 + free_pad : g.shape[d] - 1 + pad;
  }
  // The occupancy of every voxel of the visited range and one layer beyond it, in a flat array: the cube tests
  // below read 3^D voxels per voxel, which through GridND::index cost more than everything else.
  std::vector<long long> vstride(D);
  std::size_t vsize = 1;
  for (int d = 0; d < D; ++d) {
    vstride[d] = static_cast<long long>(vsize);
    vsize *= static_cast<std::size_t>(hi[d] - lo[d] + 3);
  }
  kernel::LargeArray<std::uint8_t> vocc(vsize, 0);
  {
    std::vector<int> q(D);
    std::vector<int> r(D, 0);
    for (std::size_t i = 0; i < vsize; ++i) {
      for (int d = 0; d < D; ++d) q[d] = r[d] + lo[d] - 1;
      vocc[i] = occupied(q) ? 1 : 0;
      for (int d = 0; d < D && ++r[d] == hi[d] - lo[d] + 3; ++d) r[d] = 0;
    }
  }
  // Per pattern: the lattice-key offset of a cell around a voxel, and (free space) the voxel offsets of a cube's
  // corners.
  std::vector<std::uint64_t> cell_offset;
  std::vector<std::vector<long long>> corner_offsets;
  std::vector<unsigned> cube_axes;
  if (!free) {
    std::uint64_t around = 1;
    for (int d = 0; d < D; ++d) around *= 3;
    for (std::uint64_t m = 0; m < around; ++m) {
      std::uint64_t r = m, off = 0;
      for (int d = 0; d < D; ++d) {
        off += (r % 3) * L.stride(d);
        r /= 3;
      }
      cell_offset.push_back(off);
    }
  } else {
    for (unsigned m = 0; m < (1u << D); ++m) {
      std::uint64_t off = 0;
      for (int d = 0; d < D; ++d)
        if ((m >> d) & 1) off += L.stride(d);
      cell_offset.push_back(off);
      cube_axes.push_back(m);
      std::vector<long long> corners;
      for (unsigned sub = m;; sub = (sub - 1) & m) {  // every subset of the cube's axes
        long long o = 0;
        for (int d = 0; d < D; ++d)
          if ((sub >> d) & 1) o += vstride[d];
        corners.push_back(o);
        if (sub == 0) break;
      }
      corner_offsets.push_back(std::move(corners));
    }
  }
  // Visit every voxel (padded for the shell) once, marking the cells it makes members.
  std::vector<int> p(lo);
  std::size_t visited = 0;
  while (true) {
    ++visited;
    if (opt.progress && (visited & 0xFFFFF) == 0)
      opt.progress("cubical complex: " + std::to_string(visited) + " voxels");
    long long vi = 0;
    for (int d = 0; d < D; ++d) vi += (p[d] - lo[d] + 1) * vstride[d];
    const bool occ = vocc[static_cast<std::size_t>(vi)] != 0;
    if (!free && occ) {
      // All faces of the closed cube: doubled coordinates 2(p + pad) + {0, 1, 2} along every axis.
      for (int d = 0; d < D; ++d) c[d] = 2 * (p[d] + pad);
      const std::uint64_t base = L.key(c);
      for (const std::uint64_t off : cell_offset) member[base + off] = 1;
    } else if (free && !occ) {
      // The cubes this free voxel is the lowest corner of, kept when all their corners are free.
      for (int d = 0; d < D; ++d) c[d] = 2 * (p[d] + free_pad);
      const std::uint64_t base = L.key(c);
      unsigned beyond = 0;  // axes along which this voxel is the last: no cube extends that way
      for (int d = 0; d < D; ++d)
        if (p[d] == hi[d]) beyond |= 1u << d;
      for (std::size_t m = 0; m < cube_axes.size(); ++m) {
        if (cube_axes[m] & beyond) continue;
        bool ok = true;
        for (const long long o : corner_offsets[m])
          if (vocc[static_cast<std::size_t>(vi + o)]) {
            ok = false;
            break;
          }
        if (ok) member[base + cell_offset[m]] = 1;
      }
    }
    int d = 0;
    while (d < D && p[d] == hi[d]) {
      p[d] = lo[d];
      ++d;
    }
    if (d == D) break;
    ++p[d];
  }
  std::size_t total = 0;
  for (std::uint64_t k = 0; k < L.size(); ++k) total += member[k];
  cx.full_cells = total;
  if (shell) {
    std::vector<long long> corner(D, 0);
    cx.shell_key = L.key(corner);
  }
  collapse(L, member, cx.shell_key, opt);
  for (std::uint64_t k = 0; k < L.size(); ++k) {
    if (!member[k]) continue;
    L.coords(k, c);
    const int dim = L.dimension(c);
    if (dim <= kmax) cx.cells[dim].push_back(k);
  }
  return cx;
}

// The faces of a cell with their signs: for the j-th odd axis a (counting from 0), (-1)^j (upper - lower).
void boundary(const Lattice& L, std::uint64_t key, std::vector<std::pair<std::uint64_t, int>>& out) {
  std::vector<long long> c;
  L.coords(key, c);
  out.clear();
  int j = 0;
  for (int d = 0; d < L.dims(); ++d) {
    if (!(c[d] & 1)) continue;
    const int sign = (j % 2) ? -1 : 1;
    out.emplace_back(key + L.stride(d), sign);
    out.emplace_back(key - L.stride(d), -sign);
    ++j;
  }
}

std::size_t index_in(const std::vector<std::uint64_t>& sorted, std::uint64_t key) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), key);
  if (it == sorted.end() || *it != key) throw std::logic_error("cubical complex: a face is missing");
  return static_cast<std::size_t>(it - sorted.begin());
}

// A k-cell as oriented k-simplices (Kuhn's triangulation: one simplex per ordering of the odd axes, the sign of
// the permutation), appended to `comp` with coefficient `coef`.
void add_cell(const Lattice& L, std::uint64_t key, std::int64_t coef, Component& comp,
              std::unordered_map<std::uint64_t, int>& vertex_of) {
  std::vector<long long> c;
  L.coords(key, c);
  std::vector<int> axes;
  for (int d = 0; d < L.dims(); ++d)
    if (c[d] & 1) axes.push_back(d);
  auto vertex = [&](const std::vector<long long>& x) {
    const std::uint64_t k = L.key(x);
    auto it = vertex_of.find(k);
    if (it != vertex_of.end()) return it->second;
    Eigen::VectorXd p(L.dims());
    for (int d = 0; d < L.dims(); ++d) p(d) = L.position(x[d]);
    const int id = comp.add_vertex(p);
    vertex_of.emplace(k, id);
    return id;
  };
  std::vector<long long> lower = c;
  for (int a : axes) lower[a] -= 1;
  if (axes.empty()) {
    comp.add_simplex({vertex(lower)}, coef);
    return;
  }
  std::vector<int> perm(axes.size());
  std::iota(perm.begin(), perm.end(), 0);
  do {
    int inversions = 0;
    for (std::size_t i = 0; i < perm.size(); ++i)
      for (std::size_t j = i + 1; j < perm.size(); ++j) inversions += perm[i] > perm[j];
    std::vector<long long> x = lower;
    std::vector<int> simplex{vertex(x)};
    for (int i : perm) {
      x[axes[i]] += 2;
      simplex.push_back(vertex(x));
    }
    comp.add_simplex(simplex, (inversions % 2 ? -1 : 1) * coef);
  } while (std::next_permutation(perm.begin(), perm.end()));
}

using SparseColumn = std::vector<std::pair<std::uint32_t, std::int64_t>>;  // sorted by row

// a -= r * b (sorted sparse vectors); coefficients checked against overflow.
void subtract(SparseColumn& a, const SparseColumn& b, std::int64_t r) {
  SparseColumn out;
  kernel::merge_sparse(
      a, b, out,
      [r](std::int64_t x, std::int64_t y) {
        const std::int64_t v = x - r * y;
        if (v > (std::int64_t{1} << 40) || v < -(std::int64_t{1} << 40))
          throw CheckFailed("cubical homology: integer coefficients grow beyond 2^40");
        return v;
      },
      [r](std::int64_t y) { return -r * y; });
  a.swap(out);
}

}  // namespace

HomologyGenerators voxel_homology(const kernel::GridND& grid, VoxelComplex which, int degree,
                                  const CubicalOptions& opt) {
  const int D = grid.dims();
  if (D < 1 || D > kernel::kMaxGridDimensions) throw InputError("voxel_homology: the grid needs 1 to 8 axes");
  if (degree < 0 || degree >= D) throw InputError("voxel_homology: the degree must lie in 0 .. D - 1");
  const int kmax = degree + 1;
  const Complex cx = build(grid, which, kmax, opt);
  const Lattice& L = cx.lattice;
  HomologyGenerators out;
  out.degree = degree;
  out.complex_cells = cx.full_cells;
  std::vector<std::size_t> offset(kmax + 2, 0);
  for (int k = 0; k <= kmax; ++k) {
    offset[k + 1] = offset[k] + cx.cells[k].size();
    if (k < 9) out.cells_by_dimension[k] = cx.cells[k].size();
  }
  out.cells = offset[kmax + 1];
  if (out.cells == 0) return out;
  if (out.cells >= (std::size_t{1} << 31)) throw kernel::LimitExceeded("voxel_homology: more than 2^31 cells");
  auto global = [&](int dim, std::uint64_t key) { return offset[dim] + index_in(cx.cells[dim], key); };
  // PHAT over Z/2 on the cells ordered by dimension: the pairs tell which cells are essential.
  if (opt.progress) opt.progress("boundary reduction (PHAT): " + std::to_string(out.cells) + " cells");
  // Full pivot columns: as fast here as the bit-tree ones, whose bit trick negates INT64_MIN (undefined
  // behaviour that UBSan reports on some complexes).
  phat::boundary_matrix<phat::full_pivot_column> bm;
  bm.set_num_cols(static_cast<phat::index>(out.cells));
  std::vector<std::pair<std::uint64_t, int>> faces;
  std::vector<phat::index> col;
  for (int k = 0; k <= kmax; ++k)
    for (std::size_t i = 0; i < cx.cells[k].size(); ++i) {
      const auto idx = static_cast<phat::index>(offset[k] + i);
      bm.set_dim(idx, static_cast<phat::dimension>(k));
      col.clear();
      if (k > 0) {
        boundary(L, cx.cells[k][i], faces);
        for (const auto& [f, s] : faces) col.push_back(static_cast<phat::index>(global(k - 1, f)));
        std::sort(col.begin(), col.end());
      }
      bm.set_col(idx, col);
    }
  phat::persistence_pairs pairs;
  phat::compute_persistence_pairs<phat::twist_reduction>(pairs, bm);
  std::vector<std::int8_t> role(out.cells, 0);  // 0 essential, 1 positive killed, 2 negative
  std::vector<std::size_t> killer(out.cells, 0);
  for (phat::index i = 0; i < pairs.get_num_pairs(); ++i) {
    const auto [birth, death] = pairs.get_pair(i);
    role[static_cast<std::size_t>(birth)] = 1;
    role[static_cast<std::size_t>(death)] = 2;
    killer[static_cast<std::size_t>(death)] = static_cast<std::size_t>(birth);
  }
  std::vector<std::size_t> essential;
  for (std::size_t i = offset[degree]; i < offset[degree + 1]; ++i)
    if (role[i] == 0) essential.push_back(i);

  if (degree == 0) {
    // One point per component; the spanning forest of the negative edges tells which contains the shell.
    std::vector<std::size_t> parent(offset[1]);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::size_t a) {
      while (parent[a] != a) a = parent[a] = parent[parent[a]];
      return a;
    };
    for (std::size_t e = offset[1]; e < offset[2]; ++e) {
      boundary(L, cx.cells[1][e - offset[1]], faces);
      parent[find(global(0, faces[0].first))] = find(global(0, faces[1].first));
    }
    const std::size_t shell_root = cx.shell_key != ~0ull ? find(global(0, cx.shell_key)) : ~std::size_t{0};
    for (std::size_t v : essential) {
      Component comp = kernel::make_component(D, 0, "component" + std::to_string(out.cycles.size()));
      std::unordered_map<std::uint64_t, int> ids;
      add_cell(L, cx.cells[0][v], 1, comp, ids);
      out.cycles.push_back(std::move(comp));
      out.contains_shell.push_back(find(v) == shell_root);
    }
    return out;
  }
  if (degree == 1) {
    // Fundamental cycles of the essential edges in the forest of the negative edges (those that join components).
    const std::size_t nv = offset[1];
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(nv);  // (neighbour, edge)
    for (std::size_t e = offset[1]; e < offset[2]; ++e) {
      if (role[e] != 2) continue;
      boundary(L, cx.cells[1][e - offset[1]], faces);
      const std::size_t a = global(0, faces[0].first), b = global(0, faces[1].first);
      adj[a].emplace_back(b, e);
      adj[b].emplace_back(a, e);
    }
    std::vector<std::size_t> up(nv, ~std::size_t{0}), up_edge(nv, 0), depth(nv, 0);
    std::vector<bool> seen(nv, false);
    for (std::size_t r = 0; r < nv; ++r) {
      if (seen[r]) continue;
      seen[r] = true;
      std::vector<std::size_t> stack{r};
      while (!stack.empty()) {
        const std::size_t x = stack.back();
        stack.pop_back();
        for (const auto& [y, e] : adj[x])
          if (!seen[y]) {
            seen[y] = true;
            up[y] = x;
            up_edge[y] = e;
            depth[y] = depth[x] + 1;
            stack.push_back(y);
          }
      }
    }
    for (std::size_t e : essential) {
      Component comp = kernel::make_component(D, 1, "cycle" + std::to_string(out.cycles.size()));
      std::unordered_map<std::uint64_t, int> ids;
      boundary(L, cx.cells[1][e - offset[1]], faces);
      // The edge runs lower -> upper (faces[1] -> faces[0]); the forest path closes it from upper back to lower.
      add_cell(L, cx.cells[1][e - offset[1]], 1, comp, ids);
      std::size_t a = global(0, faces[0].first), b = global(0, faces[1].first);
      // Walk a (upper end) and b (lower end) up to their common ancestor: a -> ... -> lca <- ... <- b.
      std::vector<std::pair<std::size_t, int>> path;  // (edge, +1 if traversed lower -> upper)
      std::vector<std::pair<std::size_t, int>> tail;
      auto step = [&](std::size_t& x, std::vector<std::pair<std::size_t, int>>& into, bool forward) {
        const std::size_t edge = up_edge[x];
        std::vector<std::pair<std::uint64_t, int>> f;
        boundary(L, cx.cells[1][edge - offset[1]], f);
        const std::size_t upper = global(0, f[0].first);
        // Moving from x to its parent: along the edge's direction iff x is its lower end.
        const bool along = (x != upper);
        into.emplace_back(edge, (along == forward) ? 1 : -1);
        x = up[x];
      };
      while (depth[a] > depth[b]) step(a, path, true);
      while (depth[b] > depth[a]) step(b, tail, false);
      while (a != b) {
        step(a, path, true);
        step(b, tail, false);
      }
      for (const auto& [edge, s] : path) add_cell(L, cx.cells[1][edge - offset[1]], s, comp, ids);
      for (const auto& [edge, s] : tail) add_cell(L, cx.cells[1][edge - offset[1]], s, comp, ids);
      if (!kernel::is_closed(comp)) throw std::logic_error("voxel_homology: a fundamental cycle is not closed");
      out.cycles.push_back(std::move(comp));
    }
    return out;
  }
  // Degree >= 2: integer reduction of the boundary columns of the negative and the essential k-cells, tracking the
  // column operations; a zero column's operations are the cycle.  A pivot other than +-1 (torsion, or an order of
  // the reduction that needs one) is refused.
  if (opt.progress)
    opt.progress("integer reduction of " + std::to_string(offset[degree + 1] - offset[degree]) + " cells");
  const std::size_t base = offset[degree - 1];
  std::unordered_map<std::uint32_t, std::size_t> pivot;                            // row -> column
  std::unordered_map<std::size_t, std::pair<SparseColumn, SparseColumn>> reduced;  // column -> (R, V)
  for (std::size_t j = offset[degree]; j < offset[degree + 1]; ++j) {
    if (role[j] == 1) continue;  // positive and killed: its column reduces to zero and is never a pivot
    SparseColumn R, V{{static_cast<std::uint32_t>(j - offset[degree]), 1}};
    boundary(L, cx.cells[degree][j - offset[degree]], faces);
    for (const auto& [f, s] : faces) R.emplace_back(static_cast<std::uint32_t>(global(degree - 1, f) - base), s);
    std::sort(R.begin(), R.end());
    while (!R.empty()) {
      const auto it = pivot.find(R.back().first);
      if (it == pivot.end()) break;
      const auto& [Ri, Vi] = reduced.at(it->second);
      const std::int64_t p = Ri.back().second;
      if (p != 1 && p != -1) throw CheckFailed("cubical homology: a pivot of " + std::to_string(p) + " (torsion)");
      if (R.back().second % p != 0) throw CheckFailed("cubical homology: the integer reduction does not divide");
      const std::int64_t r = R.back().second / p;
      subtract(R, Ri, r);
      subtract(V, Vi, r);
    }
    if (R.empty()) {
      if (role[j] != 0) throw CheckFailed("cubical homology: Z and Z/2 reductions disagree");
      Component comp = kernel::make_component(D, degree, "cycle" + std::to_string(out.cycles.size()));
      std::unordered_map<std::uint64_t, int> ids;
      for (const auto& [cell, coefficient] : V) add_cell(L, cx.cells[degree][cell], coefficient, comp, ids);
      out.cycles.push_back(std::move(comp));
    } else {
      pivot.emplace(R.back().first, j);
      reduced.emplace(j, std::make_pair(std::move(R), std::move(V)));
    }
  }
  if (out.cycles.size() != essential.size())
    throw CheckFailed("cubical homology: " + std::to_string(out.cycles.size()) + " integer cycles for " +
                      std::to_string(essential.size()) + " classes over Z/2");
  return out;
}

}  // namespace hsig::topology
