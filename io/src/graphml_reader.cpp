// GraphML roadmaps read as a stream with expat (graphml_reader.hpp).  Expat is an event parser without recursion,
// with its own guard against entity expansion; this file keeps the roadmap's state between its events.
#include "graphml_reader.hpp"

#include <expat.h>

#include <array>
#include <charconv>
#include <cerrno>
#include <cstring>
#include <memory>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "hsig/kernel/errors.hpp"

namespace hsig::io::detail {

namespace {

constexpr std::size_t kMaxValueBytes = 4096;  // the text of one <data> or <default>
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;

// The slots of ParsedRoadmap's vertex array: x, y, z, t, collapse.
int node_slot(const std::string& name) {
  static const char* names[] = {"x", "y", "z", "t", "collapse"};
  for (int i = 0; i < 5; ++i)
    if (name == names[i]) return i;
  return -1;
}

struct Key {
  int node_slot = -1;  // the vertex value it gives, or -1
  bool edge_weight = false;
  bool has_default = false;
  double default_value = kRoadmapAbsent;
};

enum class In { Nothing, Node, Edge, Key };

struct Reader {
  Reader(const std::string& p, ParsedRoadmap& o, std::size_t d) : path(p), out(o), max_depth(d) {}
  const std::string& path;
  ParsedRoadmap& out;
  std::size_t max_depth;
  XML_Parser parser = nullptr;
  std::string error;  // the first error, with its line; the parse stops there
  std::size_t depth = 0;
  int graphs = 0;
  std::unordered_map<std::string, Key> keys;
  std::unordered_map<std::string, std::pair<std::uint32_t, std::size_t>> nodes;  // id -> index, line
  struct PendingEnd {
    std::size_t edge;
    bool target;
    std::string id;
    std::size_t line;
  };
  std::vector<PendingEnd> pending;  // edge ends named before their node
  In in = In::Nothing;
  std::string key_id;                  // the <key> being read
  std::array<double, 5> vertex{};      // the <node> being read
  double weight = kRoadmapAbsent;      // the <edge> being read
  const Key* data_key = nullptr;       // the <data> being read, or nullptr when its key is ignored
  bool in_value = false;               // inside <data> or <default>: text is collected
  std::string value;

