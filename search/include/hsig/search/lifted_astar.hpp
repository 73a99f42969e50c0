// H-augmented A* (paper section 6.2) on an implicit base graph: states (vertex, homology signature), expanded in
// order of f = g + w h; the first expansion of the goal in each signature is the least-cost path of that class.
// Generic over a Space (the base graph, its costs, heuristic and edge signature increments), with a BGL-style
// visitor that sees each class as it is found.  Bounded by expansions, cost and states; reports what stopped it.
#pragma once

#include "hsig/search/signature_table.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <set>
#include <string>
#include <vector>

namespace hsig::search {

// Space concept:
//   using Vertex = std::uint32_t;
//   template <class F> void for_each_neighbor(Vertex v, F&& f) const;   // f(Vertex u, double cost, uint32 inc)
//   double heuristic(Vertex v, Vertex goal) const;                       // admissible, consistent
//   std::size_t vertex_count() const;          // optional: vertices are 0 .. count-1 (dense per-vertex storage)
// `inc` is an increment id registered in the SignatureTable (0: the edge crosses nothing).

struct SearchBounds {
  std::size_t max_expansions = 200000000;
  double max_cost = std::numeric_limits<double>::infinity();         // absolute
  double max_cost_factor = std::numeric_limits<double>::infinity();  // over the shortest path's cost
  std::size_t max_states = 200000000;                                // memory bound (lifted states stored)
};

struct ClassQuery {
  std::size_t k = 1;                        // how many classes (k best), or 1 with `target`
  std::set<std::uint32_t> target;           // if non-empty: only these signature ids are accepted
  std::set<std::uint32_t> blocked;          // never accepted
  double heuristic_weight = 1.0;            // weighted A* (> 1: faster, costs within the weight of optimal)
  // Open list: a monotone radix queue when the weight is 1 (a consistent heuristic makes popped f non-decreasing;
  // cheaper than a heap on the large open lists of multi-class searches), else a 4-ary heap.  false: always the
  // heap (kept for comparison in the benchmark).
  bool radix_queue = true;
};

enum class StopReason { FoundAll, Exhausted, MaxExpansions, MaxCost, MaxStates };

inline std::string to_string(StopReason r) {
  switch (r) {
    case StopReason::FoundAll: return "found-all";
    case StopReason::Exhausted: return "exhausted";
    case StopReason::MaxExpansions: return "max-expansions";
    case StopReason::MaxCost: return "max-cost";
    case StopReason::MaxStates: return "max-states";
  }
  return "?";
}

template <class Vertex>
struct ClassPath {
  std::size_t rank = 0;
  double cost = 0;
  std::uint32_t signature = 0;
  std::vector<Vertex> path;
};

template <class Vertex>
struct SearchResult {
  std::vector<ClassPath<Vertex>> classes;
  std::size_t expanded = 0, generated = 0, states = 0;
  std::size_t memory_bytes = 0;  // nodes + state index + peak open list, at the end of the search
  double shortest_cost = std::numeric_limits<double>::infinity();  // cost of the first goal expansion (any class)
  StopReason stop = StopReason::Exhausted;
  double seconds = 0;
};

// Open-addressing map from lifted state keys (vertex, signature) to node indices: one probe sequence in a flat
// array, no allocation per state (std::unordered_map spends most of the lifted search's time here).
class StateIndex {
 public:
  StateIndex() { rehash(1u << 12); }
  // Returns the stored value for `key`, inserting `value` if absent; *inserted tells which.
  std::uint32_t find_or_insert(std::uint64_t key, std::uint32_t value, bool* inserted) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());
    std::size_t i = mix(key) & mask_;
    while (true) {
      Slot& s = slots_[i];
      if (s.value == kEmpty) {
        s.key = key;
        s.value = value;
        ++size_;
        *inserted = true;
        return value;
      }
      if (s.key == key) {
        *inserted = false;
        return s.value;
      }
      i = (i + 1) & mask_;
    }
  }
  std::size_t bytes() const { return slots_.size() * sizeof(Slot); }

 private:
  static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
  struct Slot {
    std::uint64_t key;
    std::uint32_t value;
  };
  static std::size_t mix(std::uint64_t k) {
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdull;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
  void rehash(std::size_t n) {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign(n, Slot{0, kEmpty});
    mask_ = n - 1;
    size_ = 0;
    for (const Slot& s : old)
      if (s.value != kEmpty) {
        bool ins;
        find_or_insert(s.key, s.value, &ins);
      }
  }
  std::vector<Slot> slots_;
  std::size_t mask_ = 0, size_ = 0;
};

