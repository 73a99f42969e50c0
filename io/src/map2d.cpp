#include "hsig/io/map2d.hpp"

#include "hsig/io/file_kind.hpp"

#include <png.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

namespace hsig::io {

using kernel::GridMap2D;
using kernel::InputError;

GridMap2D read_movingai_map(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  GridMap2D m;
  m.source = path;
  std::string word;
  int width = -1, height = -1, line = 0;
  std::string text;
  while (in >> word) {
    if (word == "type") {
      in >> text;
    } else if (word == "height") {
      in >> height;
    } else if (word == "width") {
      in >> width;
    } else if (word == "map") {
      break;
    } else {
      throw InputError(path + ": unexpected header word '" + word + "'");
    }
  }
  if (width <= 0 || height <= 0) throw InputError(path + ": missing or bad width/height header");
  m.grid.width = width;
  m.grid.height = height;
  m.grid.occupied.assign(static_cast<std::size_t>(width) * height, 0);
  std::getline(in, text);
  line = 4;
  for (int y = 0; y < height; ++y) {
    ++line;
    if (!std::getline(in, text)) throw InputError(path + ": line " + std::to_string(line) + ": the map ends early");
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (static_cast<int>(text.size()) < width)
      throw InputError(path + ": line " + std::to_string(line) + ": row has " + std::to_string(text.size()) +
                       " cells, expected " + std::to_string(width));
    for (int x = 0; x < width; ++x) {
      const char c = text[x];
      // '.', 'G', 'S' passable; '@', 'O', 'T', 'W' not (MovingAI; water and trees block 8-connected agents).
      if (c == '.' || c == 'G' || c == 'S')
        continue;
      else if (c == '@' || c == 'O' || c == 'T' || c == 'W')
        m.grid.occupied[static_cast<std::size_t>(y) * width + x] = 1;
      else
        throw InputError(path + ": line " + std::to_string(line) + ", column " + std::to_string(x + 1) +
                         ": unknown terrain '" + std::string(1, c) + "'");
    }
  }
  return m;
}

namespace {

GreyImage read_pgm_image(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::string magic;
  in >> magic;
  if (magic != "P5" && magic != "P2") throw InputError(path + ": not a PGM file (magic '" + magic + "')");
  auto next_int = [&]() {
    int v;
    while (true) {
      in >> std::ws;
      if (in.peek() == '#') {
        std::string skip;
        std::getline(in, skip);
        continue;
      }
      if (!(in >> v)) throw InputError(path + ": bad PGM header");
      return v;
    }
  };
  GreyImage img;
  img.width = next_int();
  img.height = next_int();
  const int maxval = next_int();
  if (img.width <= 0 || img.height <= 0 || maxval <= 0 || maxval > 65535) throw InputError(path + ": bad PGM header");
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  if (magic == "P5") {
    in.get();  // the single whitespace after maxval
    const int bytes = maxval > 255 ? 2 : 1;
    std::vector<unsigned char> raw(img.pixels.size() * bytes);
    if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size())))
      throw InputError(path + ": pixel data ends early");
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
      const int v = bytes == 2 ? (raw[2 * i] << 8 | raw[2 * i + 1]) : raw[i];
      img.pixels[i] = static_cast<std::uint8_t>(std::lround(255.0 * v / maxval));
    }
  } else {
    for (auto& p : img.pixels) p = static_cast<std::uint8_t>(std::lround(255.0 * next_int() / maxval));
  }
  return img;
}

GreyImage read_png_image(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str()))
    throw InputError(path + ": cannot read PNG: " + image.message);
  image.format = PNG_FORMAT_GA;
  std::vector<std::uint8_t> buf(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, buf.data(), 0, nullptr)) {
    png_image_free(&image);
    throw InputError(path + ": cannot decode PNG: " + image.message);
  }
  GreyImage img;
  img.width = static_cast<int>(image.width);
  img.height = static_cast<int>(image.height);
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height);
  img.alpha.resize(img.pixels.size());
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    img.pixels[i] = buf[2 * i];
    img.alpha[i] = buf[2 * i + 1];
  }
  return img;
}

