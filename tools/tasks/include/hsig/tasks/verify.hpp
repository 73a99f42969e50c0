// Every class a plan returns is re-checked: its path's signature re-computed from the path's geometry alone, by the
// kernel's exact evaluator applied to the path's segments and the skeleton — no label cache, no shadow cells, no
// signature table, nothing of the search's labelling but the kernel's predicates.
#pragma once

#include <string>
#include <vector>

#include "hsig/kernel/chain.hpp"
#include "hsig/kernel/path_frame.hpp"
#include "hsig/search/signature_table.hpp"
#include "hsig/tasks/plan.hpp"

namespace hsig::tasks {

/// The signature of a path on a 2-D map in the maps' column-ray frame (search/grid_space_2d.hpp): obstacle k's point
/// (cell (x, y), its centre) casts a ray towards row 0 with an infinitesimal slant to the right, and a path counts its
/// signed crossings.  Counted by kernel::shadow_crossings_along in coordinates (x + 1/2, -(y + 1/2)) with the
/// direction (2^-20, 1), which stands for the infinitesimal slant on maps of fewer than 2^19 rows, and negated (the
/// reflection of the rows reverses orientation).  `points`: the
/// obstacles' cells; `path`: the path's cells, start first.
search::SparseSignature column_ray_signature(const std::vector<std::vector<double>>& points,
                                             const std::vector<std::vector<double>>& path);
/// The same with the path's cells flat: x0, y0, x1, y1, ...
search::SparseSignature column_ray_signature(const std::vector<std::vector<double>>& points,
                                             const std::vector<double>& path_xy);

/// The signature of the polyline `path` (points in R^D, start first) in `frame` against `skeleton`
/// (kernel::signature_in_frame: the exact linking numbers of the path closed by the frame's reference path).
search::SparseSignature frame_signature(const kernel::Chain& skeleton, const kernel::PathFrame& frame,
                                        const std::vector<std::vector<double>>& path);

/// The points a class's path is evaluated through in its result's frame: a time grid's path goes on along time to the
/// goal position at the last step (where the search closes goal states), a path to another component of a collapsed
/// region along that component's closure.
std::vector<std::vector<double>> framed_points(const PlanResult& result, const PlanClass& c);

/// --classify-path: `result` (its map kind, skeleton or obstacle points, shape set) receives the user's path as its
/// one class — `path` as the user gave it (cells, or vertices' coordinates), `points` where it runs in the
/// skeleton's coordinates — with its signature by the same evaluator as the re-check, in the frame of the path's ends
/// (kernel::path_frame; 2-D maps: the column rays), its Euclidean length times `unit` as its cost, and no search.
void classify_path(PlanResult& result, std::vector<std::vector<double>> path, std::vector<std::vector<double>> points,
                   double unit);

/// Re-checks every class of `result` (a single problem, not a batch): sets each PlanClass::verified and
/// result.verification; on the first mismatch, also result.verification.failure (naming the class, both signatures
/// and the labelling route) and the status kCheckFailed.
void verify_classes(PlanResult& result);

}  // namespace hsig::tasks
