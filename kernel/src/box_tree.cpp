#include "hsig/kernel/detail/box_tree.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <thread>

namespace hsig::kernel::detail {

BoxTree::BoxTree(int m, std::vector<double> boxes, int threads) : m_(m), boxes_(std::move(boxes)) {
  if (m < 1 || m > 16) throw std::invalid_argument("BoxTree supports 1..16 dimensions");
  count_ = boxes_.size() / (2 * m_);
  for (const double x : boxes_)
    if (std::isfinite(x)) finite_extent_ = std::max(finite_extent_, std::abs(x));
  order_.resize(count_);
  std::iota(order_.begin(), order_.end(), 0);
  if (!count_) return;
  // Two threads pay from 2^12 boxes on (knittubeinit's 18,943 segments: its 2-thread count 76.6 -> 72 ms, medians of
  // 25).  Leaves hold 2..4 boxes and every split halves, so there are fewer than count_ / 2 leaves: count_ nodes bound
  // the tree.
  nodes_.reserve(count_ + 8);
  node_boxes_.reserve((count_ + 8) * 2 * m_);
  if (threads < 2 || count_ < (std::size_t{1} << 12)) {
    build(nodes_, node_boxes_, 0, count_, 0);
    return;
  }
  // The root and its split here, its two subtrees on two threads (disjoint ranges of order_), then laid out as
  // the serial build lays them out — root, left subtree, right subtree — so the tree is the same.
  build(nodes_, node_boxes_, 0, count_, 0, true);
  const std::size_t half = count_ / 2;
  std::vector<Node> right_nodes;
  std::vector<double> right_boxes;
  right_nodes.reserve(count_ / 2 + 8);
  right_boxes.reserve((count_ / 2 + 8) * 2 * m_);
  std::thread right([&] { build(right_nodes, right_boxes, half, count_ - half, 1); });
  build(nodes_, node_boxes_, 0, half, 1);
  right.join();
  const std::size_t offset = nodes_.size();
  nodes_[0].left = 1;
  nodes_[0].right = offset;
  for (Node n : right_nodes) {
    n.left += offset;
    n.right += offset;
    nodes_.push_back(n);
  }
  node_boxes_.insert(node_boxes_.end(), right_boxes.begin(), right_boxes.end());
}

void BoxTree::query(const double* box, const std::function<void(std::size_t)>& f) const { query_fast(box, f); }

std::size_t BoxTree::build(std::vector<Node>& nodes, std::vector<double>& node_boxes, std::size_t first,
                           std::size_t count, int depth, bool root_only) {
  const std::size_t id = nodes.size();
  nodes.emplace_back();
  node_boxes.resize(node_boxes.size() + 2 * m_);
  Node n;
  double box[32];  // this node's box, m <= 16
  for (int d = 0; d < m_; ++d) {
    box[2 * d] = INFINITY;
    box[2 * d + 1] = -INFINITY;
  }
  for (std::size_t k = first; k < first + count; ++k) {
    const double* b = &boxes_[order_[k] * 2 * m_];
    for (int d = 0; d < m_; ++d) {
      box[2 * d] = std::min(box[2 * d], b[2 * d]);
      box[2 * d + 1] = std::max(box[2 * d + 1], b[2 * d + 1]);
    }
  }
  std::copy(box, box + 2 * m_, node_boxes.begin() + static_cast<std::ptrdiff_t>(id * 2 * m_));
  if (count <= 4 || depth > 60) {
    n.first = first;
    n.count = count;
    nodes[id] = n;
    return id;
  }
  // Split the widest axis (infinite extents excluded) at the median of box centres.
  int axis = 0;
  double widest = -1;
  for (int d = 0; d < m_; ++d) {
    const double w = box[2 * d + 1] - box[2 * d];
    if (std::isfinite(w) && w > widest) {
      widest = w;
      axis = d;
    }
  }
  auto centre = [&](std::size_t i) {
    const double* b = &boxes_[i * 2 * m_];
    const double lo = b[2 * axis], hi = b[2 * axis + 1];
    return std::isfinite(hi) ? 0.5 * (lo + hi) : lo;
  };
  const std::size_t half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                   [&](std::size_t a, std::size_t b) { return centre(a) < centre(b); });
  if (root_only) {  // the caller builds the two subtrees
    nodes[id] = n;
    return id;
  }
  n.left = build(nodes, node_boxes, first, half, depth + 1);
  n.right = build(nodes, node_boxes, first + half, count - half, depth + 1);
  nodes[id] = n;
  return id;
}

}  // namespace hsig::kernel::detail
