// The homogenized agent type of an A2 object_type string: the dynamic types vehicle, pedestrian,
// cyclist, motorcyclist and bus map to the member of the same name; the static types static,
// background, construction and riderless_bicycle map to kStatic; unknown and any other string map
// to kUnknown.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_AGENT_TYPE_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_AGENT_TYPE_H_

#include <string>

#include "datasets/scene/agent_type.h"

namespace trajbench::argoverse2 {

scene::AgentType A2AgentType(const std::string& a2_object_type);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_AGENT_TYPE_H_
