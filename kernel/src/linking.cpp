#include "hsig/kernel/linking.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "hsig/kernel/closed_forms.hpp"
#include "hsig/kernel/detail/box_tree.hpp"
#include "hsig/kernel/detail/loops.hpp"
#include "hsig/kernel/detail/threads.hpp"
#include "hsig/kernel/exact.hpp"

namespace hsig::kernel {

using detail::BoxTree;
namespace {

struct Segment {
  Eigen::Vector3d a, b;
  int loop;
};

// The loops' segments, loop by loop (each loop filled on one of `threads` threads, at its offset), after
// detail::check_loops.
std::vector<Segment> segments_of(const std::vector<Component>& loops, int threads = 1) {
  detail::check_loops(loops, threads);
  std::vector<std::size_t> offset(loops.size() + 1, 0);
  for (std::size_t l = 0; l < loops.size(); ++l) offset[l + 1] = offset[l] + loops[l].simplex_count();
  std::vector<Segment> out(offset.back());
  detail::for_each_chunk(
      loops.size(), 1, detail::resolve_threads(threads), [&](std::size_t l, std::size_t, std::size_t) {
        const Component& c = loops[l];
        for (std::size_t s = 0; s < c.simplex_count(); ++s)
          out[offset[l] + s] = {c.vertices.col(c.simplex(s)[0]), c.vertices.col(c.simplex(s)[1]), static_cast<int>(l)};
      });
  return out;
}

}  // namespace

std::string detail::loop_pair(const std::vector<Component>& loops, std::size_t a, std::size_t b) {
  return "loops " + std::to_string(a) + " ('" + loops[a].name + "') and " + std::to_string(b) + " ('" +
         loops[b].name + "')";
}

void detail::check_loops(const std::vector<Component>& loops, int threads) {
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const Component& c = loops[l];
    if (c.dimension() != 3 || c.simplex_order != 2)
      throw InputError("loop " + std::to_string(l) + " ('" + c.name + "') is not a 1-chain in R^3");
  }
  detail::for_each_chunk(
      loops.size(), 1, detail::resolve_threads(threads), [&](std::size_t l, std::size_t, std::size_t) {
        const Component& c = loops[l];
        if (!is_closed(c)) throw InputError("loop " + std::to_string(l) + " ('" + c.name + "') is not closed");
        for (const auto coefficient : c.coefficients)
          if (coefficient != 1)
            throw InputError("loop " + std::to_string(l) + ": linking matrices take unit coefficients");
      });
}

LinkingResult linking_matrix_exact(const std::vector<Component>& loops, int threads, bool sparse) {
  const int T = detail::resolve_threads(threads);
  const auto segs = segments_of(loops, T);
  const std::size_t L = loops.size();
  ExactOptions opt;
  std::string last;
  constexpr std::size_t kChunk = 2048;
  for (int dir = 0; dir < opt.max_directions; ++dir) {
    const std::vector<double> v = shadow_direction(3, dir);
    auto box = [&](const Segment& s, bool shadow, double* b) {
      const double* ends[2] = {s.a.data(), s.b.data()};
      shadow_box(ends, 2, 3, v.data(), shadow, b);
    };
    std::vector<double> boxes(segs.size() * 6);
    detail::for_each_chunk(segs.size(), kChunk * 8, T, [&](std::size_t, std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) box(segs[i], true, &boxes[i * 6]);
    });
    BoxTree tree(3, std::move(boxes), T);
    // Lk(a, b) is the signed count of crossings of a's segments over b's shadow, for any one ordered pair: only
    // a < b is counted, and mirrored.  Integers, so the chunks' partial counts add up alike in any order.
    const std::size_t chunks = (segs.size() + kChunk - 1) / kChunk;
    std::vector<std::unordered_map<std::uint64_t, std::int64_t>> counts(chunks);
    std::vector<std::size_t> candidates(chunks, 0);
    LinkingResult r;
    r.direction = dir;
    try {
      detail::for_each_chunk(segs.size(), kChunk, T, [&](std::size_t k, std::size_t begin, std::size_t end) {
        double q[6];
        for (std::size_t i = begin; i < end; ++i) {
          box(segs[i], false, q);
          const double* ap[2] = {segs[i].a.data(), segs[i].b.data()};
          tree.query_fast(q, [&](std::size_t j) {
            if (segs[j].loop <= segs[i].loop) return;
            ++candidates[k];
            const double* bp[2] = {segs[j].a.data(), segs[j].b.data()};
            const std::uint64_t key = static_cast<std::uint64_t>(segs[i].loop) * L + segs[j].loop;
            switch (shadow_crossing(ap, 1, bp, 1, 3, v.data())) {
              case CrossingKind::None: break;
              case CrossingKind::Positive: counts[k][key] += 1; break;
              case CrossingKind::Negative: counts[k][key] -= 1; break;
              case CrossingKind::Meets:
                throw DegenerateGeometry(detail::loop_pair(loops, segs[i].loop, segs[j].loop) + " meet");
              case CrossingKind::Degenerate:
                throw DegenerateDirection("the direction is special for " +
                                          detail::loop_pair(loops, segs[i].loop, segs[j].loop));
            }
          });
        }
      });
    } catch (const DegenerateDirection& e) {
      last = e.what();
      continue;
    }
    // The chunks' counts summed per loop pair (integers: any order gives the same sums), in increasing key order.
    std::vector<std::pair<std::uint64_t, std::int64_t>> pairs;
    for (std::size_t k = 0; k < chunks; ++k) {
      r.candidates += candidates[k];
      pairs.insert(pairs.end(), counts[k].begin(), counts[k].end());
      counts[k] = {};
    }
    std::sort(pairs.begin(), pairs.end());
    for (std::size_t i = 0; i < pairs.size();) {
      std::int64_t lk = 0;
      const std::uint64_t key = pairs[i].first;
      for (; i < pairs.size() && pairs[i].first == key; ++i) lk += pairs[i].second;
      if (lk != 0) r.linked.push_back({static_cast<std::uint32_t>(key / L), static_cast<std::uint32_t>(key % L), lk});
    }
    if (!sparse) {
      r.matrix = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(L), static_cast<Eigen::Index>(L));
      for (const LinkedPair& p : r.linked) r.matrix(p.a, p.b) = r.matrix(p.b, p.a) = static_cast<double>(p.lk);
    }
    return r;
  }
  throw DegenerateGeometry("no shadow direction is generic for the loop collection (do two loops overlap?); the last " +
                           std::string("tried: ") + last);
}

