#include "server/plugin_host/scene_view.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "tests/unit/plugin_host/test_scene.h"

namespace trajbench::plugin_host {
namespace {

using ::testing::HasSubstr;

// Expected values follow from the construction documented in test_scene.h.
TEST(SceneViewTest, RoundTripKeepsValuesAtKnownIndices) {
  std::vector<uint8_t> flat;
  ASSERT_TRUE(FlattenScene(MakeTestScene(), &flat).ok());
  // Copy to another address, as a worker sees it.
  std::vector<uint64_t> moved((flat.size() + 7) / 8);
  std::memcpy(moved.data(), flat.data(), flat.size());
  trajbench_scene_input view;
  ASSERT_TRUE(
      ViewFlatScene({reinterpret_cast<const uint8_t*>(moved.data()), flat.size()}, &view).ok());
  EXPECT_STREQ(view.scene_id, "scene-abc");
  EXPECT_EQ(view.source_dataset, TRAJBENCH_DATASET_WAYMO);
  EXPECT_EQ(view.num_agents, 3);
  EXPECT_EQ(view.num_history_steps, 5);
  // Agent 2, step 3: element (a * H + t) = 13; position (2 + 3, 4 - 3).
  EXPECT_EQ(view.positions[2 * 13], 5.0);
  EXPECT_EQ(view.positions[2 * 13 + 1], 1.0);
  EXPECT_EQ(view.velocities[2 * 13], 3.0);
  EXPECT_DOUBLE_EQ(view.headings[13], 0.2);
  EXPECT_EQ(view.valid[10], 0);  // agent 2, step 0
  EXPECT_EQ(view.valid[11], 1);
  EXPECT_EQ(view.agent_types[1], TRAJBENCH_AGENT_PEDESTRIAN);
  EXPECT_EQ(view.agent_ids[2], 12);
  EXPECT_EQ(view.history_curve_degree, 5);
  EXPECT_EQ(view.history_curve_present[1], 1);
  EXPECT_EQ(view.history_curve_present[2], 0);
  // Agent 1, control point 4: index (1 * 6 + 4) * 2 -> (4, 14).
  EXPECT_EQ(view.history_control_points[20], 4.0);
  EXPECT_EQ(view.history_control_points[21], 14.0);
  EXPECT_EQ(view.history_curve_interval[2], -0.4);
  EXPECT_EQ(view.history_control_points[2 * 6 * 2 + 3], 0.0);  // agent 2: zeros
  EXPECT_EQ(view.num_targets, 2);
  EXPECT_EQ(view.target_agents[1], 1);
  EXPECT_EQ(view.num_map_elements, 2);
  EXPECT_EQ(view.map_ids[1], 101);
  EXPECT_EQ(view.map_types[0], TRAJBENCH_MAP_BUS_LANE);
  EXPECT_EQ(view.map_point_offsets[1], 3);
  EXPECT_EQ(view.map_point_offsets[2], 5);
  EXPECT_EQ(view.map_points[2 * 4 + 1], 7.0);  // point 4 = (6, 7)
  EXPECT_EQ(view.map_piece_degree, 3);
  EXPECT_EQ(view.map_piece_offsets[2], 2);
  EXPECT_EQ(view.map_piece_intervals[3], 2.0);                 // piece 1: [1, 2]
  EXPECT_EQ(view.map_piece_control_points[(4 + 2) * 2], 102);  // piece 1, point 2: (102, -2)
}

TEST(SceneViewTest, TruncatedBufferIsRejected) {
  std::vector<uint8_t> flat;
  ASSERT_TRUE(FlattenScene(MakeTestScene(), &flat).ok());
  trajbench_scene_input view;
  for (size_t size : {size_t{0}, size_t{16}, flat.size() / 2, flat.size() - 8}) {
    EXPECT_EQ(ViewFlatScene({flat.data(), size}, &view).code(), absl::StatusCode::kInvalidArgument)
        << size;
  }
}

TEST(SceneViewTest, CorruptedHeaderIsRejected) {
  std::vector<uint8_t> flat;
  ASSERT_TRUE(FlattenScene(MakeTestScene(), &flat).ok());
  trajbench_scene_input view;
  auto corrupt = [&](auto edit) {
    std::vector<uint8_t> copy = flat;
    FlatSceneHeader header;
    std::memcpy(&header, copy.data(), sizeof(header));
    edit(header);
    std::memcpy(copy.data(), &header, sizeof(header));
    return ViewFlatScene(copy, &view);
  };
  EXPECT_THAT(
      corrupt([](FlatSceneHeader& h) { h.section_offset[kMapPointsSection] = 1 << 30; }).message(),
      HasSubstr("outside"));
  EXPECT_FALSE(corrupt([](FlatSceneHeader& h) { h.section_offset[kPositionsSection] += 4; }).ok());
  EXPECT_FALSE(corrupt([](FlatSceneHeader& h) { h.num_agents = 4; }).ok());
  EXPECT_FALSE(corrupt([](FlatSceneHeader& h) { h.num_agents = -1; }).ok());
  EXPECT_FALSE(corrupt([](FlatSceneHeader& h) { h.magic = 0; }).ok());
  EXPECT_FALSE(corrupt([](FlatSceneHeader& h) { h.total_bytes += 8; }).ok());
  // Offsets arrays and targets inside the data are checked as well.
  std::vector<uint8_t> copy = flat;
  FlatSceneHeader header;
  std::memcpy(&header, copy.data(), sizeof(header));
  const int32_t bad = 7;
  std::memcpy(copy.data() + header.section_offset[kMapPointOffsetsSection] + 4, &bad, 4);
  EXPECT_THAT(ViewFlatScene(copy, &view).message(), HasSubstr("map point offsets"));
  copy = flat;
  std::memcpy(copy.data() + header.section_offset[kTargetsSection], &bad, 4);
  EXPECT_THAT(ViewFlatScene(copy, &view).message(), HasSubstr("target"));
}

TEST(SceneViewTest, WrongCurveDegreesAreRejectedWithTheirPlace) {
  std::vector<uint8_t> flat;
  scene::SceneInput input = MakeTestScene();
  input.agents[1].history_curve.control_points.resize(4, 2);
  absl::Status status = FlattenScene(input, &flat);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("scene 'scene-abc', agent 1 (id 11)"));
  input = MakeTestScene();
  input.map[0].pieces[1].control_points.resize(6, 2);
  status = FlattenScene(input, &flat);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("map element 100"));
}

}  // namespace
}  // namespace trajbench::plugin_host
