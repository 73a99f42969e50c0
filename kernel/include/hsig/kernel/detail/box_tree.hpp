// A bounding-box hierarchy over axis-aligned boxes in R^m: the candidate-pair culling of the exact count and
// the near/far split of the Barnes–Hut linking path.  Plain arrays in, overlapping index pairs out.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

namespace hsig::kernel::detail {

class BoxTree {
 public:
  // boxes: n boxes of m intervals each, laid out [lo_0, hi_0, lo_1, hi_1, ...] per box.  threads > 1 builds the
  // root's two subtrees on two threads (large inputs only); the tree is the same node for node.
  BoxTree(int m, std::vector<double> boxes, int threads = 1);
  int dims() const { return m_; }
  std::size_t size() const { return count_; }
  // Calls f(i) for every stored box i that overlaps the query box (closed intervals).
  void query(const double* box, const std::function<void(std::size_t)>& f) const;
  template <class F>
  void query_fast(const double* box, F&& f) const {
    visit([&](const double* x) { return overlaps(x, box); }, f);
  }
  // Calls f(i) for every stored box i that the closed segment from point a to point b (m coordinates each) may
  // meet: the boxes query_fast(box of a and b) would report, less those the segment passes by (a slab test, what
  // matters for long segments, whose own box is large).  Every box is widened by `pad` on each side first, so a
  // box the segment meets is never dropped as long as pad exceeds the rounding of a, b and the slab arithmetic.
  // Box bounds may be infinite (open shadows).
  template <class F>
  void query_segment(const double* a, const double* b, double pad, F&& f) const {
    double box[32];
    for (int d = 0; d < m_; ++d) {
      box[2 * d] = std::min(a[d], b[d]) - pad;
      box[2 * d + 1] = std::max(a[d], b[d]) + pad;
    }
    visit([&](const double* x) { return overlaps(x, box) && segment_meets(x, a, b, pad); }, f);
  }
  // Whether the closed segment from a to b may meet box x widened by `pad` on each side (the slab test of
  // query_segment).
  bool segment_meets(const double* x, const double* a, const double* b, double pad) const {
    double t0 = 0, t1 = 1;
    for (int d = 0; d < m_; ++d) {
      const double delta = b[d] - a[d], lo = x[2 * d] - pad, hi = x[2 * d + 1] + pad;
      if (delta == 0) {
        if (a[d] < lo || a[d] > hi) return false;
        continue;
      }
      double u0 = (lo - a[d]) / delta, u1 = (hi - a[d]) / delta;
      if (u0 > u1) std::swap(u0, u1);
      t0 = std::max(t0, u0);
      t1 = std::min(t1, u1);
      if (t0 > t1) return false;
    }
    return true;
  }
  // Stored box i (2 m bounds), and whether two boxes overlap (closed intervals), as the queries test them.
  const double* box(std::size_t i) const { return &boxes_[i * 2 * m_]; }
  bool overlap(const double* a, const double* b) const { return overlaps(a, b); }
  // The largest modulus of any finite box bound (the scale for query_segment's pad).
  double finite_extent() const { return finite_extent_; }

 private:
  // A node's box is kept apart, in node_boxes_ (2 m doubles per node), so that a node is 32 bytes whatever m is.
  struct Node {
    std::size_t first = 0, count = 0, left = 0, right = 0;
  };
  // Calls f(i) for every stored box i that `accept` takes, descending only into the nodes whose boxes it takes:
  // accept must reject every box inside a node box it rejects (as box-overlap and slab tests do).
  template <class Accept, class F>
  void visit(Accept&& accept, F&& f) const {
    if (nodes_.empty()) return;
    std::size_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top) {
      const std::size_t id = stack[--top];
      const Node& n = nodes_[id];
      if (!accept(&node_boxes_[id * 2 * m_])) continue;
      if (n.count) {
        for (std::size_t k = n.first; k < n.first + n.count; ++k)
          if (accept(&boxes_[order_[k] * 2 * m_])) f(order_[k]);
      } else {
        stack[top++] = n.left;
        stack[top++] = n.right;
      }
    }
  }
  bool overlaps(const double* a, const double* b) const {
    for (int d = 0; d < m_; ++d)
      if (a[2 * d] > b[2 * d + 1] || b[2 * d] > a[2 * d + 1]) return false;
    return true;
  }
  std::size_t build(std::vector<Node>& nodes, std::vector<double>& node_boxes, std::size_t first, std::size_t count,
                    int depth, bool root_only = false);

  int m_;
  std::size_t count_;
  std::vector<double> boxes_;
  std::vector<std::size_t> order_;
  std::vector<Node> nodes_;
  std::vector<double> node_boxes_;
  double finite_extent_ = 0;
};

}  // namespace hsig::kernel::detail
