#include "experiments/episode_recording.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "algorithms/input_error.h"
#include "algorithms/registry.h"
#include "experiments/atomic_file.h"

namespace oabench {

// The file is little-endian; on a big-endian host the byte order would need swapping.
static_assert(std::endian::native == std::endian::little, "recordings assume little-endian");

namespace {

// 8 bytes of magic, then the format version (uint32), then one zlib stream.
constexpr char kMagic[8] = {'O', 'A', 'B', 'E', 'N', 'C', 'H', 'R'};
constexpr char kTagStep = 'S';
constexpr char kTagThrew = 'X';
constexpr char kTagEnd = 'E';
constexpr size_t kChunkBytes = 1 << 16;

std::string FormatExact(double value) {
  char text[40];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

}  // namespace

ParameterValues ResolveParameters(std::string_view avoider,
                                  const ParameterAssignments& assignments) {
  // Throws InputError for an unknown name or a bad assignment, exactly as the episode would.
  CreateAvoider(avoider, assignments);
  for (const AvoiderEntry& entry : AvoiderRegistry()) {
    if (entry.name != avoider) continue;
    const std::vector<ParameterSpec> defaults = entry.defaults();
    // A table of our own over copies of the defaults, so the same parser applies the
    // assignments (the registry's specs point into a shared copy that is only read).
    std::vector<double> values(defaults.size());
    ParameterTable table;
    for (size_t k = 0; k < defaults.size(); ++k) {
      values[k] = *defaults[k].value;
      if (defaults[k].integer) {
        table.Integer(defaults[k].name, &values[k], defaults[k].min, defaults[k].max, "");
      } else {
        table.Real(defaults[k].name, &values[k], defaults[k].min, defaults[k].max, "");
      }
    }
    table.Apply(assignments);
    ParameterValues out;
    for (size_t k = 0; k < defaults.size(); ++k) out.emplace_back(defaults[k].name, values[k]);
    return out;
  }
  return {};
}

ParameterAssignments ToAssignments(const ParameterValues& values) {
  ParameterAssignments out;
  for (const auto& [name, value] : values) out.emplace_back(name, FormatExact(value));
  return out;
}

RecordingHeader MakeRecordingHeader(const std::string& scene_source, const Scene& scene,
                                    std::string_view avoider,
                                    const ParameterAssignments& assignments,
                                    const EpisodeOptions& options) {
  RecordingHeader header;
  header.oabench_version = OABENCH_VERSION;
  header.scene_source = scene_source;
  header.scene_source_absolute = scene_source;
  const SceneSource source = ParseSceneSource(scene_source);
  if (source.kind == SceneSource::Kind::kFile) {
    header.scene_source_absolute = std::filesystem::absolute(source.file).lexically_normal();
  }
  header.scene_name = scene.name;
  header.avoider = avoider;
  header.parameters = ResolveParameters(avoider, assignments);
  header.seed = options.seed;
  header.motion_law = ToString(options.motion_law.value_or(scene.motion.kind));
  header.slow_down = options.slow_down.value_or(scene.motion.slow_down_inside_security_distance);
  header.control_period_s = scene.control_period_s;
  header.time_limit_s = options.time_limit_s.value_or(scene.time_limit_s);
  header.max_speed_mps = scene.motion.max_speed_mps;
  header.max_turn_rate_radps = scene.motion.max_turn_rate_radps;
  header.security_distance_m = scene.motion.security_distance_m;
  header.robot_radius_m = scene.robot_radius_m;
  header.goal_tolerance_m = scene.goal_tolerance_m;
  header.sensor_range_m = scene.sensor.range_m;
  header.start_W = scene.start_position_W;
  header.goal_W = scene.goal_position_W;
  return header;
}

AvoiderInput RecordedStep::Input() const {
  AvoiderInput input;
  input.points_R = points_R;
  input.goal_R = goal_R;
  input.time_s = time_s;
  input.robot = robot;
  input.position_W = position_W;
  input.R_WR = R_WR;
  input.speed_mps = speed_mps;
  return input;
}

std::string RecordingFileName(const SceneSource& source, std::string_view avoider,
                              std::uint64_t seed) {
  const std::string scene = source.kind == SceneSource::Kind::kFile
                                ? std::filesystem::path(source.file).stem().string()
                                : source.Id();
  std::string name = scene + "." + std::string(avoider) + ".seed" + std::to_string(seed);
  for (char& c : name) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_' || c == '=';
    if (!keep) c = '_';
  }
  return name + std::string(kRecordingExtension);
}

// ---------------------------------------------------------------------------------------------
// Writing: values are appended to a staging buffer that is deflated into memory in chunks.

class EpisodeRecorder::Encoder {
 public:
  Encoder() {
    stream_.zalloc = Z_NULL;
    stream_.zfree = Z_NULL;
    stream_.opaque = Z_NULL;
    if (deflateInit(&stream_, 1) != Z_OK) throw std::runtime_error("zlib deflateInit failed");
    compressed_.append(kMagic, sizeof(kMagic));
    const std::uint32_t version = kRecordingFormatVersion;
    compressed_.append(reinterpret_cast<const char*>(&version), sizeof(version));
  }
  ~Encoder() { deflateEnd(&stream_); }

