#include "experiments/decision_data.h"

#include <algorithm>
#include <cmath>

#include "algorithms/orm/decision_map.h"
#include "algorithms/orm/orm_avoider.h"
#include "algorithms/potential_field/potential_field_avoider.h"
#include "algorithms/vfh3d/vfh3d_avoider.h"
#include "experiments/json_values.h"
#include "experiments/json_writer.h"
#include "experiments/scene_geometry_json.h"

namespace oabench {

namespace {

// Plots need a few digits only; the recording keeps the exact values.
constexpr int kDigits = 6;
// More points than this are thinned (evenly) for the picture.
constexpr size_t kMaxPlottedPoints = 30000;

void Vector(std::ostream& out, std::string_view key, const Eigen::Vector3d& v) {
  out << JsonQuote(key) << ": ";
  WriteJsonVector(out, v, kDigits);
}

double ParameterOr(const ParameterValues* values, std::string_view name, double fallback) {
  if (!values) return fallback;
  for (const auto& [key, value] : *values) {
    if (key == name) return value;
  }
  return fallback;
}

// A grid of small flags (0..15) as one string of hex digits per row.
void HexRows(std::ostream& out, std::string_view key, const std::vector<std::uint8_t>& flags,
             int rows, int columns) {
  static constexpr char kHex[] = "0123456789abcdef";
  out << JsonQuote(key) << ": [";
  std::string row(static_cast<size_t>(columns), '0');
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) row[c] = kHex[flags[r * columns + c] & 0x0f];
    out << (r ? ", \"" : "\"") << row << "\"";
  }
  out << "]";
}

void NumberRows(std::ostream& out, std::string_view key, const std::vector<double>& values,
                int rows, int columns) {
  out << JsonQuote(key) << ": [";
  for (int r = 0; r < rows; ++r) {
    out << (r ? ", [" : "[");
    for (int c = 0; c < columns; ++c) {
      out << (c ? "," : "") << JsonNumber(values[r * columns + c], 4);
    }
    out << "]";
  }
  out << "]";
}

template <class T, size_t N>
void Array(std::ostream& out, std::string_view key, const std::array<T, N>& values) {
  out << JsonQuote(key) << ": [";
  for (size_t k = 0; k < N; ++k) out << (k ? ", " : "") << values[k];
  out << "]";
}

void WriteOrm(const OrmAvoider& orm, const DecisionContext& context, std::ostream& out) {
  orm::DecisionMap map;
  orm::DecisionMapOptions options;
  if (context.map_cell_size_rad > 0.0) options.cell_size_rad = context.map_cell_size_rad;
  const double ds = ParameterOr(context.parameters, "security_distance",
                                OrmAvoider::Parameters{}.security_distance);
  orm::BuildDecisionMap(orm, context.input->goal_R, context.input->robot.radius_m, ds, options,
                        &map);
  const orm::DirectionSolution& s = map.solution;
  out << "\"orm\": {\"rows\": " << map.rows << ", \"columns\": " << map.columns
      << ", \"cell_size_rad\": " << JsonNumber(map.cell_size_rad) << ", ";
  NumberRows(out, "range_m", map.range_m, map.rows, map.columns);
  out << ", ";
  HexRows(out, "s1", map.s1, map.rows, map.columns);
  out << ", ";
  HexRows(out, "s2", map.s2, map.rows, map.columns);
  out << ", ";
  HexRows(out, "boundary", map.boundary, map.rows, map.columns);
  out << ", \"subspaces\": [\"TL\", \"TR\", \"DL\", \"DR\"], ";
  Vector(out, "goal_R", map.goal_R);
  out << ", ";
  Vector(out, "target_R", map.selection.target_R);
  out << ", \"target_kind\": " << JsonQuote(orm::ToString(map.selection.kind))
      << ", \"kept_previous\": " << (map.selection.kept_previous ? "true" : "false")
      << ", \"candidates\": [";
  for (size_t k = 0; k < map.candidates.size(); ++k) {
    const orm::DecisionMap::Candidate& c = map.candidates[k];
    out << (k ? ", {" : "{");
    Vector(out, "position_R", c.position_R);
    out << ", \"kind\": " << JsonQuote(orm::ToString(c.kind))
        << ", \"tried\": " << (c.tried ? "true" : "false")
        << ", \"reachable\": " << (c.reachable ? "true" : "false") << "}";
  }
  out << "], ";
  Vector(out, "u_t", s.target_direction_R);
  out << ", \"u_dom\": [";
  for (int g = 0; g < 4; ++g) {
    if (g) out << ", ";
    WriteJsonVector(out, s.u_dom[g], kDigits);
  }
  out << "], ";
  std::array<int, 4> has_points{}, in_set{}, empty{};
  for (int g = 0; g < 4; ++g) {
    has_points[g] = s.has_points[g];
    in_set[g] = s.target_in_subspace_set[g];
    empty[g] = s.boundary_empty[g];
  }
  Array(out, "has_points", has_points);
  out << ", ";
  Array(out, "target_in_set", in_set);
  out << ", ";
  Array(out, "boundary_empty", empty);
  out << ", ";
  Array(out, "constraints", map.constraints_per_subspace);
  out << ", ";
  Vector(out, "u_sol", s.direction_R);
  out << ", \"case\": " << s.case_number
      << ", \"free_directions\": " << (s.free_directions_exist ? "true" : "false")
      << ", \"security_distance_m\": " << JsonNumber(ds)
      << ", \"matches_avoider\": " << (map.matches_avoider ? "true" : "false") << "}";
}

