#include "environments/barn_import.h"

#include <zlib.h>

#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "algorithms/input_error.h"
#include "environments/generators/generator_support.h"

#ifndef OABENCH_SOURCE_DIR
#define OABENCH_SOURCE_DIR "."
#endif

namespace oabench {

namespace {

std::string ReadGzip(const std::string& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) throw InputError(path + ": cannot open the BARN world file");
  std::string text;
  char buffer[1 << 16];
  int n = 0;
  while ((n = gzread(file, buffer, sizeof buffer)) > 0) text.append(buffer, n);
  int code = Z_OK;
  const char* message = gzerror(file, &code);
  const bool failed = n < 0 || (code != Z_OK && code != Z_STREAM_END);
  const std::string why = failed ? message : "";
  gzclose(file);
  if (failed) throw InputError(path + ": cannot decompress: " + why);
  return text;
}

// The text between `<tag ...>` and `</tag>` from *pos on (empty when absent); *pos moves past it.
std::string_view Element(std::string_view text, std::string_view tag, size_t* pos) {
  std::string open = "<";
  open.append(tag);
  std::string close = "</";
  close.append(tag).append(">");
  size_t at = *pos;
  while (true) {
    at = text.find(open, at);
    if (at == std::string_view::npos) return {};
    const char after = at + open.size() < text.size() ? text[at + open.size()] : '\0';
    if (after == '>' || after == ' ' || after == '\t' || after == '\n') break;
    at += open.size();  // <poseX...>, not <pose>
  }
  const size_t body = text.find('>', at);
  const size_t end = text.find(close, body);
  if (body == std::string_view::npos || end == std::string_view::npos) return {};
  *pos = end + close.size();
  return text.substr(body + 1, end - body - 1);
}

std::vector<double> Numbers(std::string_view text, const std::string& where) {
  std::vector<double> values;
  const std::string copy(text);
  const char* p = copy.c_str();
  while (true) {
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) break;
    values.push_back(v);
    p = end;
  }
  while (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r') ++p;
  if (*p != '\0') throw InputError(where + ": expected numbers, got '" + copy + "'");
  return values;
}

}  // namespace

std::string BarnFolder() {
  namespace fs = std::filesystem;
  const fs::path tail = fs::path("jackal_helper") / "worlds" / "BARN";
  if (const char* env = std::getenv("OABENCH_BARN_DIR"); env != nullptr && *env != '\0') {
    if (!fs::is_directory(fs::path(env) / tail)) {
      throw InputError("OABENCH_BARN_DIR=" + std::string(env) + ": no " + tail.string() +
                       " folder there (the BARN data set, data/barn/README.md)");
    }
    return env;
  }
  const fs::path in_tree = fs::path(OABENCH_SOURCE_DIR) / "data" / "barn";
  if (!fs::is_directory(in_tree / tail)) {
    throw InputError("BARN data not found: no " + (in_tree / tail).lexically_normal().string() +
                     "; set OABENCH_BARN_DIR to the folder holding jackal_helper/worlds/BARN");
  }
  return in_tree.lexically_normal().string();
}

Scene ImportBarnWorld(int world, const std::string& barn_folder) {
  if (world < 0 || world > 299) {
    throw InputError("barn:" + std::to_string(world) + ": expected a world in 0..299");
  }
  const std::string path = (std::filesystem::path(barn_folder) / "jackal_helper" / "worlds" /
                            "BARN" / ("world_" + std::to_string(world) + ".world.gz"))
                               .string();
  const std::string text = ReadGzip(path);
  // Only the <world>'s own models: the <state> block repeats their poses.
  size_t pos = 0;
  const std::string_view world_text = Element(text, "world", &pos);
  if (world_text.empty()) throw InputError(path + ": no <world> element");
  const size_t state_at = world_text.find("<state");
  const std::string_view models_text = world_text.substr(0, state_at);

  Scene scene;
  scene.name = "barn/" + std::to_string(world);
  scene.file = path;
  scene.robot_radius_m = 0.3;
  scene.motion.security_distance_m = 0.6;
  const double z = kBarnFlightHeight_m;
  scene.start_position_W = {-2.25, 3.0, z};
  scene.start_heading_W = {std::cos(1.57), std::sin(1.57), 0.0};
  scene.goal_position_W = {-2.25, 13.0, z};
  scene.goal_tolerance_m = kBarnGoalTolerance_m;
  scene.time_limit_s = 100.0;
  scene.bounds_W = Eigen::AlignedBox3d(Eigen::Vector3d(-5.0, -0.5, 0.0),
                                       Eigen::Vector3d(0.5, 14.5, kBarnCeiling_m));

  size_t at = 0;
  int index = 0;
  while (true) {
    const std::string_view model = Element(models_text, "model", &at);
    if (model.empty()) break;
    ++index;
    size_t p = 0;
    const std::string_view cylinder = Element(model, "cylinder", &p);
    if (cylinder.empty()) continue;  // the ground plane
    const std::string where = path + ": model " + std::to_string(index);
    size_t q = 0;
    const std::vector<double> radius = Numbers(Element(cylinder, "radius", &q), where + " radius");
    q = 0;
    const std::vector<double> pose = Numbers(Element(model, "pose", &q), where + " pose");
    if (radius.size() != 1 || !(radius[0] > 0) || pose.size() != 6) {
      throw InputError(where + ": expected a <radius> and a 6-number <pose>");
    }
    if (pose[3] != 0 || pose[4] != 0) {
      throw InputError(where + ": expected an upright cylinder (roll = pitch = 0)");
    }
    Obstacle post;
    post.shape = CylinderShape{radius[0], kBarnCeiling_m + 2 * generators::kSlabThickness_m};
    post.X_WB.translation() = Eigen::Vector3d(pose[0], pose[1], kBarnCeiling_m / 2);
    post.mark = {path, 0, 0};
    scene.obstacles.push_back(std::move(post));
  }
  if (scene.obstacles.empty()) throw InputError(path + ": no cylinder models found");

  // Floor, ceiling and side walls just outside the bounds, as every generated scene has.
  generators::AddEnclosure({}, &scene);
  return scene;
}

}  // namespace oabench