  void Bytes(const void* data, size_t n) {
    staging_.append(static_cast<const char*>(data), n);
    if (staging_.size() >= kChunkBytes) Deflate(Z_NO_FLUSH);
  }
  void U8(std::uint8_t v) { Bytes(&v, 1); }
  void U16(std::uint16_t v) { Bytes(&v, 2); }
  void U32(std::uint32_t v) { Bytes(&v, 4); }
  void U64(std::uint64_t v) { Bytes(&v, 8); }
  void I32(std::int32_t v) { Bytes(&v, 4); }
  void F64(double v) { Bytes(&v, 8); }
  void Vec3(const Eigen::Vector3d& v) { Bytes(v.data(), 3 * sizeof(double)); }
  void Text(std::string_view text) {
    U32(static_cast<std::uint32_t>(text.size()));
    Bytes(text.data(), text.size());
  }
  // The points' doubles, each XORed with the same coordinate of the previous point (the sensor
  // sweeps in order, so neighbours share their sign, exponent and leading mantissa bits, which
  // XOR to zero bytes), then byte-shuffled (all lowest bytes, then all second bytes...) so that
  // deflate finds the runs. Exact: XOR and shuffle are undone bit for bit.
  void Points(std::span<const Eigen::Vector3d> points) {
    U32(static_cast<std::uint32_t>(points.size()));
    const size_t doubles = 3 * points.size();
    shuffled_.resize(8 * doubles);
    const auto* raw = reinterpret_cast<const std::uint64_t*>(points.data());
    std::uint64_t previous[3] = {0, 0, 0};
    for (size_t k = 0; k < doubles; ++k) {
      const std::uint64_t bits = raw[k];
      const std::uint64_t delta = bits ^ previous[k % 3];
      previous[k % 3] = bits;
      for (size_t b = 0; b < 8; ++b) {
        shuffled_[b * doubles + k] = static_cast<unsigned char>(delta >> (8 * b));
      }
    }
    Bytes(shuffled_.data(), shuffled_.size());
  }
  // Debug field names go into a table the first time they appear, so a step stores only ids.
  void DebugName(const char* name) {
    for (size_t k = 0; k < names_.size(); ++k) {
      if (names_[k] == name || std::strcmp(names_[k], name) == 0) {
        U16(static_cast<std::uint16_t>(k));
        return;
      }
    }
    U16(static_cast<std::uint16_t>(names_.size()));
    Text(name);
    names_.push_back(name);
  }

  // The whole file's bytes, once the stream is finished.
  const std::string& Finish() {
    Deflate(Z_FINISH);
    return compressed_;
  }

 private:
  void Deflate(int flush) {
    stream_.next_in = reinterpret_cast<Bytef*>(staging_.data());
    stream_.avail_in = static_cast<uInt>(staging_.size());
    unsigned char out[kChunkBytes];
    int status = Z_OK;
    do {
      stream_.next_out = out;
      stream_.avail_out = sizeof(out);
      status = deflate(&stream_, flush);
      if (status == Z_STREAM_ERROR) throw std::runtime_error("zlib deflate failed");
      compressed_.append(reinterpret_cast<const char*>(out), sizeof(out) - stream_.avail_out);
    } while (stream_.avail_out == 0 || (flush == Z_FINISH && status != Z_STREAM_END));
    staging_.clear();
  }

