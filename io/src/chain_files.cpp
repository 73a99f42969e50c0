#include "hsig/io/chain_files.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <map>
#include <numeric>
#include <sstream>
#include <vector>

#include "hsig/io/bcc.hpp"
#include "hsig/io/chain_json.hpp"
#include "hsig/io/detail/input_file.hpp"
#include "hsig/io/file_kind.hpp"
#include "hsig/io/output_set.hpp"

namespace hsig::io {

using kernel::Chain;
using kernel::Component;
using kernel::InputError;

using detail::words;

namespace {

constexpr std::size_t kMaxPolygonVertices = 1 << 16;

double parse_coordinate(const std::string& tok, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end != tok.c_str() + tok.size() || errno == ERANGE || !std::isfinite(v))
    throw InputError(where + "'" + tok + "' is not a finite number");
  return v;
}

// Union-find over vertex ids, for splitting simplices into connected pieces.
struct Pieces {
  std::vector<int> parent;
  explicit Pieces(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

// Splits `simplices` (order `order`, indices into `verts`) into connected components (shared vertices), each with
// its own vertex array, named `name` (with "#k" appended when there are several).  Points are one component each.
// Work and memory follow the group's own simplices and the vertices they use, not the whole file's vertices, so that
// a file of many objects reads in time linear in its size.
void add_pieces(Chain& ch, const std::string& name, int order, const std::vector<int>& simplices,
                const std::vector<Eigen::Vector3d>& verts) {
  if (simplices.empty()) return;
  const std::size_t count = simplices.size() / order;
  // The vertices this group uses, in increasing order: local index = position in `used`.
  std::vector<int> used(simplices);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::vector<int> local_index(simplices.size());
  for (std::size_t i = 0; i < simplices.size(); ++i)
    local_index[i] = static_cast<int>(std::lower_bound(used.begin(), used.end(), simplices[i]) - used.begin());
  std::vector<int> piece_of(count);
  int pieces = 0;
  if (order == 1) {
    std::iota(piece_of.begin(), piece_of.end(), 0);
    pieces = static_cast<int>(count);
  } else {
    Pieces uf(used.size());
    for (std::size_t s = 0; s < count; ++s)
      for (int i = 1; i < order; ++i) uf.join(local_index[s * order], local_index[s * order + i]);
    std::vector<int> number(used.size(), -1);  // root -> piece, in order of first use
    for (std::size_t s = 0; s < count; ++s) {
      int& n = number[static_cast<std::size_t>(uf.find(local_index[s * order]))];
      if (n < 0) n = pieces++;
      piece_of[s] = n;
    }
  }
  std::vector<Component> comps(pieces);
  for (int p = 0; p < pieces; ++p)
    comps[p] = kernel::make_component(3, order - 1, pieces == 1 ? name : name + "#" + std::to_string(p + 1));
  // Each used vertex gets its index in its piece when the piece first meets it (-1: not yet).
  std::vector<int> in_piece(used.size(), -1);
  std::vector<int> idx(order);
  for (std::size_t s = 0; s < count; ++s) {
    const int p = piece_of[s];
    for (int i = 0; i < order; ++i) {
      const int l = local_index[s * order + i];
      // A vertex lies in one piece, except that points (order 1) are a piece each even when they repeat a vertex.
      if (in_piece[l] < 0 || order == 1) in_piece[l] = comps[p].add_vertex(verts[static_cast<std::size_t>(used[l])]);
      idx[i] = in_piece[l];
    }
    comps[p].add_simplex(idx);
  }
  for (auto& c : comps) ch.components.push_back(std::move(c));
}

// A chain in R^3 laid out for OBJ and PLY: one vertex array, simplices by component, orientation folded in.
struct Flat {
  std::vector<Eigen::Vector3d> verts;
  std::vector<std::vector<int>> simplices;  // per component, order-sized groups
  int order = 0;
};
Flat flatten(const Chain& chain, const char* format) {
  if (chain.dimension != 3)
    throw InputError(std::string(format) + " holds chains in R^3; this one is in R^" + std::to_string(chain.dimension) +
                     " (write .json)");
  Flat f;
  for (const auto& c : chain.components) {
    if (f.order && c.simplex_order != f.order)
      throw InputError(std::string(format) + " files here hold one simplex dimension; the chain mixes them");
    f.order = c.simplex_order;
    const int base = static_cast<int>(f.verts.size());
    for (Eigen::Index v = 0; v < c.vertices.cols(); ++v) f.verts.push_back(c.vertices.col(v));
    std::vector<int> s;
    for (std::size_t k = 0; k < c.simplex_count(); ++k) {
      std::vector<int> idx(c.simplex(k), c.simplex(k) + c.simplex_order);
      if (c.coefficients[k] == -1 && idx.size() >= 2)
        std::swap(idx[0], idx[1]);
      else if (c.coefficients[k] != 1)
        throw InputError(std::string(format) + " cannot hold the coefficient " + std::to_string(c.coefficients[k]) +
                         " of component '" + c.name + "' (write .json)");
      for (int i : idx) s.push_back(base + i);
    }
    f.simplices.push_back(std::move(s));
  }
  return f;
}

std::string component_name(const std::string& n) {
  std::string out;
  for (char ch : n) out += std::isspace(static_cast<unsigned char>(ch)) ? '_' : ch;
  return out.empty() ? "component" : out;
}

}  // namespace

Chain read_chain_obj(const std::string& path) {
  detail::InputFile f(path, false);
  std::vector<Eigen::Vector3d> verts;
  struct Group {
    std::string name;
    std::vector<int> lines, faces, points;
  };
  std::vector<Group> groups{{"object", {}, {}, {}}};
  std::string line;
  auto index = [&](const std::string& tok) {
    const std::string head = tok.substr(0, tok.find('/'));
    errno = 0;
    char* end = nullptr;
    const long long k = std::strtoll(head.c_str(), &end, 10);
    const long long n = static_cast<long long>(verts.size());
    if (head.empty() || end != head.c_str() + head.size() || errno == ERANGE)
      throw InputError(f.where() + "'" + tok + "' is not a vertex index");
    const long long i = k < 0 ? n + k : k - 1;
    if (k == 0 || i < 0 || i >= n)
      throw InputError(f.where() + "vertex index " + tok + " is outside 1.." + std::to_string(n));
    return static_cast<int>(i);
  };
  while (f.next_line(line)) {
    const auto w = words(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string& tag = w[0];
    if (tag == "v") {
      if (w.size() < 4) throw InputError(f.where() + "a vertex needs x y z");
      if (verts.size() >= (std::size_t{1} << 30)) throw kernel::LimitExceeded(f.where() + "more than 2^30 vertices");
      verts.emplace_back(parse_coordinate(w[1], f.where()), parse_coordinate(w[2], f.where()),
                         parse_coordinate(w[3], f.where()));
    } else if (tag == "o" || tag == "g") {
      std::string name = line.substr(line.find(tag) + tag.size());
      name = name.substr(std::min(name.size(), name.find_first_not_of(" \t")));
      groups.push_back({name.empty() ? tag + std::to_string(groups.size()) : name, {}, {}, {}});
    } else if (tag == "l" || tag == "f" || tag == "p") {
      if (w.size() - 1 > kMaxPolygonVertices) throw InputError(f.where() + "more than 65536 indices on one line");
      std::vector<int> idx;
      for (std::size_t i = 1; i < w.size(); ++i) idx.push_back(index(w[i]));
      Group& g = groups.back();
      if (tag == "p") {
        g.points.insert(g.points.end(), idx.begin(), idx.end());
      } else if (tag == "l") {
        if (idx.size() < 2) throw InputError(f.where() + "a line needs at least two vertices");
        for (std::size_t i = 0; i + 1 < idx.size(); ++i) {
          if (idx[i] == idx[i + 1]) continue;  // a repeated vertex adds a segment of length zero: none
          g.lines.push_back(idx[i]);
          g.lines.push_back(idx[i + 1]);
        }
      } else {
        if (idx.size() < 3) throw InputError(f.where() + "a face needs at least three vertices");
        for (std::size_t i = 1; i + 1 < idx.size(); ++i) {
          g.faces.push_back(idx[0]);
          g.faces.push_back(idx[i]);
          g.faces.push_back(idx[i + 1]);
        }
      }
    }
    // vt, vn, s, usemtl, mtllib and other tags carry nothing a chain needs.
  }
  bool lines = false, faces = false, points = false;
  for (const auto& g : groups) {
    lines = lines || !g.lines.empty();
    faces = faces || !g.faces.empty();
    points = points || !g.points.empty();
  }
  if (int(lines) + int(faces) + int(points) == 0)
    throw InputError(path + ": no points (p), polylines (l) or faces (f)");
  if (int(lines) + int(faces) + int(points) > 1)
    throw InputError(path + ": mixes points, polylines and faces; a chain file holds one simplex dimension");
  Chain ch;
  ch.dimension = 3;
  for (const auto& g : groups) {
    add_pieces(ch, g.name, 2, g.lines, verts);
    add_pieces(ch, g.name, 3, g.faces, verts);
    add_pieces(ch, g.name, 1, g.points, verts);
  }
  kernel::validate(ch, path);
  return ch;
}

namespace {

// PLY: the header's elements and properties, and values read in any of the three formats.
struct PlyProperty {
  std::string name, type, count_type;  // count_type non-empty for lists
};
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
};

int ply_type_size(const std::string& t, const std::string& where) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  throw InputError(where + "unknown PLY type '" + t + "'");
}

class PlyValues {
 public:
  PlyValues(detail::InputFile& f, int format) : f_(f), format_(format) {}
  double read(const std::string& type) {
    if (format_ == 0) return ascii();
    const int n = ply_type_size(type, f_.path() + ": ");
    unsigned char b[8];
    if (!f_.stream().read(reinterpret_cast<char*>(b), n)) throw InputError(f_.path() + ": the data ends early");
    if ((format_ == 2) != big_endian_host()) std::reverse(b, b + n);
    auto as = [&](auto v) {
      std::memcpy(&v, b, sizeof v);
      return static_cast<double>(v);
    };
    if (type == "char" || type == "int8") return as(std::int8_t{});
    if (type == "uchar" || type == "uint8") return as(std::uint8_t{});
    if (type == "short" || type == "int16") return as(std::int16_t{});
    if (type == "ushort" || type == "uint16") return as(std::uint16_t{});
    if (type == "int" || type == "int32") return as(std::int32_t{});
    if (type == "uint" || type == "uint32") return as(std::uint32_t{});
    if (type == "float" || type == "float32") return as(float{});
    return as(double{});
  }

