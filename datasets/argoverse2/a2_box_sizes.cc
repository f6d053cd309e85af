#include "datasets/argoverse2/a2_box_sizes.h"

#include <array>
#include <string_view>

namespace trajbench::argoverse2 {
namespace {

struct NamedBox {
  std::string_view type;
  BoxSize box;
};

constexpr std::array<NamedBox, 6> kBoxes = {{
    {"vehicle", {4.8, 2.0, 1.0}},
    {"bus", {12.0, 2.5, 2.5}},
    {"pedestrian", {0.6, 0.6, 1.7}},
    {"cyclist", {2.0, 0.6, 1.7}},
    {"motorcyclist", {2.0, 0.6, 1.7}},
    {"riderless_bicycle", {2.0, 0.6, 1.0}},
}};

constexpr BoxSize kGenericObstacle = {1.0, 1.0, 1.0};

}  // namespace

BoxSize A2DefaultBoxSize(const std::string& a2_object_type) {
  for (const NamedBox& named : kBoxes) {
    if (named.type == a2_object_type) return named.box;
  }
  return kGenericObstacle;
}

}  // namespace trajbench::argoverse2
