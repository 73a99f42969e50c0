// Text to typed values for the task requests, as the command line gives them: number lists, points, cells and
// signatures.  Every error is an OptionError naming the option.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "hsig/search/signature_table.hpp"

namespace hsig::tasks {

/// "x,y,..." as finite doubles (no empty entries, no NaN or infinity).
std::vector<double> parse_numbers(const std::string& text, const std::string& option);
/// One finite number.
double parse_number(const std::string& text, const std::string& option);
/// One number that is a whole number in lo .. hi ("12", "1e3" and "12.0" are; "1.5" is not).
long long parse_integer(const std::string& text, const std::string& option, long long lo, long long hi);
/// A box "xmin,ymin,zmin,xmax,ymax,zmax" with each min below its max and finite sides.
Eigen::AlignedBox3d parse_box(const std::string& text, const std::string& option);

/// A start or goal: coordinates (cells, metres or roadmap coordinates, by map kind) or, for roadmaps, "#i", a vertex.
struct PointSpec {
  std::vector<double> coords;           ///< the coordinates, when given so
  std::optional<std::uint32_t> vertex;  ///< the vertex index of "#i"
};
PointSpec parse_point(const std::string& text, const std::string& option);

/// "FROM:TO:STEP" (or "FROM:TO"), non-negative integers, any of them empty (then nullopt).
std::vector<std::optional<std::size_t>> split_range(const std::string& text, const std::string& option);

/// Integer cells "x,y[,...]" separated by ';' (a path, given cell by cell).
std::vector<std::vector<long long>> parse_cells(const std::string& text, const std::string& option);
/// Points "x,y,...;x,y,...": finite numbers, ';' between points (OptionError naming `option` otherwise).
std::vector<std::vector<double>> parse_point_list(const std::string& text, const std::string& option);

/// A homology signature as given: dense "1,0,-1" (one entry per obstacle, length checked against the map later) or
/// sparse "3:1,7:-1" (obstacle:value, the others 0).  Entries must be integers within 32 bits.
struct SignatureSpec {
  search::SparseSignature entries;          ///< normalized
  std::optional<std::size_t> dense_length;  ///< the number of entries of a dense signature
  std::size_t max_obstacle = 0;             ///< largest obstacle index named (sparse form)
};
/// Signatures separated by ';'.
std::vector<SignatureSpec> parse_signatures(const std::string& text, const std::string& option);

/// The signature for a map of `obstacles` obstacles: OptionError when a dense one has the wrong length or a sparse
/// one names an obstacle that does not exist.
search::SparseSignature signature_for(const SignatureSpec& s, std::size_t obstacles, const std::string& option);

}  // namespace hsig::tasks