 private:
  static bool big_endian_host() {
    const std::uint16_t x = 1;
    unsigned char c;
    std::memcpy(&c, &x, 1);
    return c == 0;
  }
  double ascii() {
    while (pos_ >= toks_.size()) {
      if (!f_.next_line(line_)) throw InputError(f_.path() + ": the data ends early");
      toks_ = words(line_);
      pos_ = 0;
    }
    return parse_coordinate(toks_[pos_++], f_.where());
  }
  detail::InputFile& f_;
  int format_;  // 0 ascii, 1 little endian, 2 big endian
  std::string line_;
  std::vector<std::string> toks_;
  std::size_t pos_ = 0;
};

}  // namespace

Chain read_chain_ply(const std::string& path) {
  detail::InputFile f(path, true);
  std::string line;
  if (!f.next_line(line) || line != "ply") throw InputError(path + ": not a PLY file (no 'ply' line)");
  int format = -1;
  std::vector<PlyElement> elements;
  while (true) {
    if (!f.next_line(line)) throw InputError(path + ": the header has no end_header");
    const auto w = words(line);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() < 2) throw InputError(f.where() + "bad format line");
      format = w[1] == "ascii" ? 0 : w[1] == "binary_little_endian" ? 1 : w[1] == "binary_big_endian" ? 2 : -2;
      if (format == -2) throw InputError(f.where() + "unknown PLY format '" + w[1] + "'");
    } else if (w[0] == "element") {
      if (w.size() != 3) throw InputError(f.where() + "an element line is 'element NAME COUNT'");
      errno = 0;
      char* end = nullptr;
      const unsigned long long n = std::strtoull(w[2].c_str(), &end, 10);
      if (end != w[2].c_str() + w[2].size() || errno == ERANGE || w[2][0] == '-')
        throw InputError(f.where() + "'" + w[2] + "' is not an element count");
      elements.push_back({w[1], n, {}});
    } else if (w[0] == "property") {
      if (elements.empty()) throw InputError(f.where() + "a property before any element");
      if (w.size() == 3) {
        ply_type_size(w[1], f.where());
        elements.back().props.push_back({w[2], w[1], ""});
      } else if (w.size() == 5 && w[1] == "list") {
        ply_type_size(w[2], f.where());
        ply_type_size(w[3], f.where());
        elements.back().props.push_back({w[4], w[3], w[2]});
      } else {
        throw InputError(f.where() + "bad property line");
      }
    } else {
      throw InputError(f.where() + "unexpected header line '" + w[0] + "'");
    }
  }
  if (format < 0) throw InputError(path + ": the header has no format line");
  // Each record takes at least 2 bytes in ASCII and its fixed size in binary: counts beyond the file are refused
  // before anything is allocated for them.
  std::uint64_t need = 0;
  for (const auto& e : elements) {
    std::uint64_t rec = 0;
    for (const auto& p : e.props)
      rec += format == 0 ? 2 : ply_type_size(p.count_type.empty() ? p.type : p.count_type, "");
    if (rec == 0) rec = 1;
    if (e.count > detail::kMaxFileBytes / rec)
      throw InputError(path + ": element '" + e.name + "' claims too many records");
    need += e.count * rec;
  }
  if (need > f.remaining())
    throw InputError(path + ": the header declares more data (" + std::to_string(need) + " bytes at least) than the " +
                     std::to_string(f.remaining()) + " bytes that follow it");
  PlyValues values(f, format);
  std::vector<Eigen::Vector3d> verts;
  std::vector<int> edges, edge_group, faces;
  bool have_group = false;
  for (const auto& e : elements) {
    const bool is_vertex = e.name == "vertex", is_edge = e.name == "edge", is_face = e.name == "face";
    if (is_vertex) verts.reserve(static_cast<std::size_t>(e.count));
    for (std::uint64_t r = 0; r < e.count; ++r) {
      double xyz[3] = {NAN, NAN, NAN};
      std::vector<long long> ends;
      long long group = 0;
      std::vector<int> poly;
      for (const auto& p : e.props) {
        if (!p.count_type.empty()) {
          const double n = values.read(p.count_type);
          if (!(n >= 0) || n > kMaxPolygonVertices || n != std::floor(n))
            throw InputError(path + ": element '" + e.name + "' record " + std::to_string(r) + ": bad list length");
          for (int i = 0; i < static_cast<int>(n); ++i) {
            const double v = values.read(p.type);
            if (is_face && (p.name == "vertex_indices" || p.name == "vertex_index")) {
              if (v != std::floor(v) || v < 0 || v >= static_cast<double>(verts.size()))
                throw InputError(path + ": face " + std::to_string(r) + ": vertex index out of range");
              poly.push_back(static_cast<int>(v));
            }
          }
          continue;
        }
        const double v = values.read(p.type);
        if (is_vertex) {
          if (p.name == "x") xyz[0] = v;
          if (p.name == "y") xyz[1] = v;
          if (p.name == "z") xyz[2] = v;
        } else if (is_edge) {
          if (p.name == "vertex1" || p.name == "vertex2") {
            if (v != std::floor(v) || v < 0 || v >= static_cast<double>(verts.size()))
              throw InputError(path + ": edge " + std::to_string(r) + ": vertex index out of range");
            ends.push_back(static_cast<long long>(v));
          }
          if (p.name == "path" || p.name == "component") {
            group = static_cast<long long>(v);
            have_group = true;
          }
        }
      }
      if (is_vertex) {
        for (double c : xyz)
          if (!std::isfinite(c)) throw InputError(path + ": vertex " + std::to_string(r) + ": needs finite x, y and z");
        verts.emplace_back(xyz[0], xyz[1], xyz[2]);
      } else if (is_edge) {
        if (ends.size() != 2) throw InputError(path + ": edge " + std::to_string(r) + " needs vertex1 and vertex2");
        if (ends[0] == ends[1]) continue;
        edges.push_back(static_cast<int>(ends[0]));
        edges.push_back(static_cast<int>(ends[1]));
        edge_group.push_back(static_cast<int>(group));
      } else if (is_face) {
        if (poly.size() < 3) throw InputError(path + ": face " + std::to_string(r) + " needs at least three vertices");
        for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
          faces.push_back(poly[0]);
          faces.push_back(poly[i]);
          faces.push_back(poly[i + 1]);
        }
      }
    }
  }
  if (!edges.empty() && !faces.empty())
    throw InputError(path + ": holds both edges and faces; a chain file holds one simplex dimension");
  Chain ch;
  ch.dimension = 3;
  if (!edges.empty()) {
    if (have_group) {
      std::map<int, std::vector<int>> by;
      for (std::size_t k = 0; k < edge_group.size(); ++k) {
        by[edge_group[k]].push_back(edges[2 * k]);
        by[edge_group[k]].push_back(edges[2 * k + 1]);
      }
      for (const auto& [g, e] : by) add_pieces(ch, "path" + std::to_string(g), 2, e, verts);
    } else {
      add_pieces(ch, "polyline", 2, edges, verts);
    }
  } else if (!faces.empty()) {
    add_pieces(ch, "surface", 3, faces, verts);
  } else {
    std::vector<int> pts(verts.size());
    std::iota(pts.begin(), pts.end(), 0);
    add_pieces(ch, "point", 1, pts, verts);
  }
  if (ch.components.empty()) throw InputError(path + ": no vertices");
  kernel::validate(ch, path);
  return ch;
}

