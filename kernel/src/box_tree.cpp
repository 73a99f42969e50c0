#include "hsig/kernel/detail/box_tree.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace hsig::kernel::detail {

BoxTree::BoxTree(int m, std::vector<double> boxes) : m_(m), boxes_(std::move(boxes)) {
  if (m < 1 || m > 16) throw std::invalid_argument("BoxTree supports 1..16 dimensions");
  count_ = boxes_.size() / (2 * m_);
  order_.resize(count_);
  std::iota(order_.begin(), order_.end(), 0);
  if (count_) {
    // Leaves hold 2..4 boxes and every split halves, so there are fewer than count_ / 2 leaves: 2 count_ nodes
    // bound the tree.
    nodes_.reserve(count_ + 8);
    node_boxes_.reserve((count_ + 8) * 2 * m_);
    build(0, count_, 0);
  }
}

void BoxTree::query(const double* box, const std::function<void(std::size_t)>& f) const { query_fast(box, f); }

std::size_t BoxTree::build(std::size_t first, std::size_t count, int depth) {
  const std::size_t id = nodes_.size();
  nodes_.emplace_back();
  node_boxes_.resize(node_boxes_.size() + 2 * m_);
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
  std::copy(box, box + 2 * m_, node_boxes_.begin() + static_cast<std::ptrdiff_t>(id * 2 * m_));
  if (count <= 4 || depth > 60) {
    n.first = first;
    n.count = count;
    nodes_[id] = n;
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
  n.left = build(first, half, depth + 1);
  n.right = build(first + half, count - half, depth + 1);
  nodes_[id] = n;
  return id;
}

}  // namespace hsig::kernel::detail