namespace detail {
// Optional Space hooks: is_goal(v, goal) (default v == goal) and goal_increment(v) (default 0), used by spaces whose
// goal is a set of vertices (a position at any time) and whose goal states must be closed to one reference point
// before their signatures are compared.
template <class S, class V>
auto is_goal(const S& s, V v, V g, int) -> decltype(s.is_goal(v, g)) {
  return s.is_goal(v, g);
}
template <class S, class V>
bool is_goal(const S&, V v, V g, long) {
  return v == g;
}
template <class S, class V>
auto goal_increment(const S& s, V v, int) -> decltype(s.goal_increment(v)) {
  return s.goal_increment(v);
}
template <class S, class V>
std::uint32_t goal_increment(const S&, V, long) {
  return 0;
}
}  // namespace detail

// Visitor: class_found(ClassPath) as each class is found; optionally progress(SearchProgress) every 2^16
// expansions, for displays of long searches.
struct SearchProgress {
  std::size_t expanded = 0, states = 0, open = 0, classes = 0;
  double f = 0;  // the f of the state being expanded: a lower bound on the cost of every class still to come
};

struct NullSearchVisitor {
  template <class C>
  void class_found(const C&) {}
};

namespace detail {
template <class V>
auto progress(V& vis, const SearchProgress& p, int) -> decltype(vis.progress(p)) {
  return vis.progress(p);
}
template <class V>
void progress(V&, const SearchProgress&, long) {}
}  // namespace detail

// Lifted states stored per base vertex: head[v] starts a chain through the nodes of v's first kMaxChain states
// (newest first).  Neighbouring vertices have neighbouring heads, so a lookup touches one nearby word, then the
// nodes it needs anyway.  A vertex with more states (weak heuristics on many classes: dozens per vertex) puts the
// rest in a hash of (vertex, signature), so no lookup walks more than kMaxChain nodes.  Used when the Space
// tells its vertex count (the hash alone serves the others).
class VertexChains {
 public:
  explicit VertexChains(std::size_t n) : head_(n, kNone), length_(n, 0) {}
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  static constexpr std::uint8_t kMaxChain = 6;
  std::uint32_t& head(std::uint32_t v) { return head_[v]; }
  std::uint8_t& length(std::uint32_t v) { return length_[v]; }
  std::size_t bytes() const { return head_.size() * (sizeof(std::uint32_t) + sizeof(std::uint8_t)); }

 private:
  std::vector<std::uint32_t> head_;
  std::vector<std::uint8_t> length_;
};

namespace detail {
template <class S>
auto vertex_count(const S& s, int) -> decltype(static_cast<std::size_t>(s.vertex_count())) {
  return static_cast<std::size_t>(s.vertex_count());
}
template <class S>
std::size_t vertex_count(const S&, long) {
  return 0;
}

// Binary min-heap would do; a 4-ary heap halves its depth, and 16-byte entries keep four children in one cache
// line.  Entries order by f, then larger g (deeper first), then older node: a total order.
struct OpenEntry {
  double f;
  float g;  // tie-break only; the node holds the exact g
  std::uint32_t node;
};
inline bool open_before(const OpenEntry& a, const OpenEntry& b) {
  if (a.f != b.f) return a.f < b.f;
  if (a.g != b.g) return a.g > b.g;
  return a.node < b.node;
}
class HeapOpenList {
 public:
  bool empty() const { return h_.empty(); }
  std::size_t size() const { return h_.size(); }
  const OpenEntry& top() const { return h_.front(); }
  void push(const OpenEntry& e) {
    std::size_t i = h_.size();
    h_.push_back(e);
    while (i > 0) {
      const std::size_t p = (i - 1) / 4;
      if (!open_before(e, h_[p])) break;
      h_[i] = h_[p];
      i = p;
    }
    h_[i] = e;
  }
  void pop() {
    const OpenEntry last = h_.back();
    h_.pop_back();
    if (h_.empty()) return;
    const std::size_t n = h_.size();
    std::size_t i = 0;
    while (true) {
      const std::size_t c = 4 * i + 1;
      if (c >= n) break;
      std::size_t best = c;
      const std::size_t e = std::min(c + 4, n);
      for (std::size_t j = c + 1; j < e; ++j)
        if (open_before(h_[j], h_[best])) best = j;
      if (!open_before(h_[best], last)) break;
      h_[i] = h_[best];
      i = best;
    }
    h_[i] = last;
  }

