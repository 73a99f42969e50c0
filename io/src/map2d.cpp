#include "hsig/io/map2d.hpp"

#include <png.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "hsig/io/detail/input_file.hpp"
#include "hsig/io/file_kind.hpp"

namespace hsig::io {

using kernel::GridMap2D;
using kernel::InputError;

using detail::words;

namespace {

// Largest side of a 2-D map any reader accepts (the cell count is bounded by kernel::kMaxGridCells as well).
constexpr long long kMaxMapSide = 1 << 20;

long long parse_header_int(const std::string& tok, const std::string& where, long long lo, long long hi) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(tok.c_str(), &end, 10);
  if (tok.empty() || end != tok.c_str() + tok.size() || errno == ERANGE || v < lo || v > hi)
    throw InputError(where + "'" + tok + "' is not an integer in " + std::to_string(lo) + " .. " + std::to_string(hi));
  return v;
}

}  // namespace

GridMap2D read_movingai_map(const std::string& path) {
  detail::InputFile f(path, false);
  GridMap2D m;
  m.source = path;
  long long width = -1, height = -1;
  std::string line;
  // Header: "type T", "height H", "width W" in any order, then "map".
  while (true) {
    if (!f.next_line(line)) throw InputError(path + ": the header ends before the 'map' line");
    const auto w = words(line);
    if (w.empty()) continue;
    if (w[0] == "map" && w.size() == 1) break;
    if (w.size() != 2)
      throw InputError(f.where() + "expected 'type', 'height', 'width' or 'map', got '" + line.substr(0, 40) + "'");
    if (w[0] == "type") continue;
    if (w[0] == "height")
      height = parse_header_int(w[1], f.where(), 1, kMaxMapSide);
    else if (w[0] == "width")
      width = parse_header_int(w[1], f.where(), 1, kMaxMapSide);
    else
      throw InputError(f.where() + "unexpected header word '" + w[0].substr(0, 40) + "'");
  }
  if (width <= 0 || height <= 0) throw InputError(path + ": missing width or height header");
  const std::size_t cells = kernel::checked_cell_count({width, height}, path);
  // Every row takes at least `width` bytes: a header that claims more than the file holds is refused before the
  // grid is allocated.
  if (f.regular() && static_cast<std::uint64_t>(cells) > f.remaining())
    throw InputError(path + ": the header claims " + std::to_string(width) + " x " + std::to_string(height) +
                     " cells but only " + std::to_string(f.remaining()) + " bytes follow it");
  m.grid.width = static_cast<int>(width);
  m.grid.height = static_cast<int>(height);
  m.grid.occupied.assign(cells, 0);
  for (int y = 0; y < m.grid.height; ++y) {
    if (!f.next_line(line))
      throw InputError(path + ": the map ends after " + std::to_string(y) + " of " + std::to_string(height) + " rows");
    if (static_cast<long long>(line.size()) != width)
      throw InputError(f.where() + "row has " + std::to_string(line.size()) + " cells, expected " +
                       std::to_string(width));
    for (int x = 0; x < m.grid.width; ++x) {
      const char c = line[x];
      // '.', 'G', 'S' passable; '@', 'O', 'T', 'W' not (MovingAI; water and trees block 8-connected agents).
      if (c == '.' || c == 'G' || c == 'S')
        continue;
      else if (c == '@' || c == 'O' || c == 'T' || c == 'W')
        m.grid.occupied[static_cast<std::size_t>(y) * m.grid.width + x] = 1;
      else
        throw InputError(f.where() + "column " + std::to_string(x + 1) + ": unknown terrain character (byte " +
                         std::to_string(static_cast<unsigned char>(c)) + ")");
    }
  }
  while (f.next_line(line))
    if (!words(line).empty()) throw InputError(f.where() + "text after the last map row");
  return m;
}

