#pragma once

// The closed generated scenes of issue 6's throughput target for ORM episodes with the full 3 deg
// sensor (floor, ceiling and side walls: every ray hits). suite_throughput_bench runs episodes in
// them, orm_closed_scene_bench replays the ORM's inputs from them; both take them from here.

#include <array>
#include <string>

namespace oabench::bench {

struct ClosedScene {
  const char* generator;
  const char* parameters;
};

inline constexpr std::array<ClosedScene, 3> kClosedScenes = {{
    {"forest", "length=7,width=5,height=3"},
    {"room", "length=7,width=5,boxes=10"},
    {"pillar_maze", "rows=3,columns=3,cell=1.8"},
}};

// gen:NAME:seed=N:PARAMETERS, as `oabench episode` and suites take it.
inline std::string ClosedSceneSource(const ClosedScene& scene, int seed) {
  return std::string("gen:") + scene.generator + ":seed=" + std::to_string(seed) + ":" +
         scene.parameters;
}

}  // namespace oabench::bench
