#include "environments/plan_cache.h"

#include <ompl/config.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "environments/fnv1a.h"

namespace oabench {

namespace {

constexpr const char* kFormat = "oabench reference plan v1";

void Write(std::ostream& out, const Eigen::Vector3d& v) {
  out << v.x() << ' ' << v.y() << ' ' << v.z();
}

// The canonical text of the scene's geometry: %.17g numbers, so equal doubles give equal text.
void WriteGeometry(const Scene& scene, std::ostream& out) {
  out << "radius " << scene.robot_radius_m << "\nstart ";
  Write(out, scene.start_position_W);
  out << "\ngoal ";
  Write(out, scene.goal_position_W);
  out << "\nbounds ";
  Write(out, scene.bounds_W.min());
  out << ' ';
  Write(out, scene.bounds_W.max());
  out << "\nobstacles " << scene.obstacles.size() << "\n";
  for (const Obstacle& obstacle : scene.obstacles) {
    std::visit(
        [&](const auto& shape) {
          using Shape = std::decay_t<decltype(shape)>;
          if constexpr (std::is_same_v<Shape, BoxShape>) {
            out << "box ";
            Write(out, shape.size_m);
          } else if constexpr (std::is_same_v<Shape, SphereShape>) {
            out << "sphere " << shape.radius_m;
          } else if constexpr (std::is_same_v<Shape, CylinderShape>) {
            out << "cylinder " << shape.radius_m << ' ' << shape.height_m;
          } else if constexpr (std::is_same_v<Shape, PointsShape>) {
            out << "points " << shape.points_W.size();
            for (const Eigen::Vector3d& p : shape.points_W) {
              out << ' ';
              Write(out, p);
            }
          } else {
            out << "mesh " << shape.vertices_B.size() << ' ' << shape.triangles.size();
            for (const Eigen::Vector3d& v : shape.vertices_B) {
              out << ' ';
              Write(out, v);
            }
            for (const Eigen::Vector3i& t : shape.triangles) {
              out << ' ' << t.x() << ' ' << t.y() << ' ' << t.z();
            }
          }
        },
        obstacle.shape);
    out << " pose";
    const Eigen::Matrix4d& X = obstacle.X_WB.matrix();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) out << ' ' << X(r, c);
    }
    out << "\n";
  }
}

std::string Hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(value));
  return text;
}

}  // namespace

std::string PlanCacheKey(const Scene& scene, const ReferencePlannerSettings& settings) {
  std::ostringstream text;
  text.precision(17);
  text << kFormat << "\nompl " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.'
       << OMPL_PATCH_VERSION << "\nplanner_revision " << kReferencePlannerRevision << "\n";
  WriteGeometry(scene, text);
  text << settings.CanonicalText();
  const std::string canonical = text.str();
  return Hex(Fnv1a(canonical)) + Hex(Fnv1a(canonical, 0x84222325cbf29ce4ULL));
}

PlanCache::PlanCache(std::string folder) : folder_(std::move(folder)) {}

PlanCache PlanCache::Default() {
  if (const char* folder = std::getenv("OABENCH_PLAN_CACHE")) return PlanCache(folder);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return PlanCache(std::string(xdg) + "/oabench/plans");
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return PlanCache(std::string(home) + "/.cache/oabench/plans");
  }
  return PlanCache("");
}

std::string PlanCache::FileOf(const std::string& key) const {
  return folder_ + "/" + key + ".plan";
}

std::optional<ReferencePath> PlanCache::Find(const std::string& key) const {
  if (folder_.empty()) return std::nullopt;
  std::ifstream in(FileOf(key));
  if (!in) return std::nullopt;
  std::string line;
  if (!std::getline(in, line) || line != kFormat) return std::nullopt;
  ReferencePath path;
  std::string word, stored_key;
  int solved = -1;
  size_t count = 0;
  if (!(in >> word >> stored_key) || word != "key" || stored_key != key) return std::nullopt;
  if (!(in >> word >> path.planner) || word != "planner") return std::nullopt;
  if (!(in >> word >> solved) || word != "solved" || (solved != 0 && solved != 1)) {
    return std::nullopt;
  }
  if (!(in >> word >> path.length_m) || word != "length_m") return std::nullopt;
  if (!(in >> word >> path.planning_time_s) || word != "planning_time_s") return std::nullopt;
  int exhausted = -1;
  if (!(in >> word >> exhausted) || word != "budget_exhausted" ||
      (exhausted != 0 && exhausted != 1)) {
    return std::nullopt;
  }
  path.budget_exhausted = exhausted == 1;
  if (!(in >> word >> count) || word != "waypoints" || count > 1000000) return std::nullopt;
  path.solved = solved == 1;
  for (size_t k = 0; k < count; ++k) {
    Eigen::Vector3d p;
    if (!(in >> p.x() >> p.y() >> p.z())) return std::nullopt;
    path.waypoints_W.push_back(p);
  }
  if (!(in >> word) || word != "end") return std::nullopt;
  if (path.solved != (count >= 2)) return std::nullopt;
  return path;
}

bool PlanCache::Store(const std::string& key, const ReferencePath& path) const {
  if (folder_.empty()) return false;
  std::error_code error;
  std::filesystem::create_directories(folder_, error);
  if (error) return false;
  const std::string file = FileOf(key);
  // Unique per process and call: two suite workers may store the same key at once.
  static std::atomic<unsigned long long> counter{0};
  const std::string temporary =
      file + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) return false;
    out.precision(17);
    out << kFormat << "\nkey " << key << "\nplanner " << path.planner << "\nsolved "
        << (path.solved ? 1 : 0) << "\nlength_m " << path.length_m << "\nplanning_time_s "
        << path.planning_time_s << "\nbudget_exhausted " << (path.budget_exhausted ? 1 : 0)
        << "\nwaypoints " << path.waypoints_W.size() << "\n";
    for (const Eigen::Vector3d& p : path.waypoints_W) {
      Write(out, p);
      out << "\n";
    }
    out << "end\n";
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary, error);
      return false;
    }
  }
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    return false;
  }
  return true;
}

ReferencePath CachedReferencePath(const Scene& scene, const CollisionWorld& world,
                                  const ReferencePlannerSettings& settings, const PlanCache& cache,
                                  bool* from_cache) {
  settings.Validate();
  const std::string key = PlanCacheKey(scene, settings);
  if (std::optional<ReferencePath> found = cache.Find(key)) {
    if (from_cache != nullptr) *from_cache = true;
    return *std::move(found);
  }
  ReferencePath path = PlanReferencePath(scene, world, settings);
  cache.Store(key, path);
  if (from_cache != nullptr) *from_cache = false;
  return path;
}

}  // namespace oabench
