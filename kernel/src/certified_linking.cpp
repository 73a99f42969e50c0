#include "hsig/kernel/certified_linking.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

#include "hsig/kernel/detail/box_tree.hpp"
#include "hsig/kernel/detail/threads.hpp"
#include "hsig/kernel/errors.hpp"

namespace hsig::kernel {
namespace {

// One sub-span: its cubic Bézier control points, its curve, and where it sits along the curve (span index and the
// dyadic parameter interval [num / 2^depth, (num + 1) / 2^depth) within the span) so the chords can be put in order.
struct Box {
  Eigen::Vector3d lo, hi;
};

bool overlap(const Box& a, const Box& b) {
  return (a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all();
}

struct Piece {
  std::array<Eigen::Vector3d, 4> b;
  Box box{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // contains the piece and its chord (the control points'
                                                              // box, widened by the rounding margin)
  std::uint32_t curve = 0;
  std::uint32_t span = 0;
  std::uint64_t num = 0;
  int depth = 0;
};

Box box_of(const Piece& p, double pad) {
  Box b{p.b[0], p.b[0]};
  for (int i = 1; i < 4; ++i) {
    b.lo = b.lo.cwiseMin(p.b[i]);
    b.hi = b.hi.cwiseMax(p.b[i]);
  }
  b.lo.array() -= pad;
  b.hi.array() += pad;
  return b;
}

// de Casteljau at t = 1/2: two halves whose control points are convex combinations of the parent's, so each half's
// hull lies in the parent's.
std::pair<Piece, Piece> split(const Piece& p, double pad) {
  const Eigen::Vector3d m01 = 0.5 * (p.b[0] + p.b[1]), m12 = 0.5 * (p.b[1] + p.b[2]), m23 = 0.5 * (p.b[2] + p.b[3]);
  const Eigen::Vector3d a = 0.5 * (m01 + m12), c = 0.5 * (m12 + m23), mid = 0.5 * (a + c);
  Piece left = p, right = p;
  left.b = {p.b[0], m01, a, mid};
  right.b = {mid, c, m23, p.b[3]};
  left.depth = right.depth = p.depth + 1;
  left.num = 2 * p.num;
  right.num = 2 * p.num + 1;
  // A half's box is its own control points' box clipped to the parent's: both contain the half (its hull lies in the
  // parent's), and the clipping makes boxes shrink exactly, so pieces apart stay apart.
  for (Piece* h : {&left, &right}) {
    const Box own = box_of(*h, pad);
    h->box.lo = own.lo.cwiseMax(p.box.lo);
    h->box.hi = own.hi.cwiseMin(p.box.hi);
  }
  return {left, right};
}

// The spans of one curve in Bézier form (the sampling formulas of sample_curves, rewritten in the Bernstein basis).
void bezier_spans(const CurveSet& set, std::uint32_t c, const std::string& source, std::vector<Piece>* out) {
  const auto& P = set.curves[c].control;
  const long n = P.cols();
  const bool closed = set.curves[c].closed;
  const long spans = spline_spans(set.kind, n, closed, source + ": curve " + std::to_string(c));
  auto at = [&](long i) -> Eigen::Vector3d {
    if (closed) return P.col(((i % n) + n) % n);
    return P.col(std::clamp(i, 0L, n - 1));
  };
  for (long i = 0; i < spans; ++i) {
    Piece p;
    p.curve = c;
    p.span = static_cast<std::uint32_t>(i);
    switch (set.kind) {
      case SplineKind::CatmullRom: {
        const Eigen::Vector3d p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
        p.b = {p1, p1 + (p2 - p0) / 6.0, p2 - (p3 - p1) / 6.0, p2};
        break;
      }
      case SplineKind::BSpline: {
        const Eigen::Vector3d p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
        p.b = {(p0 + 4 * p1 + p2) / 6.0, (2 * p1 + p2) / 3.0, (p1 + 2 * p2) / 3.0, (p1 + 4 * p2 + p3) / 6.0};
        break;
      }
      case SplineKind::Bezier: p.b = {at(3 * i), at(3 * i + 1), at(3 * i + 2), at(3 * i + 3)}; break;
      case SplineKind::Polyline: {
        // A segment as a degenerate cubic: its hull is the segment itself.
        const Eigen::Vector3d a = at(i), b = at(i + 1);
        p.b = {a, (2 * a + b) / 3.0, (a + 2 * b) / 3.0, b};
        break;
      }
    }
    out->push_back(p);
  }
}

// The pairs (i, j), i < j, of pieces of different curves whose boxes meet (a bounding-box hierarchy over all of
// them, queried with each, in chunks on `threads` threads), in an order that does not depend on the thread count.
std::vector<std::pair<std::uint32_t, std::uint32_t>> overlapping(const std::vector<Piece>& pieces, int threads) {
  const std::size_t n = pieces.size();
  std::vector<double> flat(6 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      flat[6 * i + 2 * d] = pieces[i].box.lo[d];
      flat[6 * i + 2 * d + 1] = pieces[i].box.hi[d];
    }
  const detail::BoxTree tree(3, flat, detail::resolve_threads(threads));
  constexpr std::size_t kChunk = 4096;
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> found((n + kChunk - 1) / kChunk);
  detail::for_each_chunk(n, kChunk, detail::resolve_threads(threads),
                         [&](std::size_t k, std::size_t begin, std::size_t end) {
                           for (std::size_t i = begin; i < end; ++i)
                             tree.query_fast(&flat[6 * i], [&](std::size_t j) {
                               if (j > i && pieces[j].curve != pieces[i].curve)
                                 found[k].emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
                             });
                         });
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (auto& chunk : found) out.insert(out.end(), chunk.begin(), chunk.end());
  return out;
}

}  // namespace

CertifiedLinking certified_linking(const CurveSet& set, const std::string& source, const CertifyOptions& options) {
  CertifiedLinking out;
  std::vector<Piece> pieces;
  {
    std::size_t spans = 0;
    for (std::uint32_t c = 0; c < set.curves.size(); ++c)
      spans += static_cast<std::size_t>(spline_spans(set.kind, set.curves[c].control.cols(), set.curves[c].closed,
                                                     source + ": curve " + std::to_string(c)));
    pieces.reserve(spans + spans / 4);  // refinement usually adds a few tenths
  }
  // Two curves with the same control points coincide: every sub-span of one meets the other at every depth, and
  // the refinement would double them until the memory ran out.  Refused at once (curves compared by their sorted
  // control points, so a closed curve started elsewhere or reversed is found too).
  {
    std::map<std::vector<double>, std::uint32_t> seen;
    for (std::uint32_t c = 0; c < set.curves.size(); ++c) {
      const auto& P = set.curves[c].control;
      std::vector<std::array<double, 3>> pts;
      for (Eigen::Index i = 0; i < P.cols(); ++i) pts.push_back({P(0, i) + 0.0, P(1, i) + 0.0, P(2, i) + 0.0});
      std::sort(pts.begin(), pts.end());
      std::vector<double> key;
      for (const auto& p : pts) key.insert(key.end(), p.begin(), p.end());
      const auto [it, fresh] = seen.emplace(std::move(key), c);
      if (!fresh)
        throw DegenerateGeometry(source + ": curves " + std::to_string(it->second) + " and " + std::to_string(c) +
                                 " have the same control points: they coincide, so their linking number is not "
                                 "defined");
    }
  }
  for (std::uint32_t c = 0; c < set.curves.size(); ++c) bezier_spans(set, c, source, &pieces);
  out.spans = pieces.size();
  if (pieces.empty()) throw InputError(source + ": no curves");
  Eigen::Vector3d lo = pieces[0].b[0], hi = lo;
  for (const auto& p : pieces)
    for (const auto& q : p.b) {
      if (!q.allFinite()) throw InputError(source + ": curve " + std::to_string(p.curve) + " has a non-finite point");
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  // Rounding in the subdivision is relative to the coordinates' magnitude, so the margin scales with the larger of
  // the scene's extent and its distance from the origin.
  const double scale = std::max({(hi - lo).maxCoeff(), lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff(), 1e-300});
  const double pad = options.margin * scale;
  for (auto& p : pieces) p.box = box_of(p, pad);
  if (set.kind != SplineKind::Polyline) {
    // Split both pieces of every meeting pair; the halves' meeting pairs are among the four pairs of halves of the
    // parents' pairs — boxes only shrink, so nothing else can meet.  One hierarchy query, at the start; each round
    // then costs in proportion to the pairs still meeting.  A split piece keeps its index for its first half, the
    // second is appended (the order is restored by the sort below).
    auto pairs = overlapping(pieces, options.threads);
    std::vector<std::uint32_t> second(pieces.size(), 0);  // split piece -> its second half's index
    std::vector<std::uint32_t> split_now;
    while (!pairs.empty()) {
      ++out.rounds;
      split_now.clear();
      for (const auto& [i, j] : pairs)
        for (const std::uint32_t k : {i, j})
          if (second[k] == 0) {
            second[k] = 1;  // marked; the index is set below
            split_now.push_back(k);
          }
      std::sort(split_now.begin(), split_now.end());  // halves appended in index order: deterministic
      const std::size_t bytes = (pieces.size() + split_now.size()) * (sizeof(Piece) + sizeof(std::uint32_t)) +
                                4 * pairs.size() * sizeof(pairs[0]);
      if (pieces.size() + split_now.size() > options.max_segments || bytes > options.max_memory_bytes) {
        // The two curves with the most sub-spans still meeting: where the refinement goes.
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> by_curves;
        for (const auto& [i, j] : pairs) ++by_curves[std::minmax(pieces[i].curve, pieces[j].curve)];
        const auto worst = std::max_element(by_curves.begin(), by_curves.end(),
                                            [](const auto& a, const auto& b) { return a.second < b.second; });
        throw LimitExceeded(source + ": certifying the linking numbers needs more than " +
                            (bytes > options.max_memory_bytes
                                 ? std::to_string(options.max_memory_bytes >> 20) + " MiB"
                                 : std::to_string(options.max_segments) + " sub-spans") +
                            " after " + std::to_string(out.rounds) + " rounds; curves " +
                            std::to_string(worst->first.first) + " and " + std::to_string(worst->first.second) +
                            " still have " + std::to_string(worst->second) +
                            " pairs of sub-spans that meet (do they run along each other, or meet?)");
      }
      for (const std::uint32_t k : split_now) {
        if (pieces[k].depth >= options.max_depth) {
          std::uint32_t other = pieces[k].curve;
          for (const auto& [i, j] : pairs)
            if (i == k || j == k) other = pieces[i == k ? j : i].curve;
          throw DegenerateGeometry(source + ": curves " + std::to_string(std::min(pieces[k].curve, other)) + " and " +
                                   std::to_string(std::max(pieces[k].curve, other)) + " cannot be separated after " +
                                   std::to_string(options.max_depth) +
                                   " halvings of a span (they meet, or come within rounding of each other): their "
                                   "linking number is not defined");
        }
        auto [a, b] = split(pieces[k], pad);
        out.max_depth = std::max(out.max_depth, a.depth);
        pieces[k] = a;
        second[k] = static_cast<std::uint32_t>(pieces.size());
        pieces.push_back(b);
      }
      second.resize(pieces.size(), 0);
      std::vector<std::pair<std::uint32_t, std::uint32_t>> next;
      for (const auto& [i, j] : pairs)
        for (const std::uint32_t x : {i, second[i]})
          for (const std::uint32_t y : {j, second[j]})
            if (overlap(pieces[x].box, pieces[y].box)) next.emplace_back(std::min(x, y), std::max(x, y));
      for (const std::uint32_t k : split_now) second[k] = 0;
      pairs = std::move(next);
    }
  }
  out.segments = pieces.size();
  // The polygons: per curve, the sub-spans' start points in curve order (span, then dyadic position); closed
  // curves close on their first point, open ones end at the last sub-span's end.
  std::sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) {
    if (a.curve != b.curve) return a.curve < b.curve;
    if (a.span != b.span) return a.span < b.span;
    // Compare num / 2^depth exactly: scale both to the deeper level.
    const int d = std::max(a.depth, b.depth);
    return (a.num << (d - a.depth)) < (b.num << (d - b.depth));
  });
  for (std::size_t i = 0; i < pieces.size();) {
    std::size_t j = i;
    while (j < pieces.size() && pieces[j].curve == pieces[i].curve) ++j;
    const bool closed = set.curves[pieces[i].curve].closed;
    const long m = static_cast<long>(j - i) + (closed ? 0 : 1);
    Component comp = make_component(3, 1, "curve" + std::to_string(pieces[i].curve));
    comp.vertices.resize(3, m);
    for (std::size_t k = i; k < j; ++k) comp.vertices.col(static_cast<long>(k - i)) = pieces[k].b[0];
    if (!closed) comp.vertices.col(m - 1) = pieces[j - 1].b[3];
    for (long k = 0; k + 1 < m; ++k) comp.add_simplex({static_cast<int>(k), static_cast<int>(k + 1)});
    if (closed) comp.add_simplex({static_cast<int>(m - 1), 0});
    out.loops.push_back(std::move(comp));
    i = j;
  }
  if (options.count) out.linking = linking_matrix_exact(out.loops, options.threads, options.sparse);
  return out;
}

}  // namespace hsig::kernel
