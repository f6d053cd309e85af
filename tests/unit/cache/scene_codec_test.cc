#include "datasets/cache/scene_codec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "datasets/cache/column_codec.h"
#include "datasets/cache/wire.h"
#include "tests/unit/cache/scene_equality.h"
#include "tests/unit/cache/scene_fixtures.h"

namespace trajbench::cache {
namespace {

using testing::FullScene;
using ::testing::HasSubstr;

TEST(SceneCodecTest, HalvesRoundTripSeparately) {
  const scene::Scene scene = FullScene();
  const absl::StatusOr<scene::SceneInput> input =
      DecodeSceneInput(EncodeSceneInput(scene.input), "input");
  ASSERT_TRUE(input.ok()) << input.status();
  const absl::StatusOr<scene::SceneTruth> truth =
      DecodeSceneTruth(EncodeSceneTruth(scene.truth), "truth");
  ASSERT_TRUE(truth.ok()) << truth.status();
  EXPECT_TRUE(testing::ScenesEqual(scene, scene::Scene{*input, *truth}, 0.5 * kMapQuantumMetres));
}

// Corrupted payload bytes (as if a CRC had been defeated) must never crash or read out of
// bounds; under the sanitizer build this also checks the memory accesses.
TEST(SceneCodecTest, FlippedPayloadBytesNeverCrash) {
  const scene::Scene scene = FullScene();
  for (const std::string& bytes : {EncodeSceneInput(scene.input), EncodeSceneTruth(scene.truth)}) {
    for (size_t i = 0; i < bytes.size(); ++i) {
      for (const uint8_t mask : {0x01, 0x80, 0xff}) {
        std::string corrupted = bytes;
        corrupted[i] = static_cast<char>(corrupted[i] ^ mask);
        const absl::StatusOr<scene::SceneInput> input = DecodeSceneInput(corrupted, "x");
        const absl::StatusOr<scene::SceneTruth> truth = DecodeSceneTruth(corrupted, "x");
        EXPECT_TRUE(input.ok() || input.status().code() == absl::StatusCode::kDataLoss);
        EXPECT_TRUE(truth.ok() || truth.status().code() == absl::StatusCode::kDataLoss);
      }
    }
  }
}

TEST(SceneCodecTest, TruncatedPayloadsFail) {
  const scene::Scene scene = FullScene();
  const std::string input = EncodeSceneInput(scene.input);
  for (size_t size = 0; size < input.size(); ++size) {
    EXPECT_FALSE(DecodeSceneInput(std::string_view(input).substr(0, size), "x").ok()) << size;
  }
  const std::string truth = EncodeSceneTruth(scene.truth);
  for (size_t size = 0; size < truth.size(); ++size) {
    EXPECT_FALSE(DecodeSceneTruth(std::string_view(truth).substr(0, size), "x").ok()) << size;
  }
}

TEST(SceneCodecTest, AbsurdAgentCountFailsBeforeAllocating) {
  std::string bytes;
  WireWriter out(&bytes);
  out.PutString("s");
  out.PutU8(0);
  out.PutDouble(0.1);
  out.PutSignedVarint(49);
  out.PutSignedVarint(50);
  out.PutVarint(uint64_t{1} << 40);  // agent count
  bytes += std::string(64, '\0');
  const absl::StatusOr<scene::SceneInput> input = DecodeSceneInput(bytes, "cache 'c' scene 9");
  ASSERT_FALSE(input.ok());
  EXPECT_EQ(input.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(input.status().message(), HasSubstr("cache 'c' scene 9"));
  EXPECT_THAT(input.status().message(), HasSubstr("agent count"));
}

TEST(SceneCodecTest, AbsurdStepCountFails) {
  std::string bytes;
  WireWriter out(&bytes);
  out.PutSignedVarint(int64_t{1} << 30);  // num_future_steps
  out.PutVarint(0);
  const absl::StatusOr<scene::SceneTruth> truth = DecodeSceneTruth(bytes, "t");
  ASSERT_FALSE(truth.ok());
  EXPECT_THAT(truth.status().message(), HasSubstr("future steps"));
}

TEST(SceneCodecTest, UnknownEnumValuesFail) {
  scene::SceneInput input = FullScene().input;
  std::string bytes = EncodeSceneInput(input);
  // The source byte follows the scene id (one length byte plus the id).
  bytes[1 + input.scene_id.size()] = 7;
  const absl::StatusOr<scene::SceneInput> decoded = DecodeSceneInput(bytes, "x");
  ASSERT_FALSE(decoded.ok());
  EXPECT_THAT(decoded.status().message(), HasSubstr("unknown dataset 7"));
}

TEST(SceneCodecTest, CheckEncodableRejectsOversizedPieces) {
  scene::Scene scene = FullScene();
  EXPECT_TRUE(CheckEncodable(scene).ok());
  scene.truth.map.road_edges[0].pieces.resize(1);
  scene.truth.map.road_edges[0].pieces[0].control_points =
      scene::ControlPoints::Zero(kMaxControlPoints + 1, 2);
  const absl::Status status = CheckEncodable(scene);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("road edges element 0 piece 0"));
}

}  // namespace
}  // namespace trajbench::cache
