#include "llama_world/scenario.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "llama_description/files.h"
#include "llama_description/yaml_reader.h"

namespace llama_world {
namespace {

using llama_description::YamlReader;

Status positive(const YamlReader& r, const std::string& key, double v) {
  return v > 0.0 ? Status::success() : r.fail("'" + key + "' must be positive");
}

Status readObstacle(const YAML::Node& node, const std::string& context, Obstacle* o) {
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::of(node, context, &r));
  std::string type;
  LLAMA_RETURN_IF_ERROR(r.required("type", &type));
  LLAMA_RETURN_IF_ERROR(r.required("x", &o->x));
  LLAMA_RETURN_IF_ERROR(r.required("y", &o->y));
  LLAMA_RETURN_IF_ERROR(r.optional("height", &o->height));
  LLAMA_RETURN_IF_ERROR(positive(r, "height", o->height));
  if (type == "box") {
    o->type = ObstacleType::kBox;
    LLAMA_RETURN_IF_ERROR(r.optional("yaw", &o->yaw));
    LLAMA_RETURN_IF_ERROR(r.required("size_x", &o->size_x));
    LLAMA_RETURN_IF_ERROR(r.required("size_y", &o->size_y));
    LLAMA_RETURN_IF_ERROR(positive(r, "size_x", o->size_x));
    LLAMA_RETURN_IF_ERROR(positive(r, "size_y", o->size_y));
  } else if (type == "cylinder") {
    o->type = ObstacleType::kCylinder;
    LLAMA_RETURN_IF_ERROR(r.required("radius", &o->radius));
    LLAMA_RETURN_IF_ERROR(positive(r, "radius", o->radius));
  } else {
    return r.fail("unknown obstacle type '" + type + "' (box or cylinder)");
  }
  return r.finish();
}

Status readPgm(const std::string& file, int* width, int* height, std::vector<int>* pixels, int* max_value) {
  LLAMA_RETURN_IF_ERROR(llama_description::refuseNonRegularFile(file));
  std::ifstream in(file, std::ios::binary);
  if (!in) return Status::failure(file + ": cannot open map image");
  std::string magic;
  in >> magic;
  if (magic != "P5" && magic != "P2") return Status::failure(file + ": map image must be PGM (P2 or P5)");
  auto next_int = [&in](int* v) {
    while (in >> std::ws && in.peek() == '#') {
      std::string comment;
      std::getline(in, comment);
    }
    return static_cast<bool>(in >> *v);
  };
  if (!next_int(width) || !next_int(height) || !next_int(max_value) || *width <= 0 || *height <= 0 || *max_value <= 0 ||
      *max_value > 255) {
    return Status::failure(file + ": bad PGM header");
  }
  if (static_cast<double>(*width) * *height > kMaxGridCells) {
    std::ostringstream os;
    os << file << ": map image of " << *width << " x " << *height << " pixels, more than the limit of " << kMaxGridCells
       << " cells";
    return Status::failure(os.str());
  }
  pixels->resize(static_cast<size_t>(*width) * *height);
  if (magic == "P5") {
    in.get();  // the single whitespace after the header
    std::vector<unsigned char> raw(pixels->size());
    in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<size_t>(in.gcount()) != raw.size()) return Status::failure(file + ": truncated PGM");
    for (size_t i = 0; i < raw.size(); ++i) (*pixels)[i] = raw[i];
  } else {
    for (int& p : *pixels) {
      if (!next_int(&p)) return Status::failure(file + ": truncated PGM");
      if (p < 0 || p > *max_value) {
        return Status::failure(file + ": pixel value " + std::to_string(p) + " outside [0, " +
                               std::to_string(*max_value) + "]");
      }
    }
  }
  return Status::success();
}

}  // namespace

bool Obstacle::contains(double px, double py, double inflation) const {
  const double dx = px - x, dy = py - y;
  if (type == ObstacleType::kCylinder) return std::hypot(dx, dy) <= radius + inflation;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  return std::abs(lx) <= size_x / 2 + inflation && std::abs(ly) <= size_y / 2 + inflation;
}

namespace {

/// floor(@p v) limited to [-1, @p n]: a point beyond the grid stays beyond it on its side, and a huge
/// or NaN coordinate never overflows int (a cylinder of radius 1e9 was dropped by the rasteriser).
int cellIndex(double v, int n) {
  const double c = std::floor(v);
  if (!(c >= -1.0)) return -1;  // also NaN
  return c >= n ? n : static_cast<int>(c);
}

}  // namespace

void OccupancyGrid::worldToCell(double x, double y, int* ix, int* iy) const {
  *ix = cellIndex((x - origin_x) / resolution, width);
  *iy = cellIndex((y - origin_y) / resolution, height);
}

bool OccupancyGrid::blocked(double x, double y) const {
  int ix, iy;
  worldToCell(x, y, &ix, &iy);
  return !cellInMap(ix, iy) || at(ix, iy) != 0;
}

