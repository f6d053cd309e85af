#include "server/metrics/marginal/top_modes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace trajbench::metrics {
namespace {

using ::testing::ElementsAre;

std::vector<int> Top(const std::vector<double>& probabilities, int k) {
  std::vector<int> selected(static_cast<size_t>(k), -1);
  selected.resize(static_cast<size_t>(SelectTopModes(probabilities, selected)));
  return selected;
}

TEST(SelectTopModes, OrdersUnsortedProbabilitiesDecreasing) {
  // Modes by probability: 3 (0.4), 1 (0.3), 5 (0.15), 0 (0.1), 4 (0.04), 2 (0.01).
  EXPECT_THAT(Top({0.1, 0.3, 0.01, 0.4, 0.04, 0.15}, 6), ElementsAre(3, 1, 5, 0, 4, 2));
}

TEST(SelectTopModes, KeepsOnlyTheKMostProbable) {
  // 8 modes, k = 6: the two least probable (modes 6 at 0.01 and 2 at 0.02) are dropped.
  EXPECT_THAT(Top({0.1, 0.2, 0.02, 0.15, 0.12, 0.25, 0.01, 0.15}, 6),
              ElementsAre(5, 1, 3, 7, 4, 0));
  EXPECT_THAT(Top({0.1, 0.2, 0.02, 0.15, 0.12, 0.25, 0.01, 0.15}, 1), ElementsAre(5));
}

TEST(SelectTopModes, TiesKeepTheLowerIndexFirst) {
  // All equal: the stable order is the input order, and k = 3 keeps modes 0, 1, 2.
  EXPECT_THAT(Top({0.25, 0.25, 0.25, 0.25}, 3), ElementsAre(0, 1, 2));
  // A tie between modes 1 and 3 (0.3) behind mode 2 (0.4).
  EXPECT_THAT(Top({0.0, 0.3, 0.4, 0.3}, 4), ElementsAre(2, 1, 3, 0));
}

TEST(SelectTopModes, FewerModesThanKKeepsAll) {
  EXPECT_THAT(Top({0.3, 0.7}, 6), ElementsAre(1, 0));
}

TEST(SelectTopModes, ZeroCapacitySelectsNothing) { EXPECT_TRUE(Top({0.5, 0.5}, 0).empty()); }

TEST(RenormaliseSelected, DividesByTheSumOfTheKept) {
  // Kept modes 1 (0.3) and 3 (0.1) of 4: sum 0.4 -> 0.75, 0.25.
  const std::vector<double> probabilities = {0.5, 0.3, 0.1, 0.1};
  const std::array<int, 2> selected = {1, 3};
  std::array<double, 2> renormalised{};
  RenormaliseSelected(probabilities, selected, renormalised);
  EXPECT_NEAR(renormalised[0], 0.75, 1e-12);
  EXPECT_NEAR(renormalised[1], 0.25, 1e-12);
}

TEST(RenormaliseSelected, ZeroSumBecomesUniform) {
  const std::vector<double> probabilities = {1.0, 0.0, 0.0, 0.0};
  const std::array<int, 3> selected = {1, 2, 3};
  std::array<double, 3> renormalised{};
  RenormaliseSelected(probabilities, selected, renormalised);
  EXPECT_THAT(renormalised, ElementsAre(1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0));
}

}  // namespace
}  // namespace trajbench::metrics
