#include "hsig/search/problem.hpp"

#include <algorithm>

namespace hsig::search {

SearchBounds operator&(const SearchBounds& a, const SearchBounds& b) {
  SearchBounds r;
  r.max_expansions = std::min(a.max_expansions, b.max_expansions);
  r.max_states = std::min(a.max_states, b.max_states);
  r.max_memory_bytes = std::min(a.max_memory_bytes, b.max_memory_bytes);
  r.max_cost = std::min(a.max_cost, b.max_cost);
  r.max_cost_factor = std::min(a.max_cost_factor, b.max_cost_factor);
  r.max_seconds = std::min(a.max_seconds, b.max_seconds);
  if (a.stop_requested && b.stop_requested)
    r.stop_requested = [x = a.stop_requested, y = b.stop_requested] { return x() || y(); };
  else
    r.stop_requested = a.stop_requested ? a.stop_requested : b.stop_requested;
  return r;
}

std::string to_string(StopReason r) {
  switch (r) {
    case StopReason::FoundAll: return "found-all";
    case StopReason::Exhausted: return "exhausted";
    case StopReason::MaxExpansions: return "max-expansions";
    case StopReason::MaxCost: return "max-cost";
    case StopReason::MaxStates: return "max-states";
    case StopReason::MaxMemory: return "max-memory";
    case StopReason::MaxTime: return "max-time";
    case StopReason::Stopped: return "stopped";
  }
  return "?";
}

}  // namespace hsig::search