  z_stream stream_{};
  std::string staging_;
  std::string compressed_;
  std::vector<unsigned char> shuffled_;
  std::vector<const char*> names_;
};

EpisodeRecorder::EpisodeRecorder(std::string path, const RecordingHeader& header)
    : path_(std::move(path)), encoder_(std::make_unique<Encoder>()) {
  CheckWritableFilePath(path_, "--record");
  Encoder& e = *encoder_;
  e.Text(header.oabench_version);
  e.Text(header.scene_source);
  e.Text(header.scene_source_absolute);
  e.Text(header.scene_name);
  e.Text(header.avoider);
  e.U32(static_cast<std::uint32_t>(header.parameters.size()));
  for (const auto& [name, value] : header.parameters) {
    e.Text(name);
    e.F64(value);
  }
  e.U64(header.seed);
  e.Text(header.motion_law);
  e.U8(header.slow_down ? 1 : 0);
  for (const double v : {header.control_period_s, header.time_limit_s, header.max_speed_mps,
                         header.max_turn_rate_radps, header.security_distance_m,
                         header.robot_radius_m, header.goal_tolerance_m, header.sensor_range_m}) {
    e.F64(v);
  }
  e.Vec3(header.start_W);
  e.Vec3(header.goal_W);
}

EpisodeRecorder::~EpisodeRecorder() = default;

void EpisodeRecorder::OnStep(const AvoiderInput& input, const AvoiderOutput* output,
                             std::string_view error) {
  Encoder& e = *encoder_;
  e.U8(output ? kTagStep : kTagThrew);
  e.Points(input.points_R);
  e.Vec3(input.goal_R);
  e.F64(input.time_s);
  e.F64(input.robot.radius_m);
  e.F64(input.robot.max_speed_mps);
  e.F64(input.robot.max_turn_rate_radps);
  e.Vec3(input.position_W);
  e.Bytes(input.R_WR.data(), 9 * sizeof(double));
  e.F64(input.speed_mps);
  if (!output) {
    e.Text(error);
  } else {
    e.Vec3(output->direction_R);
    e.U8(output->speed_mps ? 1 : 0);
    e.F64(output->speed_mps.value_or(0.0));
    e.I32(static_cast<std::int32_t>(output->status));
    e.U32(static_cast<std::uint32_t>(output->debug.size()));
    for (const DebugField& field : output->debug) {
      e.DebugName(field.name);
      e.F64(field.value);
    }
  }
  ++steps_;
}

void EpisodeRecorder::Finish(const EpisodeTrace& trace) {
  Encoder& e = *encoder_;
  e.U8(kTagEnd);
  e.Text(ToString(trace.outcome));
  e.Text(trace.error);
  e.F64(trace.end_time_s);
  e.Vec3(trace.end_position_W);
  e.U32(static_cast<std::uint32_t>(steps_));
  const std::string& bytes = e.Finish();
  WriteFileAtomically(path_, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

// ---------------------------------------------------------------------------------------------
// Reading: the file is inflated chunk by chunk as values are taken.

class RecordingReader::Decoder {
 public:
  explicit Decoder(const std::string& path) : path_(path), file_(path, std::ios::binary) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) Fail("is a folder, expected a recording");
    if (!file_) Fail("expected a readable recording, but it cannot be read");
    char magic[sizeof(kMagic)];
    std::uint32_t version = 0;
    file_.read(magic, sizeof(magic));
    file_.read(reinterpret_cast<char*>(&version), sizeof(version));
    if (!file_ || std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) {
      Fail("is not an oabench recording (oabench episode --record)");
    }
    if (version != kRecordingFormatVersion) {
      Fail("has recording format version " + std::to_string(version) + "; this oabench reads " +
           std::to_string(kRecordingFormatVersion));
    }
    stream_.zalloc = Z_NULL;
    stream_.zfree = Z_NULL;
    stream_.opaque = Z_NULL;
    if (inflateInit(&stream_) != Z_OK) throw std::runtime_error("zlib inflateInit failed");
  }
  ~Decoder() { inflateEnd(&stream_); }

  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError("recording '" + path_ + "' " + what);
  }