  std::size_t line() const { return static_cast<std::size_t>(XML_GetCurrentLineNumber(parser)); }
  void fail(const std::string& why) {
    if (error.empty()) error = path + ": line " + std::to_string(line()) + ": " + why;
    XML_StopParser(parser, XML_FALSE);
  }
  double number(const std::string& text, const char* what) {
    std::size_t b = 0, e = text.size();
    while (b < e && std::strchr(" \t\r\n", text[b])) ++b;
    while (e > b && std::strchr(" \t\r\n", text[e - 1])) --e;
    if (b < e && text[b] == '+') ++b;
    double v = 0;
    const auto r = std::from_chars(text.data() + b, text.data() + e, v);
    if (b == e || r.ec != std::errc() || r.ptr != text.data() + e) {
      fail(std::string(what) + " '" + text.substr(0, 64) + "' is not a number");
      return kRoadmapAbsent;
    }
    return v;
  }
};

// Element names without a namespace prefix ("g:node" is a node).
const char* local(const XML_Char* name) {
  const char* colon = std::strrchr(name, ':');
  return colon ? colon + 1 : name;
}

const XML_Char* attribute(const XML_Char** atts, const char* name) {
  for (int i = 0; atts[i]; i += 2)
    if (std::strcmp(local(atts[i]), name) == 0) return atts[i + 1];
  return nullptr;
}

void XMLCALL on_start(void* user, const XML_Char* raw_name, const XML_Char** atts) {
  auto& r = *static_cast<Reader*>(user);
  if (++r.depth > r.max_depth)
    return r.fail("GraphML nested deeper than " + std::to_string(r.max_depth) + " levels (not a roadmap file)");
  const char* name = local(raw_name);
  if (std::strcmp(name, "key") == 0) {
    const char* id = attribute(atts, "id");
    if (!id) return r.fail("a <key> without an id");
    const char* for_ = attribute(atts, "for");
    const char* attr_name = attribute(atts, "attr.name");
    const std::string f = for_ ? for_ : "all", n = attr_name ? attr_name : "";
    Key k;
    if (f == "node" || f == "all") k.node_slot = node_slot(n);
    if (f == "edge" || f == "all") k.edge_weight = n == "weight";
    r.keys[id] = k;
    r.key_id = id;
    r.in = In::Key;
  } else if (std::strcmp(name, "default") == 0 && r.in == In::Key) {
    r.in_value = true;
    r.value.clear();
  } else if (std::strcmp(name, "graph") == 0) {
    if (++r.graphs > 1) return r.fail("a second <graph> (a roadmap file holds one graph)");
    const char* d = attribute(atts, "edgedefault");
    if (d && std::strcmp(d, "directed") == 0)
      return r.fail("the graph is directed (edgedefault=\"directed\"): a roadmap's edges are undirected");
  } else if (std::strcmp(name, "node") == 0) {
    if (r.in != In::Nothing) return r.fail("a <node> inside another node or edge (nested graphs are not roadmaps)");
    const char* id = attribute(atts, "id");
    if (!id) return r.fail("a <node> without an id");
    if (r.out.vertices.size() >= 0xFFFFFFFEu) return r.fail("more than 2^32 - 2 nodes");
    const auto index = static_cast<std::uint32_t>(r.out.vertices.size());
    const auto [it, fresh] = r.nodes.emplace(id, std::make_pair(index, r.line()));
    if (!fresh)
      return r.fail(std::string("node id '") + id + "' is defined twice (first on line " +
                    std::to_string(it->second.second) + "): every node needs its own id");
    r.vertex.fill(kRoadmapAbsent);
    r.in = In::Node;
  } else if (std::strcmp(name, "edge") == 0) {
    if (r.in != In::Nothing) return r.fail("an <edge> inside a node or another edge");
    const char* directed = attribute(atts, "directed");
    if (directed && std::strcmp(directed, "true") == 0)
      return r.fail("the edge is directed (directed=\"true\"): a roadmap's edges are undirected");
    const std::size_t k = r.out.edges.size();
    ParsedRoadmap::Edge e{0, 0, kRoadmapAbsent};
    for (const bool target : {false, true}) {
      const char* end = attribute(atts, target ? "target" : "source");
      if (!end) return r.fail(std::string("an <edge> without a ") + (target ? "target" : "source"));
      const auto it = r.nodes.find(end);
      if (it != r.nodes.end())
        (target ? e.b : e.a) = it->second.first;
      else
        r.pending.push_back({k, target, end, r.line()});
    }
    r.out.edges.push_back(e);
    r.weight = kRoadmapAbsent;
    r.in = In::Edge;
  } else if (std::strcmp(name, "hyperedge") == 0) {
    return r.fail("a <hyperedge> (a roadmap's edges join two nodes)");
  } else if (std::strcmp(name, "data") == 0 && (r.in == In::Node || r.in == In::Edge)) {
    const char* key = attribute(atts, "key");
    if (!key) return r.fail("a <data> without a key");
    const auto it = r.keys.find(key);
    if (it == r.keys.end()) return r.fail(std::string("a <data> names the key '") + key + "', which no <key> declares");
    const Key& k = it->second;
    r.data_key = (r.in == In::Node ? k.node_slot >= 0 : k.edge_weight) ? &k : nullptr;
    r.in_value = true;
    r.value.clear();
  }
}

void XMLCALL on_text(void* user, const XML_Char* s, int len) {
  auto& r = *static_cast<Reader*>(user);
  if (!r.in_value) return;
  if (r.value.size() + static_cast<std::size_t>(len) > kMaxValueBytes)
    return r.fail("a value longer than " + std::to_string(kMaxValueBytes) + " bytes");
  r.value.append(s, static_cast<std::size_t>(len));
}

void XMLCALL on_end(void* user, const XML_Char* raw_name) {
  auto& r = *static_cast<Reader*>(user);
  --r.depth;
  const char* name = local(raw_name);
  if (std::strcmp(name, "default") == 0 && r.in == In::Key && r.in_value) {
    r.in_value = false;
    Key& k = r.keys[r.key_id];
    if (k.node_slot >= 0 || k.edge_weight) {
      k.default_value = r.number(r.value, "the default of key");
      k.has_default = true;
    }
  } else if (std::strcmp(name, "key") == 0) {
    r.in = In::Nothing;
  } else if (std::strcmp(name, "data") == 0 && r.in_value) {
    r.in_value = false;
    if (!r.data_key) return;
    const double v = r.number(r.value, r.in == In::Node ? "a node value" : "an edge value");
    if (r.in == In::Node)
      r.vertex[static_cast<std::size_t>(r.data_key->node_slot)] = v;
    else
      r.weight = v;
    r.data_key = nullptr;
  } else if (std::strcmp(name, "node") == 0 && r.in == In::Node) {
    for (const auto& [id, k] : r.keys)
      if (k.has_default && k.node_slot >= 0 && r.vertex[static_cast<std::size_t>(k.node_slot)] == kRoadmapAbsent)
        r.vertex[static_cast<std::size_t>(k.node_slot)] = k.default_value;
    r.out.vertices.push_back(r.vertex);
    r.in = In::Nothing;
  } else if (std::strcmp(name, "edge") == 0 && r.in == In::Edge) {
    if (r.weight == kRoadmapAbsent)
      for (const auto& [id, k] : r.keys)
        if (k.has_default && k.edge_weight) r.weight = k.default_value;
    r.out.edges.back().weight = r.weight;
    r.in = In::Nothing;
  }
}

}  // namespace

void read_graphml(InputFile& in, const std::string& path, ParsedRoadmap& out, std::size_t max_depth,
                  std::size_t max_bytes) {
  const std::string too_large = "-byte limit for this kind of file";
  if (in.regular() && in.size() > max_bytes)
    throw kernel::InputError(path + ": " + std::to_string(in.size()) + " bytes, more than the " +
                             std::to_string(max_bytes) + too_large);
  out = {};
  Reader r(path, out, max_depth);
  std::unique_ptr<std::remove_pointer_t<XML_Parser>, void (*)(XML_Parser)> parser(XML_ParserCreate(nullptr),
                                                                                  XML_ParserFree);
  if (!parser) throw std::bad_alloc();
  r.parser = parser.get();
  XML_SetUserData(r.parser, &r);
  XML_SetElementHandler(r.parser, on_start, on_end);
  XML_SetCharacterDataHandler(r.parser, on_text);
  // A node takes at least about 40 bytes of GraphML (`<node id="n"><data key="x">..</data>...</node>`): the id table
  // is sized once from a regular file's length instead of rehashing as it grows.
  if (in.regular()) r.nodes.reserve(static_cast<std::size_t>(in.size() / 64));
  std::vector<char> block(kBlockBytes);
  std::size_t total = 0;
  bool done = false;
  while (!done) {
    errno = 0;
    in.stream().read(block.data(), static_cast<std::streamsize>(block.size()));
    if (in.stream().bad())
      throw kernel::InputError(path + ": read error" + (errno ? std::string(": ") + std::strerror(errno) : ""));
    const auto got = static_cast<std::size_t>(in.stream().gcount());
    total += got;
    if (total > max_bytes)
      throw kernel::InputError(path + ": more than the " + std::to_string(max_bytes) + too_large);
    done = got < block.size();
    if (XML_Parse(r.parser, block.data(), static_cast<int>(got), done) == XML_STATUS_ERROR) {
      if (r.error.empty())
        r.error = path + ": line " + std::to_string(r.line()) + ": malformed GraphML (" +
                  XML_ErrorString(XML_GetErrorCode(r.parser)) + ")";
      throw kernel::InputError(r.error);
    }
  }
  if (!r.error.empty()) throw kernel::InputError(r.error);
  for (const auto& p : r.pending) {
    const auto it = r.nodes.find(p.id);
    if (it == r.nodes.end())
      throw kernel::InputError(path + ": line " + std::to_string(p.line) + ": an edge names node '" + p.id +
                               "', which the file does not define");
    (p.target ? out.edges[p.edge].b : out.edges[p.edge].a) = it->second.first;
  }
}

}  // namespace hsig::io::detail