namespace {

// PGM header tokens: whitespace-separated, '#' comments to the end of the line; bounded in length.
std::string pgm_token(detail::InputFile& f) {
  auto& in = f.stream();
  std::string tok;
  while (true) {
    const int c = in.get();
    if (c == EOF) throw InputError(f.path() + ": the PGM header ends early");
    if (c == '#') {
      int d;
      std::size_t skipped = 0;
      while ((d = in.get()) != EOF && d != '\n')
        if (++skipped > detail::kMaxLineBytes) throw InputError(f.path() + ": a PGM comment longer than 1 MiB");
      continue;
    }
    if (std::isspace(c)) continue;
    tok += static_cast<char>(c);
    break;
  }
  while (true) {
    const int c = in.peek();
    if (c == EOF || std::isspace(c) || c == '#') break;
    tok += static_cast<char>(in.get());
    if (tok.size() > 20) throw InputError(f.path() + ": not a PGM file (a header token longer than 20 bytes)");
  }
  return tok;
}

GreyImage read_pgm_image(const std::string& path) {
  detail::InputFile f(path, true);
  const std::string magic = pgm_token(f);
  if (magic != "P5" && magic != "P2") throw InputError(path + ": not a PGM file (no P5 or P2 signature)");
  GreyImage img;
  const long long w = parse_header_int(pgm_token(f), path + ": width: ", 1, kMaxMapSide);
  const long long h = parse_header_int(pgm_token(f), path + ": height: ", 1, kMaxMapSide);
  const long long maxval = parse_header_int(pgm_token(f), path + ": maxval: ", 1, 65535);
  const std::size_t n = kernel::checked_cell_count({w, h}, path);
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  if (magic == "P5") {
    f.stream().get();  // the single whitespace after maxval
    const int bytes = maxval > 255 ? 2 : 1;
    const std::uint64_t need = static_cast<std::uint64_t>(n) * bytes;
    if (f.regular() && need > f.remaining())
      throw InputError(path + ": the header claims " + std::to_string(w) + " x " + std::to_string(h) + " pixels (" +
                       std::to_string(need) + " bytes) but only " + std::to_string(f.remaining()) + " bytes follow it");
    // Read and convert in chunks, straight into the pixels: from a stream (a FIFO, a device) the image grows only
    // with the data that really arrives, and no copy of the raw bytes is held beside it.
    if (f.regular()) img.pixels.reserve(n);
    std::vector<char> chunk(std::size_t{1} << 16);
    while (img.pixels.size() < n) {
      const std::size_t want =
          std::min<std::size_t>(chunk.size() / static_cast<std::size_t>(bytes), n - img.pixels.size()) *
          static_cast<std::size_t>(bytes);
      std::size_t got = 0;
      while (got < want) {
        f.stream().read(chunk.data() + got, static_cast<std::streamsize>(want - got));
        const auto g = static_cast<std::size_t>(f.stream().gcount());
        if (g == 0) break;
        got += g;
      }
      if (got < want)
        throw InputError(path + ": pixel data ends after " +
                         std::to_string(img.pixels.size() * static_cast<std::size_t>(bytes) + got) + " of " +
                         std::to_string(need) + " bytes");
      const auto* u = reinterpret_cast<const unsigned char*>(chunk.data());
      for (std::size_t j = 0; j < want / static_cast<std::size_t>(bytes); ++j) {
        const int v = bytes == 2 ? (u[2 * j] << 8 | u[2 * j + 1]) : u[j];
        if (v > maxval) throw InputError(path + ": pixel " + std::to_string(img.pixels.size()) + " exceeds maxval");
        img.pixels.push_back(static_cast<std::uint8_t>(std::lround(255.0 * v / maxval)));
      }
    }
  } else {
    if (f.regular() && static_cast<std::uint64_t>(n) * 2 > f.remaining() + 1)
      throw InputError(path + ": the header claims " + std::to_string(w) + " x " + std::to_string(h) +
                       " pixels but the file is too short for them");
    img.pixels.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const long long v = parse_header_int(pgm_token(f), path + ": pixel " + std::to_string(i) + ": ", 0, maxval);
      img.pixels.push_back(static_cast<std::uint8_t>(std::lround(255.0 * v / maxval)));
    }
  }
  return img;
}

// Walks the chunk structure (signature, then length, type, data and CRC per chunk up to IEND) and refuses a chunk
// whose declared length does not fit in the bytes that follow: libpng would allocate from the declared length (a
// 188-byte file with a tEXt chunk claiming 1.9 GB held the reader for seconds and 1.9 GB, found by fuzzing).
void check_png_chunks(const std::string& data, const std::string& path) {
  std::size_t at = 8;  // the signature, which libpng checks
  while (at + 8 <= data.size()) {
    const auto byte = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(data[i])); };
    const std::uint32_t length = byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
    const std::string type = data.substr(at + 4, 4);
    if (length > 0x7FFFFFFFu || length + std::uint64_t{12} > data.size() - at)
      throw InputError(path + ": PNG chunk '" + type + "' at byte " + std::to_string(at) + " declares " +
                       std::to_string(length) + " bytes, but the file has " + std::to_string(data.size() - at - 8) +
                       " after its header");
    if (type == "IEND") return;
    at += 12 + static_cast<std::size_t>(length);
  }
}

