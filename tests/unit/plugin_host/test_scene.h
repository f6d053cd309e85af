// A small hand-built SceneInput for the plugin host tests: 3 agents x 5 history steps (dt 0.1 s),
// agent i has id 10 + i, position at step t = (i + t, 2 i - t), velocity (1 + i, -1), heading
// 0.1 i, all steps valid except agent 2 step 0; agents 0 and 1 have history curves with control
// point k = (k, 10 + k) over [-0.4, 0]; targets {0, 1}; two map elements (ids 100, 101) of 3 and 2
// points, element 100 with two degree-3 pieces, element 101 with none.
#ifndef TRAJBENCH_TESTS_UNIT_PLUGIN_HOST_TEST_SCENE_H_
#define TRAJBENCH_TESTS_UNIT_PLUGIN_HOST_TEST_SCENE_H_

#include <string>

#include "datasets/scene/scene.h"

namespace trajbench::plugin_host {

inline scene::SceneInput MakeTestScene(const std::string& id = "scene-abc") {
  scene::SceneInput input;
  input.scene_id = id;
  input.source = scene::DatasetId::kWaymo;
  input.dt = 0.1;
  input.current_step = 10;
  input.num_history_steps = 5;
  for (int i = 0; i < 3; ++i) {
    scene::AgentHistory agent;
    agent.id = 10 + i;
    agent.type = i == 1 ? scene::AgentType::kPedestrian : scene::AgentType::kVehicle;
    agent.positions.resize(5, 2);
    agent.velocities.resize(5, 2);
    agent.headings.resize(5);
    agent.valid.resize(5);
    for (int t = 0; t < 5; ++t) {
      agent.positions(t, 0) = i + t;
      agent.positions(t, 1) = 2 * i - t;
      agent.velocities(t, 0) = 1 + i;
      agent.velocities(t, 1) = -1;
      agent.headings(t) = 0.1 * i;
      agent.valid(t) = !(i == 2 && t == 0);
    }
    if (i < 2) {
      agent.history_curve.control_points.resize(6, 2);
      for (int k = 0; k < 6; ++k) {
        agent.history_curve.control_points(k, 0) = k;
        agent.history_curve.control_points(k, 1) = 10 + k;
      }
      agent.history_curve.s0 = -0.4;
      agent.history_curve.s1 = 0.0;
    }
    input.agents.push_back(agent);
  }
  input.target_agents = {0, 1};
  scene::MapElement lane;
  lane.id = 100;
  lane.type = scene::MapElementType::kBusLane;
  lane.polyline = scene::Polyline({{0, 0}, {1, 0}, {2, 1}});
  for (int p = 0; p < 2; ++p) {
    scene::BernsteinPiece piece;
    piece.control_points.resize(4, 2);
    for (int k = 0; k < 4; ++k) {
      piece.control_points(k, 0) = 100 * p + k;
      piece.control_points(k, 1) = -k;
    }
    piece.s0 = p;
    piece.s1 = p + 1.0;
    lane.pieces.push_back(piece);
  }
  input.map.push_back(lane);
  scene::MapElement crosswalk;
  crosswalk.id = 101;
  crosswalk.type = scene::MapElementType::kCrosswalk;
  crosswalk.polyline = scene::Polyline({{5, 5}, {6, 7}});
  input.map.push_back(crosswalk);
  return input;
}

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_TESTS_UNIT_PLUGIN_HOST_TEST_SCENE_H_
