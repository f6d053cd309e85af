#include "server/rpc/suite_message.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "server/eval/eval_options.h"
#include "server/wire/scene_codec.h"

namespace trajbench::rpc {

void FillSuiteMessage(const suites::SuiteConfig& suite, int64_t scenes_id, int64_t scenes_ood,
                      trajbench::v1::Suite& out) {
  out.set_name(suite.name);
  out.set_description(suite.description);
  out.set_task(wire::EncodeTask(suite.task));
  out.set_horizon_steps(suite.horizon_steps);
  out.set_id_split(suite.id.name);
  out.set_ood_split(suite.has_ood() ? suite.ood.name : "");
  out.set_headline_metric(absl::StrCat(suite.headline_scope, ".", suite.headline_metric));
  out.set_order(suite.ascending ? "asc" : "desc");
  for (const std::string& metric : suite.metrics) out.add_metrics(metric);
  for (const eval::SubsetKind subset : suite.subsets) out.add_subsets(eval::SubsetKindName(subset));
  out.set_num_modes(suite.num_modes);
  out.set_scenes_id(static_cast<int32_t>(scenes_id));
  out.set_scenes_ood(static_cast<int32_t>(scenes_ood));
}

}  // namespace trajbench::rpc
