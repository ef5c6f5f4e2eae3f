#include "gaplan/io/map_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <stb_image.h>
#include <stb_image_write.h>
#include <yaml-cpp/yaml.h>

#include "read_regular_file.hpp"

// In Debian's libstb but declared only in stb_image_write.h's implementation part.
extern "C" unsigned char* stbi_write_png_to_mem(const unsigned char* pixels, int stride_bytes,
                                                int x, int y, int n, int* out_len);

namespace gaplan {
namespace {

// Thrown inside the reader, caught by loadRosMap: "FILE: KEY: MESSAGE".
struct MapBad {
  std::string file;
  std::string key;
  std::string message;
};
[[noreturn]] void bad(const std::string& file, const std::string& key, const std::string& msg) {
  throw MapBad{file, key, msg};
}

// ---------------------------------------------------------------- YAML

double yamlNumber(const YAML::Node& doc, const std::string& file, const std::string& key) {
  const YAML::Node n = doc[key];
  if (!n) bad(file, key, "missing");
  if (!n.IsScalar()) bad(file, key, "must be a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    bad(file, key, fmt::format("must be a number, not \"{}\"", n.Scalar()));
  }
  if (!std::isfinite(v)) bad(file, key, "must be finite");
  return v;
}

RosMapHeader readHeader(const std::string& yaml_path) {
  std::string text;
  if (auto e = io_detail::readRegularFile(yaml_path, MapLimits::kMaxYamlBytes, text); !e.empty())
    throw MapBad{e, "", ""};
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    bad(yaml_path, "/",
        fmt::format("not valid YAML: line {}, column {}: {}", e.mark.line + 1, e.mark.column + 1,
                    e.msg));
  }
  if (!doc.IsMap())
    bad(yaml_path, "/", "must be a YAML mapping with image, resolution, origin, ...");
  RosMapHeader h;
  // Keys map_server does not read are ignored, as it ignores them (map_saver and
  // other tools add their own); a misspelt required key is reported missing.
  const YAML::Node image = doc["image"];
  if (!image) bad(yaml_path, "image", "missing");
  if (!image.IsScalar() || image.Scalar().empty()) bad(yaml_path, "image", "must be a file name");
  h.image = image.Scalar();
  const std::filesystem::path ip(h.image);
  h.image_path = ip.is_absolute() ? ip.string()
                                  : (std::filesystem::path(yaml_path).parent_path() / ip).string();

  h.resolution = yamlNumber(doc, yaml_path, "resolution");
  if (!(h.resolution > 0))
    bad(yaml_path, "resolution", fmt::format("must be > 0 (got {})", h.resolution));
  const YAML::Node origin = doc["origin"];
  if (!origin) bad(yaml_path, "origin", "missing");
  if (!origin.IsSequence() || origin.size() != 3) bad(yaml_path, "origin", "must be [x, y, yaw]");
  double o[3];
  for (int k = 0; k < 3; ++k) {
    try {
      o[k] = origin[k].as<double>();
    } catch (const YAML::Exception&) {
      bad(yaml_path, fmt::format("origin/{}", k), "must be a number");
    }
    if (!std::isfinite(o[k])) bad(yaml_path, fmt::format("origin/{}", k), "must be finite");
  }
  if (o[2] != 0.0)
    bad(yaml_path, "origin/2",
        fmt::format("yaw must be 0 (got {}): gaplan does not rotate maps", o[2]));
  h.origin = {o[0], o[1]};

  const YAML::Node negate = doc["negate"];
  if (!negate) bad(yaml_path, "negate", "missing");
  // map_server reads an int (0 or 1); Nav2 also takes true/false.
  const std::string nv = negate.IsScalar() ? negate.Scalar() : "";
  if (nv == "0" || nv == "false")
    h.negate = false;
  else if (nv == "1" || nv == "true")
    h.negate = true;
  else
    bad(yaml_path, "negate", "must be 0 or 1 (or false, true)");

  h.occupied_thresh = yamlNumber(doc, yaml_path, "occupied_thresh");
  h.free_thresh = yamlNumber(doc, yaml_path, "free_thresh");
  if (h.occupied_thresh < 0 || h.occupied_thresh > 1)
    bad(yaml_path, "occupied_thresh", fmt::format("must be in [0, 1] (got {})", h.occupied_thresh));
  if (h.free_thresh < 0 || h.free_thresh > 1)
    bad(yaml_path, "free_thresh", fmt::format("must be in [0, 1] (got {})", h.free_thresh));
  if (h.free_thresh > h.occupied_thresh)
    bad(yaml_path, "free_thresh",
        fmt::format("must be <= occupied_thresh ({} > {})", h.free_thresh, h.occupied_thresh));

  if (const YAML::Node mode = doc["mode"]) {
    const std::string m = mode.IsScalar() ? mode.Scalar() : "";
    if (m == "trinary")
      h.mode = MapMode::kTrinary;
    else if (m == "scale")
      h.mode = MapMode::kScale;
    else if (m == "raw")
      h.mode = MapMode::kRaw;
    else
      bad(yaml_path, "mode", "must be trinary, scale or raw");
  }
  return h;
}

