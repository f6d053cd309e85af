#include "server/metrics/realism/realism_config.h"

#include <gtest/gtest.h>

namespace trajbench::metrics {
namespace {

void ExpectHistogram(const HistogramEstimator& histogram, float min, float max, int bins) {
  EXPECT_EQ(histogram.min, min);
  EXPECT_EQ(histogram.max, max);
  EXPECT_EQ(histogram.bins, bins);
  EXPECT_EQ(histogram.additive_smoothing, 0.1f);
  EXPECT_TRUE(histogram.independent_timesteps);
}

// Expected values: the configs table of reference/waymo.md section 4.
TEST(RealismConfigTest, Challenge2023) {
  const absl::StatusOr<RealismConfig> config = RealismConfigByName("2023");
  ASSERT_TRUE(config.ok()) << config.status();
  EXPECT_EQ(config->name, "2023");
  ExpectHistogram(config->linear_speed, 0.0f, 35.0f, 10);
  ExpectHistogram(config->linear_acceleration, -15.0f, 15.0f, 10);
  ExpectHistogram(config->angular_speed, -31.5f, 31.5f, 10);
  ExpectHistogram(config->angular_acceleration, -31.5f, 31.5f, 10);
  ExpectHistogram(config->distance_to_nearest_object, -5.0f, 40.0f, 10);
  ExpectHistogram(config->time_to_collision, 0.0f, 5.0f, 10);
  ExpectHistogram(config->distance_to_road_edge, -20.0f, 40.0f, 10);
  EXPECT_EQ(config->linear_speed_weight, 0.09f);
  EXPECT_EQ(config->linear_acceleration_weight, 0.09f);
  EXPECT_EQ(config->angular_speed_weight, 0.09f);
  EXPECT_EQ(config->angular_acceleration_weight, 0.09f);
  EXPECT_EQ(config->distance_to_nearest_object_weight, 0.09f);
  EXPECT_EQ(config->collision_indication_weight, 0.18f);
  EXPECT_EQ(config->time_to_collision_weight, 0.09f);
  EXPECT_EQ(config->distance_to_road_edge_weight, 0.09f);
  EXPECT_EQ(config->offroad_indication_weight, 0.18f);
  EXPECT_EQ(config->traffic_light_violation_weight, 0.0f);
  EXPECT_EQ(config->collision_indication.additive_smoothing, 0.001f);
}

TEST(RealismConfigTest, Challenge2024) {
  const absl::StatusOr<RealismConfig> config = RealismConfigByName("2024");
  ASSERT_TRUE(config.ok()) << config.status();
  ExpectHistogram(config->linear_speed, 0.0f, 25.0f, 10);
  ExpectHistogram(config->linear_acceleration, -12.0f, 12.0f, 11);
  ExpectHistogram(config->angular_speed, -0.628f, 0.628f, 11);
  ExpectHistogram(config->angular_acceleration, -3.14f, 3.14f, 11);
  ExpectHistogram(config->distance_to_nearest_object, -5.0f, 40.0f, 10);
  ExpectHistogram(config->time_to_collision, 0.0f, 5.0f, 10);
  ExpectHistogram(config->distance_to_road_edge, -20.0f, 40.0f, 10);
  EXPECT_EQ(config->linear_speed_weight, 0.05f);
  EXPECT_EQ(config->linear_acceleration_weight, 0.05f);
  EXPECT_EQ(config->angular_speed_weight, 0.05f);
  EXPECT_EQ(config->angular_acceleration_weight, 0.05f);
  EXPECT_EQ(config->distance_to_nearest_object_weight, 0.10f);
  EXPECT_EQ(config->collision_indication_weight, 0.25f);
  EXPECT_EQ(config->time_to_collision_weight, 0.10f);
  EXPECT_EQ(config->distance_to_road_edge_weight, 0.10f);
  EXPECT_EQ(config->offroad_indication_weight, 0.25f);
  EXPECT_EQ(config->traffic_light_violation_weight, 0.0f);
  // The weights of the 2024 challenge sum to 1.
  const float sum = config->linear_speed_weight + config->linear_acceleration_weight +
                    config->angular_speed_weight + config->angular_acceleration_weight +
                    config->distance_to_nearest_object_weight +
                    config->collision_indication_weight + config->time_to_collision_weight +
                    config->distance_to_road_edge_weight + config->offroad_indication_weight +
                    config->traffic_light_violation_weight;
  EXPECT_NEAR(sum, 1.0f, 1e-6f);
}

TEST(RealismConfigTest, Challenge2025DiffersFrom2024InTheMapWeights) {
  const absl::StatusOr<RealismConfig> config = RealismConfigByName("2025");
  ASSERT_TRUE(config.ok()) << config.status();
  ExpectHistogram(config->linear_acceleration, -12.0f, 12.0f, 11);
  ExpectHistogram(config->distance_to_road_edge, -20.0f, 40.0f, 10);
  EXPECT_EQ(config->linear_speed_weight, 0.05f);
  EXPECT_EQ(config->collision_indication_weight, 0.25f);
  EXPECT_EQ(config->offroad_indication_weight, 0.25f);
  EXPECT_EQ(config->distance_to_road_edge_weight, 0.05f);
  EXPECT_EQ(config->traffic_light_violation_weight, 0.05f);
}

TEST(RealismConfigTest, UnknownNameIsNotFoundAndListsTheKnownOnes) {
  const absl::StatusOr<RealismConfig> config = RealismConfigByName("2022");
  EXPECT_EQ(config.status().code(), absl::StatusCode::kNotFound);
  EXPECT_NE(config.status().message().find("2023, 2024, 2025"), std::string_view::npos)
      << config.status();
  EXPECT_EQ(RealismConfigNames(), (std::vector<std::string>{"2023", "2024", "2025"}));
}

}  // namespace
}  // namespace trajbench::metrics
