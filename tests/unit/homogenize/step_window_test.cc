#include "datasets/homogenize/step_window.h"

#include <gtest/gtest.h>

#include <limits>

#include "tests/unit/homogenize/raw_scene_builder.h"

namespace trajbench::homogenize {
namespace {

using builder::MakeScene;

TEST(StepWindowTest, DefaultHorizonsAreWhatAFullSceneHasAfterFiftySteps) {
  EXPECT_EQ(DefaultHorizonSteps(scene::DatasetId::kArgoverse2), 110 - 50);
  EXPECT_EQ(DefaultHorizonSteps(scene::DatasetId::kWaymo), 91 - 50);
}

TEST(StepWindowTest, WaymoIsResplitAtNativeStepFortyNine) {
  const scene::RawScene raw = MakeScene(scene::DatasetId::kWaymo);
  const StepWindowChoice choice = ChooseStepWindow(raw, 50, 41);
  ASSERT_TRUE(choice.window.has_value()) << choice.drop_reason;
  EXPECT_EQ(choice.window->num_history_steps, 50);
  EXPECT_EQ(choice.window->current_step, 49);
  EXPECT_EQ(choice.window->num_future_steps, 41);
  EXPECT_EQ(choice.window->num_steps(), 91);
  EXPECT_NEAR(choice.window->dt, 0.1, 1e-12);
}

TEST(StepWindowTest, ShortScenesAreDropped) {
  const scene::RawScene raw = MakeScene(scene::DatasetId::kWaymo);
  const StepWindowChoice choice = ChooseStepWindow(raw, 50, 42);
  EXPECT_FALSE(choice.window.has_value());
  EXPECT_EQ(choice.drop_reason, "too_few_steps");
}

TEST(StepWindowTest, HugeLengthsAreTooFewStepsNotAnOverflow) {
  const scene::RawScene raw = MakeScene(scene::DatasetId::kArgoverse2);
  const StepWindowChoice choice = ChooseStepWindow(raw, 50, std::numeric_limits<int>::max());
  EXPECT_FALSE(choice.window.has_value());
  EXPECT_EQ(choice.drop_reason, "too_few_steps");
}

TEST(StepWindowTest, ScenesNotAtTenHertzAreDropped) {
  scene::RawScene raw = MakeScene(scene::DatasetId::kArgoverse2);
  for (size_t k = 0; k < raw.timestamps_seconds.size(); ++k) raw.timestamps_seconds[k] = 0.2 * k;
  const StepWindowChoice choice = ChooseStepWindow(raw, 50, 60);
  EXPECT_FALSE(choice.window.has_value());
  EXPECT_EQ(choice.drop_reason, "not_10hz");
}

TEST(StepWindowTest, DtIsTheMeanStepOfTheWindow) {
  scene::RawScene raw = MakeScene(scene::DatasetId::kArgoverse2, 0.0);
  // Steps of 0.105 s: inside the tolerance, and the mean over 11 steps is exactly that.
  for (size_t k = 0; k < raw.timestamps_seconds.size(); ++k) raw.timestamps_seconds[k] = 0.105 * k;
  const StepWindowChoice choice = ChooseStepWindow(raw, 6, 6);
  ASSERT_TRUE(choice.window.has_value()) << choice.drop_reason;
  EXPECT_EQ(choice.window->current_step, 5);
  EXPECT_NEAR(choice.window->dt, 0.105, 1e-12);
}

}  // namespace
}  // namespace trajbench::homogenize