Status loadMap(const std::string& yaml_file, OccupancyGrid* grid) {
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::open(yaml_file, &r, "a map_server map description"));
  std::string image;
  double resolution = 0, occupied = 0.65, free_thresh = 0.196, negate = 0;
  LLAMA_RETURN_IF_ERROR(r.required("image", &image));
  LLAMA_RETURN_IF_ERROR(r.required("resolution", &resolution));
  LLAMA_RETURN_IF_ERROR(positive(r, "resolution", resolution));
  LLAMA_RETURN_IF_ERROR(r.optional("occupied_thresh", &occupied));
  LLAMA_RETURN_IF_ERROR(r.optional("free_thresh", &free_thresh));
  LLAMA_RETURN_IF_ERROR(r.optional("negate", &negate));
  std::string mode;
  LLAMA_RETURN_IF_ERROR(r.optional("mode", &mode));
  if (!mode.empty() && mode != "trinary") return r.fail("only mode 'trinary' is supported");
  std::vector<double> origin;
  if (!r.required("origin", &origin).ok() || origin.size() != 3) return r.fail("'origin' must be [x, y, yaw]");
  LLAMA_RETURN_IF_ERROR(r.finish());
  if (!(free_thresh < occupied)) return r.fail("free_thresh must be below occupied_thresh");
  if (image.empty() || image[0] != '/') {
    const size_t slash = yaml_file.find_last_of('/');
    image = (slash == std::string::npos ? std::string() : yaml_file.substr(0, slash + 1)) + image;
  }
  int w = 0, h = 0, max_value = 0;
  std::vector<int> pixels;
  LLAMA_RETURN_IF_ERROR(readPgm(image, &w, &h, &pixels, &max_value));
  OccupancyGrid g;
  g.resolution = resolution;
  g.origin_x = origin[0];
  g.origin_y = origin[1];
  g.width = w;
  g.height = h;
  g.data.resize(pixels.size());
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const double value = static_cast<double>(pixels[static_cast<size_t>(row) * w + col]) / max_value;
      // map_server: dark pixels are occupied unless negated; image row 0 is the top (max y).
      const double p = negate != 0.0 ? value : 1.0 - value;
      const int8_t cell = p > occupied ? 100 : (p < free_thresh ? 0 : -1);
      g.data[static_cast<size_t>(h - 1 - row) * w + col] = cell;
    }
  }
  *grid = std::move(g);
  return Status::success();
}

Status loadScenario(const std::string& file, Scenario* scenario) {
  if (!std::ifstream(file)) return Status::failure(file + ": cannot open scenario file");
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::open(file, &r, "a scenario map"));
  Scenario s;
  s.file = file;
  LLAMA_RETURN_IF_ERROR(r.required("name", &s.name));
  LLAMA_RETURN_IF_ERROR(r.optional("frame_id", &s.frame_id));
  auto sub = [&](const std::string& key, YamlReader* out) -> Status {
    bool present;
    LLAMA_RETURN_IF_ERROR(r.child(key, out, &present));
    return present ? Status::success() : r.fail("missing key '" + key + "'");
  };
  if (r.has("map")) {
    std::string map_file;
    LLAMA_RETURN_IF_ERROR(r.required("map", &map_file));
    if (map_file.empty() || map_file[0] != '/') {
      const size_t slash = file.find_last_of('/');
      map_file = (slash == std::string::npos ? std::string() : file.substr(0, slash + 1)) + map_file;
    }
    OccupancyGrid grid;
    LLAMA_RETURN_IF_ERROR(loadMap(map_file, &grid));
    s.resolution = grid.resolution;
    s.bounds = {grid.origin_x, grid.origin_x + grid.width * grid.resolution, grid.origin_y,
                grid.origin_y + grid.height * grid.resolution};
    s.map = std::move(grid);
    if (r.has("bounds") || r.has("resolution")) {
      return r.fail("a scenario with 'map' takes its bounds and resolution from the map");
    }
  } else {
    YamlReader b;
    LLAMA_RETURN_IF_ERROR(sub("bounds", &b));
    LLAMA_RETURN_IF_ERROR(b.required("x_min", &s.bounds.x_min));
    LLAMA_RETURN_IF_ERROR(b.required("x_max", &s.bounds.x_max));
    LLAMA_RETURN_IF_ERROR(b.required("y_min", &s.bounds.y_min));
    LLAMA_RETURN_IF_ERROR(b.required("y_max", &s.bounds.y_max));
    LLAMA_RETURN_IF_ERROR(b.finish());
    if (!(s.bounds.x_min < s.bounds.x_max) || !(s.bounds.y_min < s.bounds.y_max)) {
      return r.fail("bounds must have x_min < x_max and y_min < y_max");
    }
    LLAMA_RETURN_IF_ERROR(r.required("resolution", &s.resolution));
    LLAMA_RETURN_IF_ERROR(positive(r, "resolution", s.resolution));
    const double cells = std::ceil((s.bounds.x_max - s.bounds.x_min) / s.resolution) *
                         std::ceil((s.bounds.y_max - s.bounds.y_min) / s.resolution);
    if (!(cells <= kMaxGridCells)) {
      std::ostringstream os;
      os << "bounds and resolution make a grid of " << cells << " cells, more than the limit of " << kMaxGridCells;
      return r.fail(os.str());
    }
  }
  YamlReader st;
  LLAMA_RETURN_IF_ERROR(sub("start", &st));
  LLAMA_RETURN_IF_ERROR(st.required("x", &s.start.x));
  LLAMA_RETURN_IF_ERROR(st.required("y", &s.start.y));
  LLAMA_RETURN_IF_ERROR(st.optional("yaw", &s.start.yaw));
  LLAMA_RETURN_IF_ERROR(st.finish());
  YamlReader g;
  LLAMA_RETURN_IF_ERROR(sub("goal", &g));
  LLAMA_RETURN_IF_ERROR(g.required("x", &s.goal.x));
  LLAMA_RETURN_IF_ERROR(g.required("y", &s.goal.y));
  LLAMA_RETURN_IF_ERROR(g.optional("tolerance", &s.goal.tolerance));
  LLAMA_RETURN_IF_ERROR(positive(g, "tolerance", s.goal.tolerance));
  LLAMA_RETURN_IF_ERROR(g.finish());
  if (!s.bounds.contains(s.start.x, s.start.y)) return r.fail("start lies outside the bounds");
  if (!s.bounds.contains(s.goal.x, s.goal.y)) return r.fail("goal lies outside the bounds");

  YAML::Node obstacles = r.node("obstacles");
  if (obstacles) {
    if (!obstacles.IsSequence()) return r.fail("'obstacles' must be a list");
    for (size_t i = 0; i < obstacles.size(); ++i) {
      Obstacle o;
      LLAMA_RETURN_IF_ERROR(readObstacle(obstacles[i], file + ": obstacles[" + std::to_string(i) + "]", &o));
      s.obstacles.push_back(o);
    }
  }
  LLAMA_RETURN_IF_ERROR(r.finish());
  *scenario = std::move(s);
  return Status::success();
}

