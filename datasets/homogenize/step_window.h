// The protocol's time split (thesis 4.3): 10 Hz, a history of num_history_steps native steps
// 0 .. num_history_steps - 1 for both datasets (the new current step is the last of them: A2's
// native current step 49 stays, a WO scene of 91 steps is re-split at native step 49), then a
// future of the next horizon steps (default: A2 60, WO 41, which is all a full scene has).
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_STEP_WINDOW_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_STEP_WINDOW_H_

#include <optional>
#include <string>

#include "datasets/scene/dataset_id.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::homogenize {

inline constexpr double kProtocolStepSeconds = 0.1;
// The largest |dt - 0.1 s| accepted for the mean step of the window.
inline constexpr double kStepToleranceSeconds = 0.01;

struct StepWindow {
  int num_history_steps = 0;  // native steps 0 .. current_step
  int current_step = 0;       // num_history_steps - 1
  int num_future_steps = 0;   // native steps current_step + 1 .. current_step + num_future_steps
  double dt = kProtocolStepSeconds;  // mean step over the window [s]
  int num_steps() const { return num_history_steps + num_future_steps; }
};

// The future length when the options give none: A2 60, WO 41.
int DefaultHorizonSteps(scene::DatasetId dataset);

struct StepWindowChoice {
  std::optional<StepWindow> window;
  std::string drop_reason;  // "too_few_steps" or "not_10hz" when window is nullopt
};

// The window of num_history_steps (>= 1) history and horizon_steps (>= 1) future steps of a
// scene that passed ValidateRawScene. Drops a scene with fewer than num_history_steps +
// horizon_steps timestamps ("too_few_steps") or whose mean step over the window is off 0.1 s by
// more than kStepToleranceSeconds ("not_10hz").
StepWindowChoice ChooseStepWindow(const scene::RawScene& raw, int num_history_steps,
                                  int horizon_steps);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_STEP_WINDOW_H_