void WriteVfh(const Vfh3dAvoider& vfh, const DecisionContext& context, std::ostream& out) {
  const vfh3d::PolarGrid& grid = vfh.grid();
  const Vfh3dAvoider::Parameters& p = vfh.parameters();
  const int rows = grid.elevations();
  const int columns = grid.azimuths();
  out << "\"vfh3d\": {\"elevations\": " << rows << ", \"azimuths\": " << columns
      << ", \"cell_size_rad\": " << JsonNumber(grid.cell_size_rad()) << ", ";
  NumberRows(out, "primary", vfh.primary_histogram(), rows, columns);
  out << ", ";
  HexRows(out, "binary", vfh.binary_histogram(), rows, columns);
  out << ", \"threshold_low\": " << JsonNumber(p.threshold_low)
      << ", \"threshold_high\": " << JsonNumber(p.threshold_high)
      << ", \"choice\": " << static_cast<int>(vfh.last_choice())
      << ", \"candidates\": " << vfh.last_candidate_count() << ", ";
  const AvoiderInput& input = *context.input;
  const double goal_norm = input.goal_R.norm();
  Vector(out, "goal_W",
         goal_norm > 1e-12 ? Eigen::Vector3d(input.R_WR * input.goal_R / goal_norm)
                           : Eigen::Vector3d(input.R_WR.col(0)));
  out << ", ";
  Vector(out, "heading_W", input.R_WR.col(0));
  out << ", ";
  Vector(out, "chosen_W", input.R_WR * context.output->direction_R);
  out << "}";
}