GridMap2D from_image(const GreyImage& img, const std::string& path) {
  GridMap2D m;
  m.source = path;
  m.grid.width = img.width;
  m.grid.height = img.height;
  m.grid.occupied.resize(img.pixels.size());
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    const int a = img.alpha.empty() ? 255 : img.alpha[i];
    const int v = (img.pixels[i] * a + 255 * (255 - a)) / 255;  // transparent counts as white
    m.grid.occupied[i] = v < 128;
  }
  return m;
}

}  // namespace

GreyImage read_grey_image(const std::string& path) {
  if (has_extension(path, ".png")) return read_png_image(path);
  return read_pgm_image(path);
}

GridMap2D read_pgm(const std::string& path) { return from_image(read_pgm_image(path), path); }
GridMap2D read_png(const std::string& path) { return from_image(read_png_image(path), path); }

GridMap2D read_ros_yaml(const std::string& path) {
  YAML::Node y;
  try {
    y = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": " + e.what());
  }
  auto need = [&](const char* key) {
    if (!y[key]) throw InputError(path + ": missing key '" + std::string(key) + "'");
    return y[key];
  };
  try {
    const std::string image = need("image").as<std::string>();
    const double resolution = need("resolution").as<double>();
    const auto origin = need("origin");
    if (!origin.IsSequence() || origin.size() < 2) throw InputError(path + ": 'origin' must be [x, y, yaw]");
    const double occ = y["occupied_thresh"] ? y["occupied_thresh"].as<double>() : 0.65;
    const double fre = y["free_thresh"] ? y["free_thresh"].as<double>() : 0.196;
    const bool negate = y["negate"] ? y["negate"].as<int>() != 0 : false;
    const std::string mode = y["mode"] ? y["mode"].as<std::string>() : "trinary";
    if (!(resolution > 0)) throw InputError(path + ": 'resolution' must be positive");
    if (mode != "trinary" && mode != "scale" && mode != "raw")
      throw InputError(path + ": unknown mode '" + mode + "'");
    const std::filesystem::path img_path = std::filesystem::path(path).parent_path() / image;
    const GreyImage img = read_grey_image(img_path.string());
    GridMap2D m;
    m.source = path;
    m.resolution = resolution;
    m.origin_x = origin[0].as<double>();
    m.origin_y = origin[1].as<double>();
    m.world_coordinates = true;
    m.grid.width = img.width;
    m.grid.height = img.height;
    m.grid.occupied.resize(img.pixels.size());
    for (std::size_t i = 0; i < img.pixels.size(); ++i) {
      if (mode == "raw") {
        m.grid.occupied[i] = img.pixels[i] >= 100 ? 1 : 0;  // raw values are occupancy percentages
        continue;
      }
      // map_server: p = (255 - v) / 255 (v / 255 with negate); occupied above occupied_thresh.  Unknown
      // (between the thresholds) is treated as an obstacle: planning never enters unmapped space.
      const double v = img.pixels[i];
      const double p = negate ? v / 255.0 : (255.0 - v) / 255.0;
      m.grid.occupied[i] = (p > occ || p >= fre) ? 1 : 0;
    }
    return m;
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": " + e.what());
  }
}

GridMap2D read_map_any(const std::string& path) {
  if (has_extension(path, ".map")) return read_movingai_map(path);
  if (has_extension(path, ".pgm")) return read_pgm(path);
  if (has_extension(path, ".png")) return read_png(path);
  if (has_extension(path, ".yaml") || has_extension(path, ".yml")) return read_ros_yaml(path);
  throw InputError(path + ": unknown map format (expected .map, .pgm, .png, .yaml)");
}

}  // namespace hsig::io
