// Edge labels from the shadow's cells (search/shadow_cells.hpp) against the definition: on random 3-D and 4-D grids
// and time grids with random skeleta — vertices at cell centres and corners as well, and the axis direction e_D,
// so that edges in special position occur — every edge that crosses the shadow or is in special position for it
// has both ends in the set, every label equals the per-edge exact count (kernel ShadowIndex), and the lazy and
// up-front routes throw DegenerateDirection exactly when some edge is in special position.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hsig/kernel/exact.hpp"
#include "hsig/search/edge_increments.hpp"
#include "hsig/search/grid_space_nd.hpp"
#include "hsig/search/shadow_cells.hpp"
#include "hsig/search/time_grid_space.hpp"

using namespace hsig;
using namespace hsig::kernel;
using namespace hsig::search;

namespace {

// A random closed skeleton of (D-2)-simplices in the box [0, n): polygons in R^3 (segments), tetrahedron
// boundaries in R^4 (triangles).  `snap` rounds coordinates to halves (cell centres and corners).
Chain random_skeleton(const std::vector<int>& shape, int components, bool snap, std::mt19937& rng) {
  const int D = static_cast<int>(shape.size());
  Chain ch;
  ch.dimension = D;
  for (int k = 0; k < components; ++k) {
    Component c = make_component(D, D - 2, "s" + std::to_string(k));
    const int nv = D == 3 ? 3 + static_cast<int>(rng() % 4) : 4;
    for (int i = 0; i < nv; ++i) {
      Eigen::VectorXd p(D);
      for (int d = 0; d < D; ++d) {
        std::uniform_real_distribution<double> u(0.3, shape[d] - 0.3);
        p(d) = snap ? std::round(2 * u(rng)) / 2 : u(rng);
      }
      c.add_vertex(p);
    }
    if (D == 3)
      for (int i = 0; i < nv; ++i) c.add_simplex({i, (i + 1) % nv});
    else
      for (const auto& f : std::vector<std::vector<int>>{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}) c.add_simplex(f);
    ch.components.push_back(c);
  }
  return ch;
}

std::shared_ptr<const GridND> random_grid(const std::vector<int>& shape, double density, std::mt19937& rng) {
  auto g = std::make_shared<GridND>();
  g->shape = shape;
  std::size_t n = 1;
  for (int s : shape) n *= static_cast<std::size_t>(s);
  g->occupied.assign(n, 0);
  std::bernoulli_distribution b(density);
  for (std::size_t i = 0; i < n; ++i) g->occupied[i] = b(rng);
  return g;
}

// The definition: the per-edge exact count, or "special" when the edge is in special position (or meets S).
struct Reference {
  bool special = false;
  SparseSignature inc;
};
Reference reference(const EdgeIncrements& e, const std::vector<int>& a, const std::vector<int>& b) {
  Reference r;
  try {
    r.inc = cell_segment_increment(e, a, b);
  } catch (const DegenerateDirection&) {
    r.special = true;
  } catch (const DegenerateGeometry&) {
    r.special = true;
  }
  return r;
}

// An edge the shadow index calls special may still be far from the closed shadow: a grid edge parallel to a
// skeleton edge and in the plane of its shadow, outside the strip, makes the linear system singular.  Such an
// edge keeps the count 0 under every small displacement; an edge that touches the closed shadow does not (a
// displacement of 1e-7 makes it cross, or miss, the boundary it touches).  True when eight random displacements
// all give 0 without special position.
bool far_from_shadow(const EdgeIncrements& e, const std::vector<int>& a, const std::vector<int>& b, std::mt19937& rng) {
  std::uniform_real_distribution<double> small(-1e-7, 1e-7);
  const std::size_t D = a.size();
  for (int trial = 0; trial < 8; ++trial) {
    std::vector<double> pa(D), pb(D);
    for (std::size_t d = 0; d < D; ++d) {
      pa[d] = a[d] + 0.5 + small(rng);
      pb[d] = b[d] + 0.5 + small(rng);
    }
    try {
      if (!e.segment(pa.data(), pb.data()).empty()) return false;
    } catch (const DegenerateDirection&) {
      return false;
    } catch (const DegenerateGeometry&) {
      return false;
    }
  }
  return true;
}

template <class Space>
void compare(const Space& space, const GridND& g, const Chain& sk, int attempt, std::size_t* crossing_seen,
             std::size_t* special_seen, std::size_t* far_special) {
  const EdgeIncrements ref_edges(sk, EdgeSignatureKind::Exact, attempt);
  const ShadowCells& near = *space.shadow_cells();
  std::mt19937 rng(attempt);
  for (std::uint32_t v = 0; v < g.size(); ++v) {
    if (g.occupied[v]) continue;
    const auto a = g.cell(v);
    std::vector<std::pair<std::uint32_t, Reference>> refs;
    bool v_special = false;
    space.for_each_move(v, [&](std::uint32_t u, double) {
      Reference r = reference(ref_edges, a, g.cell(u));
      const bool in_set = near.contains(v) && near.contains(u);
      if (!r.inc.empty()) {
        EXPECT_TRUE(in_set) << "edge " << v << " -> " << u << " crosses but has an end outside the set";
      }
      if (r.special && !in_set) {
        // Outside the set the space labels it 0: right only when the edge is far from the closed shadow.
        EXPECT_TRUE(far_from_shadow(ref_edges, a, g.cell(u), rng))
            << "edge " << v << " -> " << u << " touches the shadow but has an end outside the set";
        r.special = false;
        ++*far_special;
      }
      v_special = v_special || r.special;
      *crossing_seen += !r.inc.empty();
      *special_seen += r.special;
      refs.emplace_back(u, std::move(r));
    });
    bool threw = false;
    std::size_t i = 0;
    try {
      space.for_each_neighbor(v, [&](std::uint32_t u, double, std::uint32_t id) {
        ASSERT_LT(i, refs.size());
        EXPECT_EQ(u, refs[i].first);
        EXPECT_FALSE(refs[i].second.special);
        EXPECT_EQ(space.table().increment(id), refs[i].second.inc) << "edge " << v << " -> " << u;
        ++i;
      });
    } catch (const DegenerateDirection&) {
      threw = true;
    } catch (const DegenerateGeometry&) {
      threw = true;
    }
    EXPECT_EQ(threw, v_special) << "vertex " << v;
  }
}

// The up-front route of a fresh space `pre` on the same scene: precompute_increments throws iff some move between
// cells of the set is special (the others were shown far from the shadow by compare), else every label is the
// per-edge count.  True when it labelled.
template <class Space>
bool compare_up_front(Space& pre, const GridND& g, const Chain& sk, int attempt) {
  const EdgeIncrements ref(sk, EdgeSignatureKind::Exact, attempt);
  const ShadowCells& near = *pre.shadow_cells();
  bool any_special = false;
  for (std::uint32_t v = 0; v < g.size() && !any_special; ++v)
    if (!g.occupied[v] && near.contains(v))
      pre.for_each_move(v, [&](std::uint32_t u, double) {
        any_special = any_special || (near.contains(u) && reference(ref, g.cell(v), g.cell(u)).special);
      });
  bool threw = false;
  try {
    pre.precompute_increments(2);
  } catch (const DegenerateDirection&) {
    threw = true;
  } catch (const DegenerateGeometry&) {
    threw = true;
  }
  EXPECT_EQ(threw, any_special) << "attempt " << attempt;
  if (threw) return false;
  std::size_t crossing = 0, special = 0, far = 0;
  compare(pre, g, sk, attempt, &crossing, &special, &far);
  return true;
}

// What the construction proves is stronger than what the labels need, and can be checked without any grid edge:
// every cell whose centre lies within sqrt(D) of the closed shadow (an edge's length at most) is in the set.  The
// distance is bounded above by sampling each simplex (barycentric steps of 1/32, the best t >= 0 for each sample),
// so a cell whose bound is <= sqrt(D) is truly that near — the check cannot fail a right set — and the bound is
// tight to ~0.1 cell, so cells near the limit, where a too short reach shows, are plentiful (counted below).
TEST(ShadowCells, EveryCellWithinSqrtDOfTheShadowIsInTheSet) {
  std::mt19937 rng(4242);
  for (const std::vector<int>& shape : std::vector<std::vector<int>>{{14, 12, 11}, {9, 8, 8, 7}}) {
    const int D = static_cast<int>(shape.size());
    const double limit = std::sqrt(static_cast<double>(D));
    std::size_t near_limit = 0, checked = 0;
    for (int trial = 0; trial < 4; ++trial) {
      const Chain sk = random_skeleton(shape, 1 + trial % 2, trial % 2 == 1, rng);
      for (int attempt : {0, 1}) {
        const std::vector<double> v = shadow_direction(D, attempt);
        const ShadowCells set(shape, sk, v);
        double vv = 0;
        for (double x : v) vv += x * x;
        // Sample points of every simplex.
        std::vector<Eigen::VectorXd> samples;
        constexpr int kSteps = 32;
        for (const auto& c : sk.components)
          for (std::size_t k = 0; k < c.simplex_count(); ++k)
            for (int i = 0; i <= kSteps; ++i)
              for (int j = 0; j <= (D == 4 ? kSteps - i : 0); ++j) {
                const int* simplex = c.simplex(k);
                const double a = static_cast<double>(i) / kSteps, b = static_cast<double>(j) / kSteps;
                Eigen::VectorXd x = (1 - a - b) * c.vertices.col(simplex[0]) + a * c.vertices.col(simplex[1]);
                if (D == 4) x += b * c.vertices.col(simplex[2]);
                samples.push_back(x);
              }
        std::size_t cells = 1;
        for (int n : shape) cells *= static_cast<std::size_t>(n);
        for (std::uint32_t idx = 0; idx < cells; ++idx) {
          Eigen::VectorXd y(D);
          std::size_t r = idx;
          for (int d = 0; d < D; ++d) {
            y(d) = static_cast<double>(r % static_cast<std::size_t>(shape[d])) + 0.5;
            r /= static_cast<std::size_t>(shape[d]);
          }
          double best = INFINITY;
          for (const auto& x : samples) {
            double pv = 0;
            for (int d = 0; d < D; ++d) pv += (y(d) - x(d)) * v[d];
            const double t = pv > 0 ? pv / vv : 0;
            double d2 = 0;
            for (int d = 0; d < D; ++d) d2 += (y(d) - x(d) - t * v[d]) * (y(d) - x(d) - t * v[d]);
            best = std::min(best, d2);
          }
          const double dist = std::sqrt(best);
          if (dist <= limit) {
            ++checked;
            near_limit += dist > limit - 0.25;
            EXPECT_TRUE(set.contains(idx)) << "cell " << idx << " at distance <= " << dist << " of the shadow (D " << D
                                           << ", trial " << trial << ", attempt " << attempt << ") is not in the set";
          }
        }
      }
    }
    EXPECT_GT(checked, 2000u) << D;
    EXPECT_GT(near_limit, 200u) << D;  // cells within 1/4 of the limit: where a reach one short would miss some
  }
}

TEST(ShadowCells, LabelsEqualThePerEdgeCountOnRandomGrids) {
  std::mt19937 rng(2026);
  std::size_t crossing = 0, special = 0, far = 0, scenes = 0;
  for (const std::vector<int>& shape : std::vector<std::vector<int>>{{9, 8, 7}, {12, 5, 9}, {6, 5, 5, 4}}) {
    for (int trial = 0; trial < 6; ++trial) {
      const bool snap = trial % 2 == 1;
      const auto g = random_grid(shape, trial < 2 ? 0.0 : 0.15, rng);
      const Chain sk = random_skeleton(shape, 1 + trial % 3, snap, rng);
      for (int attempt : {0, 1, 2}) {
        for (bool chebyshev : {true, false}) {
          const GridSpaceND space(g, sk, chebyshev, 1.0, attempt, EdgeSignatureKind::Exact);
          compare(space, *g, sk, attempt, &crossing, &special, &far);
          GridSpaceND pre(g, sk, chebyshev, 1.0, attempt, EdgeSignatureKind::Exact);
          compare_up_front(pre, *g, sk, attempt);
          ++scenes;
        }
      }
    }
  }
  // The scenes exercised crossing edges, special edges at the shadow and special edges far from it.
  EXPECT_GT(crossing, 1000u);
  EXPECT_GT(special, 10u);
  EXPECT_GT(far, 0u);
  EXPECT_EQ(scenes, 3u * 6 * 3 * 2);
}

TEST(ShadowCells, TimeGridLabelsEqualThePerEdgeCount) {
  // On first use and up front.
  std::mt19937 rng(7);
  std::size_t crossing = 0, special = 0, far = 0, up_front = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const std::vector<int> shape{8, 7, 9};
    const auto g = random_grid(shape, 0.1, rng);
    const Chain sk = random_skeleton(shape, 2, trial % 2 == 1, rng);
    for (int attempt : {0, 1, 3}) {
      const TimeGridSpace space(g, sk, 0.1, attempt, EdgeSignatureKind::Exact);
      compare(space, *g, sk, attempt, &crossing, &special, &far);
      TimeGridSpace pre(g, sk, 0.1, attempt, EdgeSignatureKind::Exact);
      up_front += compare_up_front(pre, *g, sk, attempt) ? 1 : 0;
    }
  }
  EXPECT_GT(crossing, 100u);
  EXPECT_GT(up_front, 5u);
}

// The set is small where the shadow is small: a ring in a 64^3 grid puts a few per cent of the cells near it.
TEST(ShadowCells, TheSetFollowsTheShadowsSurface) {
  const std::vector<int> shape{64, 64, 64};
  Chain sk;
  sk.dimension = 3;
  Component ring = make_component(3, 1, "ring");
  const int n = 60;
  for (int i = 0; i < n; ++i)
    ring.add_vertex(Eigen::Vector3d(32 + 10 * std::cos(2 * M_PI * i / n), 32 + 10 * std::sin(2 * M_PI * i / n), 20.3));
  for (int i = 0; i < n; ++i) ring.add_simplex({i, (i + 1) % n});
  sk.components.push_back(ring);
  const ShadowCells near(shape, sk, shadow_direction(3, 1));
  // The shadow: a tube of circumference ~63 rising ~44 cells; its neighbourhood of a few cells is far below the
  // grid's 262,144 cells.
  EXPECT_GT(near.count(), 63u * 44);
  EXPECT_LT(near.count(), 262144u / 5);
}

}  // namespace
