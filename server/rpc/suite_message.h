// A configured suite as the service reports it (trajbench.v1.Suite), with the scene counts of its
// splits; an ID-only suite has an empty ood_split and no OoD scenes.
#ifndef TRAJBENCH_SERVER_RPC_SUITE_MESSAGE_H_
#define TRAJBENCH_SERVER_RPC_SUITE_MESSAGE_H_

#include <cstdint>

#include "server/suites/suite_config.h"
#include "trajbench/v1/results.pb.h"

namespace trajbench::rpc {

void FillSuiteMessage(const suites::SuiteConfig& suite, int64_t scenes_id, int64_t scenes_ood,
                      trajbench::v1::Suite& out);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_SUITE_MESSAGE_H_