void WritePotentialField(const PotentialFieldAvoider& pf, const DecisionContext& context,
                         std::ostream& out) {
  const PotentialFieldAvoider::Parameters& p = pf.parameters();
  out << "\"potential_field\": {";
  Vector(out, "attractive_R", pf.attractive_force_R());
  out << ", ";
  Vector(out, "repulsive_R", pf.repulsive_force_R());
  out << ", ";
  Vector(out, "total_R", pf.attractive_force_R() + pf.repulsive_force_R());
  out << ", \"influence_distance_m\": " << JsonNumber(p.influence_distance_m)
      << ", \"repelling_points\": [";
  // The repelling points with their own forces, strongest first (at most 400), to draw where
  // the push comes from.
  std::vector<std::pair<double, size_t>> strongest;
  const auto& points = context.input->points_R;
  for (size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d f =
        RepulsiveForce(points[k], context.input->robot.radius_m, p.repulsive_gain,
                       p.influence_distance_m, p.min_distance_m);
    if (!f.isZero(0.0)) strongest.emplace_back(f.norm(), k);
  }
  std::sort(strongest.begin(), strongest.end(), std::greater<>());
  strongest.resize(std::min<size_t>(strongest.size(), 400));
  for (size_t k = 0; k < strongest.size(); ++k) {
    const Eigen::Vector3d& q = points[strongest[k].second];
    out << (k ? ", [" : "[");
    WriteJsonVector(out, q, kDigits);
    out << ", ";
    WriteJsonVector(out,
                    RepulsiveForce(q, context.input->robot.radius_m, p.repulsive_gain,
                                   p.influence_distance_m, p.min_distance_m),
                    kDigits);
    out << "]";
  }
  out << "]}";
}

}  // namespace

void WriteDecisionJson(const DecisionContext& context, std::ostream& out) {
  const AvoiderInput& input = *context.input;
  const AvoiderOutput& output = *context.output;
  const std::string name(context.avoider->name());
  out << "{\"avoider\": " << JsonQuote(name) << ", \"source\": " << JsonQuote(context.source)
      << ", \"step\": " << context.step << ", \"time_s\": " << JsonNumber(input.time_s)
      << ", \"parameters\": {";
  if (context.parameters) {
    bool first = true;
    for (const auto& [key, value] : *context.parameters) {
      out << (first ? "" : ", ") << JsonQuote(key) << ": " << JsonNumber(value);
      first = false;
    }
  }
  out << "}, \"input\": {";
  Vector(out, "goal_R", input.goal_R);
  out << ", \"radius_m\": " << JsonNumber(input.robot.radius_m) << ", ";
  Vector(out, "position_W", input.position_W);
  out << ", \"R_WR\": ";
  WriteJsonMatrix(out, input.R_WR, kDigits);
  out << ", \"speed_mps\": " << JsonNumber(input.speed_mps)
      << ", \"point_count\": " << input.points_R.size() << ", \"points_R\": [";
  const size_t stride = input.points_R.size() / kMaxPlottedPoints + 1;
  bool first = true;
  for (size_t k = 0; k < input.points_R.size(); k += stride) {
    if (!input.points_R[k].allFinite()) continue;
    out << (first ? "" : ", ");
    WriteJsonVector(out, input.points_R[k], 5);
    first = false;
  }
  out << "]}, \"output\": {";
  Vector(out, "direction_R", output.direction_R);
  out << ", \"speed_mps\": "
      << (output.speed_mps ? JsonNumber(*output.speed_mps) : std::string("null"))
      << ", \"status\": " << JsonQuote(ToString(output.status)) << ", \"debug\": {";
  for (size_t k = 0; k < output.debug.size(); ++k) {
    out << (k ? ", " : "") << JsonQuote(output.debug[k].name) << ": "
        << JsonNumber(output.debug[k].value);
  }
  out << "}}, \"scene\": ";
  if (context.scene) {
    WriteSceneGeometryJson(*context.scene, out);
  } else {
    out << "null";
  }
  out << ", \"trajectory_W\": [";
  for (size_t k = 0; k < context.trajectory_W.size(); ++k) {
    if (k) out << ", ";
    WriteJsonVector(out, context.trajectory_W[k], kDigits);
  }
  out << "], ";
  if (const auto* orm = dynamic_cast<const OrmAvoider*>(context.avoider)) {
    WriteOrm(*orm, context, out);
  } else if (const auto* vfh = dynamic_cast<const Vfh3dAvoider*>(context.avoider)) {
    WriteVfh(*vfh, context, out);
  } else if (const auto* pf = dynamic_cast<const PotentialFieldAvoider*>(context.avoider)) {
    WritePotentialField(*pf, context, out);
  } else {
    out << "\"generic\": {}";
  }
  out << "}\n";
}

}  // namespace oabench