  void Bytes(void* data, size_t n) {
    auto* out = static_cast<unsigned char*>(data);
    while (n > 0) {
      if (position_ == plain_.size()) Refill();
      const size_t take = std::min(n, plain_.size() - position_);
      std::memcpy(out, plain_.data() + position_, take);
      position_ += take;
      out += take;
      n -= take;
    }
  }
  std::uint8_t U8() { return Get<std::uint8_t>(); }
  std::uint16_t U16() { return Get<std::uint16_t>(); }
  std::uint32_t U32() { return Get<std::uint32_t>(); }
  std::uint64_t U64() { return Get<std::uint64_t>(); }
  std::int32_t I32() { return Get<std::int32_t>(); }
  double F64() { return Get<double>(); }
  Eigen::Vector3d Vec3() {
    Eigen::Vector3d v;
    Bytes(v.data(), 3 * sizeof(double));
    return v;
  }
  std::string Text() {
    const std::uint32_t n = U32();
    if (n > (1u << 24)) Fail("is corrupt (a text field of " + std::to_string(n) + " bytes)");
    std::string text(n, '\0');
    Bytes(text.data(), n);
    return text;
  }
  void Points(std::vector<Eigen::Vector3d>* points) {
    const std::uint32_t n = U32();
    if (n > (1u << 26)) Fail("is corrupt (" + std::to_string(n) + " points in one step)");
    const size_t doubles = 3 * static_cast<size_t>(n);
    shuffled_.resize(8 * doubles);
    Bytes(shuffled_.data(), shuffled_.size());
    points->resize(n);
    auto* raw = reinterpret_cast<std::uint64_t*>(points->data());
    std::uint64_t previous[3] = {0, 0, 0};
    for (size_t k = 0; k < doubles; ++k) {
      std::uint64_t delta = 0;
      for (size_t b = 0; b < 8; ++b) {
        delta |= static_cast<std::uint64_t>(shuffled_[b * doubles + k]) << (8 * b);
      }
      previous[k % 3] ^= delta;
      raw[k] = previous[k % 3];
    }
  }

 private:
  template <class T>
  T Get() {
    T value;
    Bytes(&value, sizeof(T));
    return value;
  }
  void Refill() {
    if (ended_) Fail("is truncated (it ends inside a step)");
    plain_.resize(kChunkBytes);
    position_ = 0;
    stream_.next_out = plain_.data();
    stream_.avail_out = static_cast<uInt>(plain_.size());
    while (stream_.avail_out == plain_.size()) {
      if (stream_.avail_in == 0) {
        file_.read(reinterpret_cast<char*>(input_), sizeof(input_));
        stream_.next_in = input_;
        stream_.avail_in = static_cast<uInt>(file_.gcount());
        if (stream_.avail_in == 0) Fail("is truncated (it was not written to the end)");
      }
      const int status = inflate(&stream_, Z_NO_FLUSH);
      if (status == Z_STREAM_END) {
        ended_ = true;
        break;
      }
      if (status != Z_OK)
        Fail("is corrupt (zlib: " + std::string(stream_.msg ? stream_.msg : "?") + ")");
    }
    plain_.resize(plain_.size() - stream_.avail_out);
    if (plain_.empty()) Fail("is truncated (it ends inside a step)");
  }

  std::string path_;
  std::ifstream file_;
  z_stream stream_{};
  unsigned char input_[kChunkBytes];
  std::vector<unsigned char> plain_;
  size_t position_ = 0;
  bool ended_ = false;
  std::vector<unsigned char> shuffled_;
};