OccupancyGrid rasterize(const Scenario& scenario) {
  if (scenario.map) {
    OccupancyGrid g = *scenario.map;
    for (int iy = 0; iy < g.height; ++iy) {
      for (int ix = 0; ix < g.width; ++ix) {
        const double cx = g.origin_x + (ix + 0.5) * g.resolution;
        const double cy = g.origin_y + (iy + 0.5) * g.resolution;
        for (const Obstacle& o : scenario.obstacles) {
          if (o.contains(cx, cy, g.resolution * M_SQRT1_2)) g.data[static_cast<size_t>(iy) * g.width + ix] = 100;
        }
      }
    }
    return g;
  }
  OccupancyGrid g;
  g.resolution = scenario.resolution;
  g.origin_x = scenario.bounds.x_min;
  g.origin_y = scenario.bounds.y_min;
  g.width = static_cast<int>(std::ceil((scenario.bounds.x_max - scenario.bounds.x_min) / g.resolution - 1e-9));
  g.height = static_cast<int>(std::ceil((scenario.bounds.y_max - scenario.bounds.y_min) / g.resolution - 1e-9));
  g.data.assign(static_cast<size_t>(g.width) * g.height, 0);
  const double grow = g.resolution * M_SQRT1_2;
  for (const Obstacle& o : scenario.obstacles) {
    // Only visit the cells of the obstacle's bounding box.
    const double reach = (o.type == ObstacleType::kCylinder ? o.radius : 0.5 * std::hypot(o.size_x, o.size_y)) + grow;
    int ix0, iy0, ix1, iy1;
    g.worldToCell(o.x - reach, o.y - reach, &ix0, &iy0);
    g.worldToCell(o.x + reach, o.y + reach, &ix1, &iy1);
    for (int iy = std::max(0, iy0); iy <= std::min(g.height - 1, iy1); ++iy) {
      for (int ix = std::max(0, ix0); ix <= std::min(g.width - 1, ix1); ++ix) {
        const double cx = g.origin_x + (ix + 0.5) * g.resolution;
        const double cy = g.origin_y + (iy + 0.5) * g.resolution;
        if (o.contains(cx, cy, grow)) g.data[static_cast<size_t>(iy) * g.width + ix] = 100;
      }
    }
  }
  return g;
}

std::vector<Obstacle> mapObstacles(const OccupancyGrid& grid, double height) {
  std::vector<Obstacle> boxes;
  for (int iy = 0; iy < grid.height; ++iy) {
    int ix = 0;
    while (ix < grid.width) {
      if (grid.at(ix, iy) != 100) {
        ++ix;
        continue;
      }
      const int run_start = ix;
      while (ix < grid.width && grid.at(ix, iy) == 100) ++ix;
      Obstacle o;
      o.type = ObstacleType::kBox;
      o.size_x = (ix - run_start) * grid.resolution;
      o.size_y = grid.resolution;
      o.height = height;
      o.x = grid.origin_x + run_start * grid.resolution + o.size_x / 2;
      o.y = grid.origin_y + (iy + 0.5) * grid.resolution;
      boxes.push_back(o);
    }
  }
  return boxes;
}

}  // namespace llama_world