 private:
  std::vector<OpenEntry> h_;
};
// Monotone radix queue on the bit patterns of non-negative f (ordered like the doubles): an entry lives in the
// bucket of the highest bit where its key differs from the last popped minimum, so pushes are appends and a pop
// redistributes one bucket.  Keys below the last minimum (rounding in g + h, at the ulp level for a consistent
// heuristic) are taken as equal to it.  Equal keys pop newest first: the deeper state, as the heap's tie-break.
class RadixOpenList {
 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  void push(const OpenEntry& e) {
    std::uint64_t k = key(e.f);
    if (k < last_) k = last_;
    buckets_[bucket(k)].push_back({k, e.node, e.g});
    ++size_;
  }
  // The minimum entry (call only when not empty); pop() removes it.
  OpenEntry top() {
    settle();
    const Item& it = buckets_[0].back();
    double f;
    std::memcpy(&f, &it.key, sizeof f);
    return {f, it.g, it.node};
  }
  void pop() {
    settle();
    buckets_[0].pop_back();
    --size_;
  }

 private:
  struct Item {
    std::uint64_t key;
    std::uint32_t node;
    float g;
  };
  static std::uint64_t key(double f) {
    std::uint64_t k;
    f = f > 0 ? f : 0.0;  // also maps -0.0 to +0.0
    std::memcpy(&k, &f, sizeof k);
    return k;
  }
  int bucket(std::uint64_t k) const { return k == last_ ? 0 : 64 - __builtin_clzll(k ^ last_); }
  void settle() {
    if (!buckets_[0].empty()) return;
    int i = 1;
    while (buckets_[i].empty()) ++i;
    std::uint64_t m = buckets_[i][0].key;
    for (const Item& it : buckets_[i]) m = std::min(m, it.key);
    last_ = m;
    std::vector<Item> moving;
    moving.swap(buckets_[i]);
    for (const Item& it : moving) buckets_[bucket(it.key)].push_back(it);
    moving.clear();
    moving.swap(buckets_[i]);  // keep the capacity
  }
  std::vector<Item> buckets_[65];
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

// One of the two open lists, chosen at run time.
class OpenList {
 public:
  explicit OpenList(bool radix) : radix_(radix) {}
  bool empty() const { return radix_ ? r_.empty() : h_.empty(); }
  std::size_t size() const { return radix_ ? r_.size() : h_.size(); }
  OpenEntry top() { return radix_ ? r_.top() : h_.top(); }
  void pop() { radix_ ? r_.pop() : h_.pop(); }
  void push(const OpenEntry& e) { radix_ ? r_.push(e) : h_.push(e); }