std::string chain_obj_text(const Chain& chain) {
  const Flat f = flatten(chain, "OBJ");
  std::ostringstream s;
  s << std::setprecision(17) << "# hsig chain: one object per component\n";
  for (const auto& v : f.verts) s << "v " << v(0) << " " << v(1) << " " << v(2) << "\n";
  const char* tag = f.order == 1 ? "p" : f.order == 2 ? "l" : "f";
  if (f.order > 3) throw InputError("OBJ holds points, segments and triangles, not simplices of dimension 3");
  for (std::size_t c = 0; c < f.simplices.size(); ++c) {
    s << "o " << component_name(chain.components[c].name) << "\n";
    const auto& sx = f.simplices[c];
    for (std::size_t k = 0; k < sx.size(); k += f.order) {
      s << tag;
      for (int i = 0; i < f.order; ++i) s << " " << sx[k + i] + 1;
      s << "\n";
    }
  }
  return s.str();
}

std::string chain_ply_text(const Chain& chain) {
  const Flat f = flatten(chain, "PLY");
  if (f.order > 3) throw InputError("PLY holds points, segments and triangles, not simplices of dimension 3");
  std::size_t n = 0;
  for (const auto& s : f.simplices) n += s.size() / f.order;
  std::ostringstream s;
  s << std::setprecision(17) << "ply\nformat ascii 1.0\ncomment hsig chain\nelement vertex " << f.verts.size()
    << "\nproperty double x\nproperty double y\nproperty double z\n";
  if (f.order == 2)
    s << "element edge " << n << "\nproperty int vertex1\nproperty int vertex2\nproperty int component\n";
  if (f.order == 3) s << "element face " << n << "\nproperty list uchar int vertex_indices\n";
  s << "end_header\n";
  for (const auto& v : f.verts) s << v(0) << " " << v(1) << " " << v(2) << "\n";
  for (std::size_t c = 0; c < f.simplices.size(); ++c) {
    const auto& sx = f.simplices[c];
    for (std::size_t k = 0; k < sx.size(); k += f.order) {
      if (f.order == 2) s << sx[k] << " " << sx[k + 1] << " " << c << "\n";
      if (f.order == 3) s << "3 " << sx[k] << " " << sx[k + 1] << " " << sx[k + 2] << "\n";
    }
  }
  return s.str();
}

