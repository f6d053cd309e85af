// Default box sizes of A2 agents. A2 stores no extents; interaction metrics (collisions, overlap,
// distance to road edge) need one, so every A2 object_type gets a fixed box (metres).
//
// Values (thesis notes, from the public code): vehicle 4.8 x 2.0 x 1.0, bus 12.0 x 2.5 x 2.5,
// pedestrian 0.6 x 0.6 x 1.7, cyclist 2.0 x 0.6 x 1.7. Chosen here: motorcyclist takes the
// cyclist's box (a two-wheeler with rider); riderless_bicycle takes the cyclist footprint 2.0 x 0.6
// with a bicycle's height 1.0; static, background, construction, unknown and any other string take
// a generic 1.0 x 1.0 x 1.0 obstacle.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_BOX_SIZES_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_BOX_SIZES_H_

#include <string>

namespace trajbench::argoverse2 {

struct BoxSize {
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
};

// The default box of an A2 object_type string (verbatim, e.g. "vehicle").
BoxSize A2DefaultBoxSize(const std::string& a2_object_type);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_BOX_SIZES_H_