LinkingResult linking_matrix_direct(const std::vector<Component>& loops, int threads) {
  const int T = detail::resolve_threads(threads);
  detail::check_loops(loops, T);
  const std::size_t L = loops.size();
  LinkingResult r;
  r.matrix = Eigen::MatrixXd::Zero(L, L);
  // Each loop as a polyline (structure of arrays) for the vectorized closed-form sum, one square root per pair, and
  // the box of its vertices: two loops in disjoint boxes are separated by a plane, so they do not link — their
  // entry is exactly 0 and is not summed (the loop-pair cull).
  std::vector<PolylineSoA> line(L);
  std::vector<Eigen::AlignedBox3d> boxes(L);
  detail::for_each_chunk(L, 1, T, [&](std::size_t l, std::size_t, std::size_t) {
    line[l] = polylines_of(loops[l]);
    for (std::size_t k = 0; k < line[l].size(); ++k)
      boxes[l].extend(Eigen::Vector3d(line[l].x[k], line[l].y[k], line[l].z[k]));
  });
  // Row a (the upper triangle, mirrored below) is summed by one thread in a fixed order: the same additions
  // whatever the thread count.
  std::vector<std::size_t> pairs(L, 0);
  detail::for_each_chunk(L, 1, T, [&](std::size_t a, std::size_t, std::size_t) {
    for (std::size_t b = a + 1; b < L; ++b) {
      if (!boxes[a].intersects(boxes[b])) continue;  // apart: not linked, the entry is exactly 0
      const double v = polyline_pair_sum(line[a], line[b]);
      if (!std::isfinite(v)) throw DegenerateGeometry(detail::loop_pair(loops, a, b) + " meet");
      r.matrix(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = v;
      pairs[a] += loops[a].simplex_count() * loops[b].simplex_count();
    }
  });
  for (std::size_t a = 0; a < L; ++a) {
    r.near_pairs += pairs[a];
    for (std::size_t b = 0; b < a; ++b) r.matrix(a, b) = r.matrix(b, a);
  }
  return r;
}

std::string to_string(LinkingMethod m) {
  switch (m) {
    case LinkingMethod::Exact: return "exact";
    case LinkingMethod::Direct: return "closed-form";
    case LinkingMethod::BarnesHut: return "barnes-hut";
  }
  return "?";
}

LinkingResult linking_matrix(const std::vector<Component>& loops, const LinkingOptions& options) {
  if (loops.empty()) throw InputError("a linking matrix needs at least one loop");
  if (options.sparse && options.method != LinkingMethod::Exact)
    throw InputError("a sparse linking result (the linked pairs only) is made by the exact method, not by " +
                     to_string(options.method));
  switch (options.method) {
    case LinkingMethod::Exact: return linking_matrix_exact(loops, options.threads, options.sparse);
    case LinkingMethod::Direct: return linking_matrix_direct(loops, options.threads);
    case LinkingMethod::BarnesHut:
      if (!(options.theta > 0 && options.theta < 1))
        throw InputError("the Barnes-Hut opening ratio theta must lie in (0, 1)");
      return linking_matrix_barnes_hut(loops, options.theta, options.threads, options.tolerance);
  }
  throw InputError("unknown linking method");
}

}  // namespace hsig::kernel