Chain read_chain_any(const std::string& path, int bcc_samples_per_span) {
  if (has_extension(path, ".bcc")) {
    Chain ch;
    ch.dimension = 3;
    ch.components = read_bcc_loops(path, bcc_samples_per_span);
    if (ch.components.empty()) throw InputError(path + ": the file holds no curves");
    return ch;
  }
  if (has_extension(path, ".obj")) return read_chain_obj(path);
  if (has_extension(path, ".ply")) return read_chain_ply(path);
  if (has_extension(path, ".json")) return read_chain_json(path);
  throw InputError(path + ": unknown chain format (expected .json, .obj, .ply or .bcc)");
}

std::string chain_file_text(const Chain& chain, const std::string& path, const std::string& format) {
  if (!format.empty() && format != "json" && format != "obj" && format != "ply")
    throw InputError(path + ": unknown chain format '" + format + "' (expected json, obj or ply)");
  const bool by_name = format.empty();
  if (format == "obj" || (by_name && has_extension(path, ".obj"))) return chain_obj_text(chain);
  if (format == "ply" || (by_name && has_extension(path, ".ply"))) return chain_ply_text(chain);
  if (format == "json" || (by_name && (has_extension(path, ".json") || names_no_format(path))))
    return chain_json_text(chain) + "\n";
  throw InputError(path + ": unknown chain format to write (expected .json, .obj or .ply, or a name without an "
                          "extension for JSON)");
}

void write_chain_any(const std::string& path, const Chain& chain, const std::string& format) {
  write_output(path, chain_file_text(chain, path, format));
}

}  // namespace hsig::io
