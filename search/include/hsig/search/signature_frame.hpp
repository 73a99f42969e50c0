// How the skeleton-labelled spaces report every signature in one frame (kernel/path_frame.hpp).  Their edge labels
// depend on the attempt — the shadow direction, or the phi base point — that was generic for the edges a search met,
// and for paths that are not closed that shifts every signature by a constant.  The frame of the search's ends
// fixes the constant: the start state carries the correction  crossings(R) - labels(R)  for the frame's reference
// path R, so a path's signature is lk(P - R, S) + crossings(R) on every attempt and every labelling route.
//
// A space takes part through four optional hooks (space.hpp):
//   s.skeleton() -> const kernel::Chain&                      the chain its labels count
//   s.point(v) -> Eigen::VectorXd                             where vertex v lies in the skeleton's coordinates
//   s.frame_ends(start, goal) -> std::pair<VectorXd, VectorXd> the ends every path is labelled between (a time
//                                                             grid's goal: at the last step, where goal_increment
//                                                             closes paths to)
//   s.polyline_labels(points) -> SparseSignature              the sum of its own labels of a polyline's segments
#pragma once

#include <Eigen/Core>
#include <climits>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/path_frame.hpp"
#include "hsig/search/signature_table.hpp"

namespace hsig::search {

namespace detail {
template <class S, class = void>
struct has_signature_frame : std::false_type {};
template <class S>
struct has_signature_frame<
    S, std::void_t<decltype(std::declval<const S&>().skeleton()), decltype(std::declval<const S&>().point(0u)),
                   decltype(std::declval<const S&>().frame_ends(0u, 0u)),
                   decltype(std::declval<const S&>().polyline_labels(std::declval<const Eigen::MatrixXd&>()))>>
    : std::true_type {};
}  // namespace detail

/// True when Space has the four frame hooks above.
template <class Space>
constexpr bool has_signature_frame_v = detail::has_signature_frame<Space>::value;

/// The start signature that puts a space's labels into `frame`: the frame's reference crossings minus the space's
/// own labels of the reference path (`reference_labels`, from polyline_labels(frame.reference)).
inline SparseSignature frame_correction(const kernel::PathFrame& frame, const SparseSignature& reference_labels) {
  SparseSignature s;
  for (std::size_t j = 0; j < frame.reference_crossings.size(); ++j)
    if (frame.reference_crossings[j]) {
      if (frame.reference_crossings[j] > INT32_MAX || frame.reference_crossings[j] < INT32_MIN)
        throw std::overflow_error("signature entry out of 32-bit range");
      s.emplace_back(static_cast<std::uint32_t>(j), static_cast<std::int32_t>(frame.reference_crossings[j]));
    }
  for (const auto& [k, v] : reference_labels) s.emplace_back(k, -v);
  return normalized(std::move(s));
}

}  // namespace hsig::search