// ---------------------------------------------------------------- images

// Pixels as decoded: 8 bits per channel, row 0 at the top.
struct Pixels {
  int width = 0, height = 0, channels = 0;
  std::vector<std::uint8_t> data;
};

void checkSize(const std::string& file, std::int64_t w, std::int64_t h) {
  if (w <= 0 || h <= 0) bad(file, "header", fmt::format("has no pixels ({} x {})", w, h));
  if (w > MapLimits::kMaxCells || h > MapLimits::kMaxCells || w * h > MapLimits::kMaxCells)
    bad(file, "header",
        fmt::format("{} x {} pixels is more than the limit of {} cells", w, h,
                    MapLimits::kMaxCells));
}

// A PGM header: magic, width, height, maxval, with comments; `pos` ends after the
// single white-space byte that precedes the pixels.
struct PgmHeader {
  bool ascii = false;
  std::int64_t width = 0, height = 0, maxval = 0;
  std::size_t pos = 0;
};

PgmHeader readPgmHeader(const std::string& file, const std::string& t) {
  PgmHeader h;
  h.ascii = t[1] == '2';
  std::size_t p = 2;
  std::int64_t* fields[3] = {&h.width, &h.height, &h.maxval};
  for (auto* f : fields) {
    for (;;) {
      while (p < t.size() && std::isspace(static_cast<unsigned char>(t[p]))) ++p;
      if (p < t.size() && t[p] == '#') {
        while (p < t.size() && t[p] != '\n') ++p;
        continue;
      }
      break;
    }
    if (p >= t.size() || !std::isdigit(static_cast<unsigned char>(t[p])))
      bad(file, "header", "bad PGM header: expected width, height and maxval");
    std::int64_t v = 0;
    while (p < t.size() && std::isdigit(static_cast<unsigned char>(t[p]))) {
      v = v * 10 + (t[p++] - '0');
      if (v > (std::int64_t{1} << 40)) bad(file, "header", "bad PGM header: a number is too large");
    }
    *f = v;
  }
  if (p >= t.size() || !std::isspace(static_cast<unsigned char>(t[p])))
    bad(file, "header", "bad PGM header: no white space after maxval");
  h.pos = p + 1;
  if (h.maxval < 1 || h.maxval > 65535)
    bad(file, "header", fmt::format("maxval must be in [1, 65535] (got {})", h.maxval));
  checkSize(file, h.width, h.height);
  return h;
}