 private:
  bool radix_;
  RadixOpenList r_;
  HeapOpenList h_;
};
}  // namespace detail

template <class Space, class Visitor = NullSearchVisitor>
SearchResult<typename Space::Vertex> lifted_astar(const Space& space, SignatureTable& table,
                                                  typename Space::Vertex start, typename Space::Vertex goal,
                                                  const ClassQuery& query, const SearchBounds& bounds,
                                                  Visitor&& visitor = Visitor{}) {
  using Vertex = typename Space::Vertex;
  static_assert(sizeof(Vertex) <= 4, "lifted states key vertices by 32-bit ids");
  const auto t0 = std::chrono::steady_clock::now();
  constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  // A state's data in two parallel arrays: the 8-byte links (signature, closed bit, next state of the same vertex)
  // are all a chain walk reads, so they are kept apart from g, parent and vertex to make the walk's cache misses
  // land in an array a third of the size.
  struct Node {
    double g;
    std::uint32_t parent;
    Vertex vertex;
  };
  struct Link {
    std::uint32_t sig : 31;
    std::uint32_t closed : 1;
    std::uint32_t next;  // next state of the same vertex (VertexChains)
  };
  std::vector<Node> nodes;
  std::vector<Link> links;
  const std::size_t n_vertices = detail::vertex_count(space, 0);
  VertexChains chains(n_vertices);
  StateIndex index;
  const bool use_chains = n_vertices > 0;
  detail::OpenList open(query.radix_queue && query.heuristic_weight == 1.0);
  std::size_t peak_open = 0;
  SearchResult<Vertex> result;
  std::set<std::uint32_t> found;
  const double w = query.heuristic_weight;

  // The node of state (u, s), created with cost g2 and parent `from` if new; *inserted tells which.
  auto find_or_insert = [&](Vertex u, std::uint32_t s, double g2, std::uint32_t from, bool* inserted) {
    const auto id_new = static_cast<std::uint32_t>(nodes.size());
    std::uint32_t id;
    if (use_chains) {
      std::uint32_t& h = chains.head(static_cast<std::uint32_t>(u));
      for (id = h; id != kNone; id = links[id].next)
        if (links[id].sig == s) {
          *inserted = false;
          return id;
        }
      std::uint8_t& len = chains.length(static_cast<std::uint32_t>(u));
      if (len < VertexChains::kMaxChain) {
        nodes.push_back({g2, from, u});
        links.push_back({s, 0u, h});
        h = id_new;
        ++len;
        *inserted = true;
        return id_new;
      }
    }
    id = index.find_or_insert((static_cast<std::uint64_t>(s) << 32) | static_cast<std::uint32_t>(u), id_new,
                              inserted);
    if (*inserted) {
      nodes.push_back({g2, from, u});
      links.push_back({s, 0u, kNone});
    }
    return id;
  };

  bool ins = false;
  find_or_insert(start, SignatureTable::kZero, 0.0, kNone, &ins);
  open.push({w * space.heuristic(start, goal), 0.0f, 0});
  result.generated = 1;
  result.stop = StopReason::Exhausted;
  while (!open.empty()) {
    const detail::OpenEntry top = open.top();
    open.pop();
    // A node's g only improves before it is closed, and its h is fixed, so a re-pushed node's newer entry has the
    // smaller f and is popped first: every other entry of it is met closed.
    if (links[top.node].closed) continue;
    if (top.f > bounds.max_cost) {
      result.stop = StopReason::MaxCost;
      break;
    }
    if (std::isfinite(result.shortest_cost) && top.f > bounds.max_cost_factor * result.shortest_cost) {
      result.stop = StopReason::MaxCost;
      break;
    }
    if (result.expanded >= bounds.max_expansions) {
      result.stop = StopReason::MaxExpansions;
      break;
    }
    links[top.node].closed = 1;
    ++result.expanded;
    if ((result.expanded & 0xFFFF) == 0)
      detail::progress(visitor,
                       SearchProgress{result.expanded, nodes.size(), open.size(), result.classes.size(), top.f}, 0);
    const Vertex v = nodes[top.node].vertex;
    const double g = nodes[top.node].g;
    const std::uint32_t sig = links[top.node].sig;
    const std::uint32_t self = top.node;
    if (detail::is_goal(space, v, goal, 0)) {
      if (!std::isfinite(result.shortest_cost)) result.shortest_cost = g;
      const std::uint32_t s = table.apply(sig, detail::goal_increment(space, v, 0));
      const bool accept = !query.blocked.count(s) && (query.target.empty() || query.target.count(s)) && !found.count(s);
      if (accept) {
        found.insert(s);
        ClassPath<Vertex> cp;
        cp.rank = result.classes.size() + 1;
        cp.cost = g;
        cp.signature = s;
        for (std::uint32_t i = self; i != kNone; i = nodes[i].parent) cp.path.push_back(nodes[i].vertex);
        std::reverse(cp.path.begin(), cp.path.end());
        visitor.class_found(cp);
        result.classes.push_back(std::move(cp));
        const std::size_t wanted = query.target.empty() ? query.k : std::min(query.k, query.target.size());
        if (result.classes.size() >= wanted) {
          result.stop = StopReason::FoundAll;
          break;
        }
      }
      // Goal states are expanded too: a class may need paths through the goal (on a ring roadmap every class
      // but the two direct ones winds past it).
    }
    bool full = false;
    space.for_each_neighbor(v, [&](Vertex u, double cost, std::uint32_t inc) {
      if (full) return;
      const std::uint32_t s2 = inc ? table.apply(sig, inc) : sig;
      if (s2 >= 0x80000000u) throw std::length_error("too many homology signatures (2^31)");
      const double g2 = g + cost;
      if (nodes.size() >= bounds.max_states) {
        full = true;
        return;
      }
      bool inserted = false;
      const std::uint32_t id = find_or_insert(u, s2, g2, self, &inserted);
      if (!inserted) {
        if (links[id].closed) return;
        Node& m = nodes[id];
        if (g2 >= m.g) return;
        m.g = g2;
        m.parent = self;
      }
      ++result.generated;
      const double hv = space.heuristic(u, goal);
      if (!std::isfinite(hv)) return;  // the goal cannot be reached from u
      open.push({g2 + w * hv, static_cast<float>(g2), id});
      peak_open = std::max(peak_open, open.size());
    });
    if (full) {
      result.stop = StopReason::MaxStates;
      break;
    }
  }
  result.states = nodes.size();
  result.memory_bytes = nodes.capacity() * sizeof(Node) + links.capacity() * sizeof(Link) +
                        (use_chains ? chains.bytes() : 0) + index.bytes() + peak_open * sizeof(detail::OpenEntry);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace hsig::search
