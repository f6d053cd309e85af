#include "datasets/argoverse2/a2_box_sizes.h"

#include <gtest/gtest.h>

namespace trajbench::argoverse2 {
namespace {

void ExpectBox(const std::string& type, double length, double width, double height) {
  const BoxSize box = A2DefaultBoxSize(type);
  EXPECT_DOUBLE_EQ(box.length, length) << type;
  EXPECT_DOUBLE_EQ(box.width, width) << type;
  EXPECT_DOUBLE_EQ(box.height, height) << type;
}

// The four values of the thesis notes.
TEST(A2DefaultBoxSizeTest, ThesisValues) {
  ExpectBox("vehicle", 4.8, 2.0, 1.0);
  ExpectBox("bus", 12.0, 2.5, 2.5);
  ExpectBox("pedestrian", 0.6, 0.6, 1.7);
  ExpectBox("cyclist", 2.0, 0.6, 1.7);
}

TEST(A2DefaultBoxSizeTest, ChosenValues) {
  ExpectBox("motorcyclist", 2.0, 0.6, 1.7);
  ExpectBox("riderless_bicycle", 2.0, 0.6, 1.0);
  for (const char* type : {"static", "background", "construction", "unknown", "", "Vehicle"}) {
    ExpectBox(type, 1.0, 1.0, 1.0);
  }
}

}  // namespace
}  // namespace trajbench::argoverse2