// PGM is read here: stb reads no P2 (ASCII) and leaves maxvals below 255 unscaled.
// Values are scaled to 0..255 (rounded) as SDL_image, map_server's loader, scales
// them; 16-bit samples are big-endian, as the format says.
Pixels readPgm(const std::string& file, const std::string& t) {
  const PgmHeader h = readPgmHeader(file, t);
  Pixels px{static_cast<int>(h.width), static_cast<int>(h.height), 1, {}};
  const std::size_t n = static_cast<std::size_t>(h.width * h.height);
  px.data.resize(n);
  const auto scale = [&](std::int64_t v) {
    return static_cast<std::uint8_t>(h.maxval == 255 ? v : (v * 255 + h.maxval / 2) / h.maxval);
  };
  if (h.ascii) {
    std::size_t p = h.pos;
    for (std::size_t i = 0; i < n; ++i) {
      while (p < t.size() && (std::isspace(static_cast<unsigned char>(t[p])) || t[p] == '#')) {
        if (t[p] == '#')
          while (p < t.size() && t[p] != '\n') ++p;
        else
          ++p;
      }
      if (p >= t.size())
        bad(file, "pixels", fmt::format("has {} of the {} pixel values its header gives", i, n));
      std::int64_t v = 0;
      if (!std::isdigit(static_cast<unsigned char>(t[p])))
        bad(file, "pixels", "a pixel value is not a number");
      while (p < t.size() && std::isdigit(static_cast<unsigned char>(t[p]))) {
        v = v * 10 + (t[p++] - '0');
        if (v > h.maxval)
          bad(file, "pixels", fmt::format("a pixel value is above maxval {}", h.maxval));
      }
      px.data[i] = scale(v);
    }
    return px;
  }
  const std::size_t bytes = h.maxval > 255 ? 2 : 1;
  if (t.size() - h.pos < n * bytes)
    bad(file, "pixels",
        fmt::format("has {} bytes of pixels, the header gives {}", t.size() - h.pos, n * bytes));
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t v = static_cast<unsigned char>(t[h.pos + i * bytes]);
    if (bytes == 2) v = v * 256 + static_cast<unsigned char>(t[h.pos + i * 2 + 1]);
    if (v > h.maxval)
      bad(file, "pixels", fmt::format("a pixel value is above maxval {}", h.maxval));
    px.data[i] = scale(v);
  }
  return px;
}

Pixels readImage(const std::string& file, const std::string& yaml_path) {
  std::string t;
  if (auto e = io_detail::readRegularFile(file, MapLimits::kMaxImageBytes, t); !e.empty())
    bad(yaml_path, "image", e);
  if (t.size() >= 2 && t[0] == 'P' && (t[1] == '2' || t[1] == '5')) return readPgm(file, t);
  const auto* bytes = reinterpret_cast<const stbi_uc*>(t.data());
  const int len = t.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())
                      ? std::numeric_limits<int>::max()
                      : static_cast<int>(t.size());
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (t.size() < 8 || std::memcmp(t.data(), kPng, 8) != 0)
    bad(file, "header", "not a PGM (P2, P5) or PNG image");
  int w = 0, h = 0, c = 0;
  // The size from the header first: a hostile one is refused before any pixel is decoded.
  if (!stbi_info_from_memory(bytes, len, &w, &h, &c))
    bad(file, "header", fmt::format("bad PNG header ({})", stbi_failure_reason()));
  checkSize(file, w, h);
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load_from_memory(bytes, len, &w, &h, &c, 0),
                                                 stbi_image_free);
  if (!data) bad(file, "pixels", fmt::format("cannot decode the PNG ({})", stbi_failure_reason()));
  Pixels px{w, h, c, {}};
  px.data.assign(data.get(), data.get() + static_cast<std::size_t>(w) * h * c);
  return px;
}

}  // namespace

