#include "experiments/trace_writer.h"

#include <cmath>
#include <cstdio>
#include <iterator>

namespace oabench {

namespace {

void WriteNumber(std::ostream& out, double value) {
  if (!std::isfinite(value)) {
    out << (std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf"));
    return;
  }
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", value);
  out << text;
}

}  // namespace

void WriteTraceCsv(const EpisodeTrace& trace, std::ostream& out, ComputeTimeColumn compute_time) {
  const bool with_time = compute_time == ComputeTimeColumn::kKept;
  out << "time_s,x_m,y_m,z_m,heading_x,heading_y,heading_z,direction_x,direction_y,direction_z,"
         "speed_mps,turn_rate_radps,clearance_m,sensed_clearance_m,"
      << (with_time ? "compute_time_us," : "") << "status,sensed_points,toward_obstacle";
  for (const std::string& name : trace.debug_names) out << "," << name;
  out << "\n";
  for (const TraceRow& row : trace.rows) {
    const double values[] = {row.time_s,          row.position_W.x(),     row.position_W.y(),
                             row.position_W.z(),  row.heading_W.x(),      row.heading_W.y(),
                             row.heading_W.z(),   row.direction_W.x(),    row.direction_W.y(),
                             row.direction_W.z(), row.speed_mps,          row.turn_rate_radps,
                             row.clearance_m,     row.sensed_clearance_m, row.compute_time_us};
    // The compute time is the last value: leaving it out drops the last.
    const std::size_t count = std::size(values) - (with_time ? 0 : 1);
    for (std::size_t i = 0; i < count; ++i) {
      if (i > 0) out << ",";
      WriteNumber(out, values[i]);
    }
    out << "," << row.status << "," << row.sensed_points << "," << (row.toward_obstacle ? 1 : 0);
    for (const double value : row.debug) {
      out << ",";
      WriteNumber(out, value);
    }
    out << "\n";
  }
}

void WriteStepTimesCsv(const EpisodeTrace& trace, std::ostream& out) {
  out << "time_s,compute_time_us\n";
  for (const TraceRow& row : trace.rows) {
    WriteNumber(out, row.time_s);
    out << ",";
    WriteNumber(out, row.compute_time_us);
    out << "\n";
  }
}

}  // namespace oabench
