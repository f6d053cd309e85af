#include "datasets/cache/scene_record.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "datasets/cache/column_codec.h"
#include "tests/unit/cache/scene_equality.h"
#include "tests/unit/cache/scene_fixtures.h"
#include "tests/unit/cache/wo_like_scene.h"

namespace trajbench::cache {
namespace {

using testing::FullScene;
using ::testing::HasSubstr;
using testing::MinimalScene;
using testing::SceneInputsEqual;
using testing::ScenesEqual;
using testing::WoLikeScene;

constexpr double kHalfMillimetre = 0.5 * kMapQuantumMetres;

scene::Scene Decoded(const scene::Scene& scene) {
  absl::StatusOr<scene::Scene> decoded = DecodeScene(EncodeScene(scene), "record");
  EXPECT_TRUE(decoded.ok()) << decoded.status();
  return decoded.ok() ? *decoded : scene::Scene{};
}

TEST(SceneRecordTest, FixturesAreValidScenes) {
  EXPECT_TRUE(scene::ValidateScene(FullScene()).ok()) << scene::ValidateScene(FullScene());
  EXPECT_TRUE(scene::ValidateScene(MinimalScene()).ok());
  EXPECT_TRUE(scene::ValidateScene(WoLikeScene(1)).ok());
}

TEST(SceneRecordTest, FullSceneRoundTrips) {
  const scene::Scene scene = FullScene();
  EXPECT_TRUE(ScenesEqual(scene, Decoded(scene), kHalfMillimetre));
}

TEST(SceneRecordTest, EverythingButFullPrecisionMapGeometryIsBitExact) {
  // FullScene's piece control points are computed (-433.1 + 0.25 r), so they are off the 1 mm
  // grid by a few ulps; its polyline points are literals with <= 3 decimals and stay exact.
  scene::Scene scene = FullScene();
  for (scene::MapElement& element : scene.input.map) element.pieces.clear();
  for (scene::MapElement& element : scene.truth.map.signal_lanes) element.pieces.clear();
  EXPECT_TRUE(ScenesEqual(scene, Decoded(scene), 0.0));
}

TEST(SceneRecordTest, MinimalSceneRoundTrips) {
  const scene::Scene scene = MinimalScene();
  const scene::Scene decoded = Decoded(scene);
  EXPECT_TRUE(ScenesEqual(scene, decoded, 0.0));
  EXPECT_TRUE(decoded.input.map.empty());
  EXPECT_TRUE(decoded.truth.map.traffic_lights.empty());
  EXPECT_EQ(decoded.input.agents[0].history_curve.control_points.rows(), 0);
}

TEST(SceneRecordTest, InvalidStepsDecodeAsZero) {
  const scene::Scene decoded = Decoded(FullScene());
  EXPECT_EQ(decoded.input.agents[0].positions(0, 0), 0.0);  // the fixture had NaN there
  EXPECT_EQ(decoded.truth.agents[1].headings[testing::kFixtureFuture - 1], 0.0);
}

TEST(SceneRecordTest, ComparisonHelperDetectsDifferences) {
  const scene::Scene scene = FullScene();
  scene::Scene changed = scene;
  changed.truth.agents[2].positions(1, 1) =
      std::nextafter(changed.truth.agents[2].positions(1, 1), 0.0);
  EXPECT_FALSE(ScenesEqual(scene, changed));
  changed = scene;
  changed.input.map[0].polyline =
      scene::Polyline({{-433.1 + 1e-3, 1355.72}, {-432.08, 1369.91}, {-431.25, 1380.85}});
  EXPECT_FALSE(ScenesEqual(scene, changed, kHalfMillimetre));
  changed = scene;
  changed.truth.map.traffic_lights[3][0].stop_point.reset();
  EXPECT_FALSE(ScenesEqual(scene, changed));
}

TEST(SceneRecordTest, WoLikeSceneRoundTripsWithinTheMapQuantum) {
  const scene::Scene scene = WoLikeScene(3);
  EXPECT_TRUE(ScenesEqual(scene, Decoded(scene), kHalfMillimetre));
}

TEST(SceneRecordTest, WoLikeScenesAreUnder100KilobytesOnAverage) {
  size_t total = 0;
  constexpr int kScenes = 4;
  for (int seed = 0; seed < kScenes; ++seed) total += EncodeScene(WoLikeScene(seed)).size();
  const double average = static_cast<double>(total) / kScenes;
  RecordProperty("average_record_bytes", static_cast<int>(average));
  EXPECT_LT(average, 100.0 * 1024.0);
}

TEST(SceneRecordTest, InputDecodesWithoutTheTruthPart) {
  const scene::Scene scene = FullScene();
  const std::string record = EncodeScene(scene);
  const absl::StatusOr<RecordPrefix> prefix = ParseRecordPrefix(record, "r");
  ASSERT_TRUE(prefix.ok());
  EXPECT_EQ(record.size(), kRecordPrefixSize + prefix->input_size + prefix->truth_size);
  const absl::StatusOr<scene::SceneInput> input = DecodeSceneInputOfRecord(
      std::string_view(record).substr(0, kRecordPrefixSize + prefix->input_size), "r");
  ASSERT_TRUE(input.ok()) << input.status();
  EXPECT_TRUE(SceneInputsEqual(scene.input, *input, kHalfMillimetre));
}

TEST(SceneRecordTest, EveryFlippedByteIsDetected) {
  const std::string record = EncodeScene(FullScene());
  for (size_t i = 0; i < record.size(); ++i) {
    std::string corrupted = record;
    corrupted[i] = static_cast<char>(corrupted[i] ^ 0x10);
    const absl::StatusOr<scene::Scene> decoded = DecodeScene(corrupted, "cache 'f' scene 4");
    ASSERT_FALSE(decoded.ok()) << "flipped byte " << i;
    EXPECT_EQ(decoded.status().code(), absl::StatusCode::kDataLoss);
    EXPECT_THAT(decoded.status().message(), HasSubstr("cache 'f' scene 4"));
  }
}

TEST(SceneRecordTest, ChecksumErrorsNameThePart) {
  const std::string record = EncodeScene(FullScene());
  std::string corrupted = record;
  corrupted.back() = static_cast<char>(corrupted.back() ^ 1);  // inside the truth part
  const absl::StatusOr<scene::Scene> decoded = DecodeScene(corrupted, "s");
  ASSERT_FALSE(decoded.ok());
  EXPECT_THAT(decoded.status().message(), HasSubstr("s truth: checksum mismatch"));
  // The input alone is still readable.
  EXPECT_TRUE(DecodeSceneInputOfRecord(corrupted, "s").ok());
}

TEST(SceneRecordTest, EveryTruncationIsDetected) {
  const std::string record = EncodeScene(FullScene());
  for (size_t size = 0; size < record.size(); ++size) {
    const absl::StatusOr<scene::Scene> decoded =
        DecodeScene(std::string_view(record).substr(0, size), "t");
    ASSERT_FALSE(decoded.ok()) << "size " << size;
    EXPECT_EQ(decoded.status().code(), absl::StatusCode::kDataLoss);
  }
  EXPECT_FALSE(DecodeScene(record + "x", "t").ok());
}

}  // namespace
}  // namespace trajbench::cache