// libpng's simplified API names its own function first ("png_image_begin_read_from_memory: ..."): the reason alone.
std::string png_reason(std::string m) {
  if (m.rfind("png_", 0) == 0)
    if (const auto colon = m.find(": "); colon != std::string::npos) m = m.substr(colon + 2);
  return m.empty() ? "libpng gave no reason" : m;
}

GreyImage read_png_image(const std::string& path) {
  detail::InputFile f(path, true);
  const std::string data = f.read_all(std::size_t{1} << 30);
  check_png_chunks(data, path);
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, data.data(), data.size()))
    throw InputError(path + ": not a readable PNG (" + png_reason(image.message) + ")");
  const long long w = image.width, h = image.height;
  if (w > kMaxMapSide || h > kMaxMapSide) {
    png_image_free(&image);
    throw kernel::LimitExceeded(path + ": " + std::to_string(w) + " x " + std::to_string(h) + " pixels; sides up to " +
                                std::to_string(kMaxMapSide) + " are read");
  }
  const std::size_t n = kernel::checked_cell_count({w, h}, path);
  // Deflate cannot expand data more than 1032:1: a small file that claims a huge image is refused before its
  // pixels are allocated.
  if (static_cast<std::uint64_t>(n) > 1032ull * data.size() + 4096) {
    png_image_free(&image);
    throw InputError(path + ": claims " + std::to_string(w) + " x " + std::to_string(h) + " pixels, more than its " +
                     std::to_string(data.size()) + " bytes can hold");
  }
  // Grey levels alone when the file has no alpha channel (a byte a pixel); grey and alpha interleaved otherwise,
  // then split in place.
  const bool alpha = (image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  image.format = alpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY;
  GreyImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.pixels.resize(alpha ? 2 * n : n);
  if (!png_image_finish_read(&image, nullptr, img.pixels.data(), 0, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    throw InputError(path + ": cannot decode the PNG (" + png_reason(why) + ")");
  }
  if (alpha) {
    img.alpha.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      img.alpha[i] = img.pixels[2 * i + 1];
      img.pixels[i] = img.pixels[2 * i];  // i <= 2i: reads stay ahead of writes
    }
    img.pixels.resize(n);
    img.pixels.shrink_to_fit();
  }
  return img;
}

// The image's own pixel buffer becomes the occupancy, so that reading a map holds one byte a cell.
GridMap2D from_image(GreyImage&& img, const std::string& path) {
  GridMap2D m;
  m.source = path;
  m.grid.width = img.width;
  m.grid.height = img.height;
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    const int a = img.alpha.empty() ? 255 : img.alpha[i];
    const int v = (img.pixels[i] * a + 255 * (255 - a)) / 255;  // transparent counts as white
    img.pixels[i] = v < 128;
  }
  m.grid.occupied = std::move(img.pixels);
  return m;
}

// The deepest nesting of YAML flow collections ([ ] and { }) outside quoted strings: yaml-cpp parses them
// recursively, so a file nested thousands deep would overflow the stack.
std::size_t yaml_flow_depth(const std::string& text) {
  std::size_t depth = 0, deepest = 0;
  char quote = 0;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
    if ((c == ']' || c == '}') && depth) --depth;
  }
  return deepest;
}

double yaml_number(const YAML::Node& n, const std::string& path, const char* key) {
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(path + ": '" + key + "' is not a number");
  }
  if (!std::isfinite(v)) throw InputError(path + ": '" + key + "' is not a finite number");
  return v;
}

}  // namespace

GreyImage read_grey_image(const std::string& path) {
  if (has_extension(path, ".png")) return read_png_image(path);
  if (has_extension(path, ".pgm")) return read_pgm_image(path);
  throw InputError(path + ": unknown image format (expected .pgm or .png)");
}

GridMap2D read_pgm(const std::string& path) { return from_image(read_pgm_image(path), path); }
GridMap2D read_png(const std::string& path) { return from_image(read_png_image(path), path); }

