// Reader of MovingAI scenario files (`.scen`, version 1): the benchmark's start/goal pairs with their optimal
// octile lengths, for scenario batches (`hsig plan --scen`).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hsig::io {

/// One scenario line: "bucket map width height start-x start-y goal-x goal-y optimal-length".
struct Scenario {
  std::size_t index = 0;   ///< 0-based position among the file's scenarios
  std::size_t line = 0;    ///< 1-based line in the file, for messages
  int bucket = 0;          ///< the benchmark's difficulty bucket (optimal length / 4, rounded down)
  std::string map;         ///< the map as the file names it
  int map_width = 0;       ///< the map's size as the file states it
  int map_height = 0;      ///< the map's size as the file states it
  int start_x = 0;         ///< start column
  int start_y = 0;         ///< start row (from the top)
  int goal_x = 0;          ///< goal column
  int goal_y = 0;          ///< goal row
  double optimal = 0;      ///< the optimal length (octile moves without corner cutting), as printed
  int optimal_digits = 0;  ///< significant digits printed for `optimal`, for comparisons at its precision
};

/// Most scenarios a file may hold.
constexpr std::size_t kMaxScenarios = std::size_t{1} << 24;

/// Reads a `.scen` file ("version 1" first, then one scenario per line; tabs or spaces between the nine fields).
/// Throws kernel::InputError naming the file, the line and the field for anything malformed.
std::vector<Scenario> read_movingai_scenarios(const std::string& path);

}  // namespace hsig::io
