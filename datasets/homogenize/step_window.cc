#include "datasets/homogenize/step_window.h"

#include <cmath>
#include <cstdint>

namespace trajbench::homogenize {

int DefaultHorizonSteps(scene::DatasetId dataset) {
  return dataset == scene::DatasetId::kWaymo ? 41 : 60;
}

StepWindowChoice ChooseStepWindow(const scene::RawScene& raw, int num_history_steps,
                                  int horizon_steps) {
  StepWindowChoice choice;
  if (static_cast<int64_t>(raw.timestamps_seconds.size()) <
      int64_t{num_history_steps} + int64_t{horizon_steps}) {
    choice.drop_reason = "too_few_steps";
    return choice;
  }
  const int num_steps = num_history_steps + horizon_steps;
  StepWindow window;
  window.num_history_steps = num_history_steps;
  window.current_step = num_history_steps - 1;
  window.num_future_steps = horizon_steps;
  window.dt = (raw.timestamps_seconds[num_steps - 1] - raw.timestamps_seconds[0]) / (num_steps - 1);
  if (std::abs(window.dt - kProtocolStepSeconds) > kStepToleranceSeconds) {
    choice.drop_reason = "not_10hz";
    return choice;
  }
  choice.window = window;
  return choice;
}

}  // namespace trajbench::homogenize