GridMap2D read_ros_yaml(const std::string& path) {
  detail::InputFile f(path, false);
  const std::string text = f.read_all(std::size_t{1} << 20);
  if (yaml_flow_depth(text) > 16) throw InputError(path + ": YAML nested deeper than 16 levels (not a map file)");
  YAML::Node y;
  try {
    y = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": invalid YAML at line " + std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1));
  }
  if (!y.IsMap()) throw InputError(path + ": expected a YAML map of keys (image, resolution, origin, ...)");
  auto need = [&](const char* key) {
    if (!y[key]) throw InputError(path + ": missing key '" + std::string(key) + "'");
    return y[key];
  };
  std::string image, mode = "trinary";
  try {
    image = need("image").as<std::string>();
    if (y["mode"]) mode = y["mode"].as<std::string>();
  } catch (const YAML::Exception&) {
    throw InputError(path + ": 'image' and 'mode' must be strings");
  }
  const double resolution = yaml_number(need("resolution"), path, "resolution");
  const auto origin = need("origin");
  if (!origin.IsSequence() || origin.size() != 3) throw InputError(path + ": 'origin' must be [x, y, yaw]");
  const double occ = y["occupied_thresh"] ? yaml_number(y["occupied_thresh"], path, "occupied_thresh") : 0.65;
  const double fre = y["free_thresh"] ? yaml_number(y["free_thresh"], path, "free_thresh") : 0.196;
  double negate_value = 0;
  if (y["negate"]) negate_value = yaml_number(y["negate"], path, "negate");
  if (negate_value != 0 && negate_value != 1) throw InputError(path + ": 'negate' must be 0 or 1");
  const bool negate = negate_value == 1;
  if (!(resolution > 0)) throw InputError(path + ": 'resolution' must be positive");
  if (!(fre >= 0 && occ <= 1 && fre <= occ))
    throw InputError(path + ": the thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  if (mode != "trinary" && mode != "scale" && mode != "raw")
    throw InputError(path + ": unknown mode '" + mode.substr(0, 40) + "' (trinary, scale or raw)");
  // A path holding a NUL would be cut there by every file API (and name another file): refused whole.
  if (image.find('\0') != std::string::npos)
    throw InputError(path + ": 'image' holds a NUL character, so it names no file");
  if (image.empty()) throw InputError(path + ": 'image' is empty");
  std::filesystem::path img_path(image);
  if (img_path.is_relative()) img_path = std::filesystem::path(path).parent_path() / img_path;
  const GreyImage img = read_grey_image(img_path.string());
  GridMap2D m;
  m.source = path;
  m.resolution = resolution;
  m.origin_x = yaml_number(origin[0], path, "origin[0]");
  m.origin_y = yaml_number(origin[1], path, "origin[1]");
  m.yaw = yaml_number(origin[2], path, "origin[2]");
  m.world_coordinates = true;
  m.grid.width = img.width;
  m.grid.height = img.height;
  m.grid.occupied.resize(img.pixels.size());
  m.unknown.assign(img.pixels.size(), 0);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    // map_server: a fully transparent pixel is unknown; raw mode reads the grey value as the occupancy percentage
    // (above 100: unknown; occupied from occupied_thresh x 100); otherwise p = (255 - v) / 255 (v / 255 with negate),
    // occupied above occupied_thresh, free below free_thresh, unknown between (in scale mode the values between are
    // scaled probabilities: here they block as unknown cells do).
    bool occupied = false, unknown = false;
    if (mode != "raw" && !img.alpha.empty() && img.alpha[i] == 0) {
      unknown = true;
    } else if (mode == "raw") {
      unknown = img.pixels[i] > 100;
      occupied = !unknown && img.pixels[i] >= occ * 100;
    } else {
      const double v = img.pixels[i];
      const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
      occupied = p > occ;
      unknown = !occupied && p >= fre;
    }
    m.unknown[i] = unknown;
    // Unknown space is treated as an obstacle: planning never enters unmapped space.
    m.grid.occupied[i] = occupied || unknown;
  }
  return m;
}

GridMap2D read_map_any(const std::string& path) {
  if (has_extension(path, ".map")) return read_movingai_map(path);
  if (has_extension(path, ".pgm")) return read_pgm(path);
  if (has_extension(path, ".png")) return read_png(path);
  if (has_extension(path, ".yaml") || has_extension(path, ".yml")) return read_ros_yaml(path);
  throw InputError(path + ": unknown map format (expected .map, .pgm, .png, .yaml)");
}

}  // namespace hsig::io