LoadedMap loadRosMap(const std::string& yaml_path, bool keep_states) {
  LoadedMap out;
  try {
    out.header = readHeader(yaml_path);
    const RosMapHeader& h = out.header;
    const Pixels px = readImage(h.image_path, yaml_path);
    if (!std::isfinite(h.resolution * px.width) || !std::isfinite(h.resolution * px.height))
      bad(yaml_path, "resolution", "makes the map's size infinite");
    OccupancyGrid g;
    g.origin = h.origin;
    g.resolution = h.resolution;
    g.width = px.width;
    g.height = px.height;
    g.occupied.assign(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height), 1);
    if (keep_states) out.states.assign(g.occupied.size(), 2);
    const bool has_alpha = px.channels == 2 || px.channels == 4;
    // map_server averages the alpha channel in too in trinary mode (avg_channels).
    const int avg_channels =
        (h.mode == MapMode::kTrinary || !has_alpha) ? px.channels : px.channels - 1;
    for (int j = 0; j < px.height; ++j) {
      const std::uint8_t* row =
          px.data.data() + static_cast<std::size_t>(j) * px.width * px.channels;
      const int y = px.height - 1 - j;  // image row 0 is the top
      for (int i = 0; i < px.width; ++i) {
        const std::uint8_t* p = row + static_cast<std::size_t>(i) * px.channels;
        int sum = 0;
        for (int k = 0; k < avg_channels; ++k) sum += p[k];
        double c = static_cast<double>(sum) / avg_channels;
        if (h.negate) c = 255.0 - c;
        bool is_free = false, is_occupied = false;
        if (h.mode == MapMode::kRaw) {
          is_free = c < 100.0 * h.free_thresh;
          is_occupied = !is_free && c <= 100.0;
        } else {
          const double occ = (255.0 - c) / 255.0;
          is_occupied = occ > h.occupied_thresh;
          // Between the thresholds: unknown in trinary mode (and for a transparent
          // pixel in scale mode), a graded cost in scale mode; not free either way.
          is_free = !is_occupied && occ < h.free_thresh;
        }
        if (is_free)
          ++out.free;
        else if (is_occupied)
          ++out.occupied;
        else
          ++out.unknown;
        const std::size_t cell = static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) +
                                 static_cast<std::size_t>(i);
        g.occupied[cell] = is_free ? 0 : 1;
        if (keep_states) out.states[cell] = is_free ? 0 : is_occupied ? 1 : 2;
      }
    }
    out.grid = std::move(g);
  } catch (const MapBad& b) {
    out.error = b.key.empty() ? b.file : fmt::format("{}: {}: {}", b.file, b.key, b.message);
  } catch (const std::bad_alloc&) {
    out.error = fmt::format("{}: out of memory", yaml_path);
  }
  return out;
}

std::string mapPicturePng(const LoadedMap& map, int scale) {
  if (!map.grid || map.grid->empty()) return {};
  const OccupancyGrid& g = *map.grid;
  const std::size_t k = static_cast<std::size_t>(std::max(scale, 1));
  const std::size_t w = static_cast<std::size_t>(g.width) * k,
                    h = static_cast<std::size_t>(g.height) * k;
  std::vector<std::uint8_t> px(w * h);
  for (std::size_t j = 0; j < h; ++j) {
    const int y = g.height - 1 - static_cast<int>(j / k);
    for (std::size_t i = 0; i < w; ++i) {
      const std::size_t cell =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(g.width) + i / k;
      const int st = map.states.empty() ? g.occupied[cell] : map.states[cell];
      px[j * w + i] = st == 0 ? 255 : st == 1 ? 0 : 160;
    }
  }
  int len = 0;
  std::unique_ptr<unsigned char, void (*)(void*)> png(
      stbi_write_png_to_mem(px.data(), static_cast<int>(w), static_cast<int>(w),
                            static_cast<int>(h), 1, &len),
      std::free);
  if (!png) throw std::bad_alloc();
  // Not braced: {ptr, len} could read as a list of chars.
  return std::string(  // NOLINT(modernize-return-braced-init-list)
      reinterpret_cast<const char*>(png.get()), static_cast<std::size_t>(len));
}

std::string occupancyPgm(const OccupancyGrid& g) {
  std::string out = fmt::format("P5\n{} {}\n255\n", g.width, g.height);
  const std::size_t head = out.size();
  out.resize(head + static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height));
  for (int j = 0; j < g.height; ++j)
    for (int x = 0; x < g.width; ++x)
      out[head + static_cast<std::size_t>(j) * g.width + x] =
          static_cast<char>(g.at(x, g.height - 1 - j) ? 0 : 254);
  return out;
}

std::string rosMapYaml(const OccupancyGrid& g, std::string_view image_name) {
  // Numbers in their shortest exact form, so that they read back bit for bit.
  return fmt::format(
      "image: {}\nmode: trinary\nresolution: {}\norigin: [{}, {}, 0]\nnegate: 0\noccupied_thresh: "
      "0.65\n"
      "free_thresh: 0.196\n",
      image_name, g.resolution, g.origin.x, g.origin.y);
}

}  // namespace gaplan