RecordingReader::RecordingReader(const std::string& path)
    : path_(path), decoder_(std::make_unique<Decoder>(path)) {
  Decoder& d = *decoder_;
  header_.oabench_version = d.Text();
  header_.scene_source = d.Text();
  header_.scene_source_absolute = d.Text();
  header_.scene_name = d.Text();
  header_.avoider = d.Text();
  const std::uint32_t parameters = d.U32();
  if (parameters > 4096) d.Fail("is corrupt (" + std::to_string(parameters) + " parameters)");
  for (std::uint32_t k = 0; k < parameters; ++k) {
    std::string name = d.Text();
    header_.parameters.emplace_back(std::move(name), d.F64());
  }
  header_.seed = d.U64();
  header_.motion_law = d.Text();
  header_.slow_down = d.U8() != 0;
  for (double* v : {&header_.control_period_s, &header_.time_limit_s, &header_.max_speed_mps,
                    &header_.max_turn_rate_radps, &header_.security_distance_m,
                    &header_.robot_radius_m, &header_.goal_tolerance_m, &header_.sensor_range_m}) {
    *v = d.F64();
  }
  header_.start_W = d.Vec3();
  header_.goal_W = d.Vec3();
}

RecordingReader::~RecordingReader() = default;

bool RecordingReader::Next(RecordedStep* step) {
  if (footer_) return false;
  Decoder& d = *decoder_;
  const std::uint8_t tag = d.U8();
  if (tag == kTagEnd) {
    RecordingFooter footer;
    footer.outcome = d.Text();
    footer.error = d.Text();
    footer.end_time_s = d.F64();
    footer.end_position_W = d.Vec3();
    footer.steps = static_cast<int>(d.U32());
    footer_ = std::move(footer);
    return false;
  }
  if (tag != kTagStep && tag != kTagThrew) {
    d.Fail("is corrupt (unknown record tag " + std::to_string(tag) + " at step " +
           std::to_string(next_index_) + ")");
  }
  step->index = next_index_++;
  d.Points(&step->points_R);
  step->goal_R = d.Vec3();
  step->time_s = d.F64();
  step->robot.radius_m = d.F64();
  step->robot.max_speed_mps = d.F64();
  step->robot.max_turn_rate_radps = d.F64();
  step->position_W = d.Vec3();
  d.Bytes(step->R_WR.data(), 9 * sizeof(double));
  step->speed_mps = d.F64();
  step->debug.clear();
  step->threw = tag == kTagThrew;
  step->error.clear();
  step->output_speed_mps.reset();
  step->status = AvoiderStatus::kOk;
  if (step->threw) {
    step->error = d.Text();
    return true;
  }
  step->direction_R = d.Vec3();
  const bool has_speed = d.U8() != 0;
  const double speed = d.F64();
  if (has_speed) step->output_speed_mps = speed;
  const std::int32_t status = d.I32();
  if (status < 0 || status >= static_cast<int>(AvoiderStatus::kCount)) {
    d.Fail("is corrupt (status " + std::to_string(status) + ")");
  }
  step->status = static_cast<AvoiderStatus>(status);
  const std::uint32_t fields = d.U32();
  if (fields > 65535) d.Fail("is corrupt (" + std::to_string(fields) + " debug fields)");
  for (std::uint32_t k = 0; k < fields; ++k) {
    const std::uint16_t id = d.U16();
    if (id == debug_names_.size()) {
      debug_names_.push_back(d.Text());
    } else if (id > debug_names_.size()) {
      d.Fail("is corrupt (debug name " + std::to_string(id) + ")");
    }
    step->debug.emplace_back(debug_names_[id], d.F64());
  }
  return true;
}

std::string ResolveRecordingPath(const std::string& file_or_folder) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::exists(file_or_folder, error)) {
    throw InputError("recording '" + file_or_folder + "' does not exist");
  }
  if (!fs::is_directory(file_or_folder, error)) return file_or_folder;
  std::vector<std::string> found;
  for (const fs::directory_entry& entry : fs::directory_iterator(file_or_folder, error)) {
    if (entry.path().extension() == kRecordingExtension) found.push_back(entry.path().string());
  }
  std::sort(found.begin(), found.end());
  if (found.size() == 1) return found[0];
  if (found.empty()) {
    throw InputError("folder '" + file_or_folder + "' holds no recording (*" +
                     std::string(kRecordingExtension) + "; oabench episode --record)");
  }
  std::string list;
  for (const std::string& f : found) list += "\n  " + f;
  throw InputError("folder '" + file_or_folder + "' holds " + std::to_string(found.size()) +
                   " recordings; name one:" + list);
}

}  // namespace oabench
