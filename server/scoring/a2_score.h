// The A2 branch of `trajbench score` (score_pipeline.h): A2 submission parquet files
// (datasets/argoverse2/a2_submission.h) against A2 scenario directories, in the native protocol
// (history steps 0..49, 60 future steps).
//
// The truth directories (datasets/scene/raw_sources.h) are known by name (an A2 scenario directory
// is named by its scenario id; the id read from the file must agree). The truth may instead be
// scene caches (cache_truth.h): their homogenized scenes are scored as they are, and the forecasts
// have the caches' horizon. The subset is all or r20p (SelectR20P of the truth ids with
// subset_seed); c500 is defined by Sim Agents realism and refused here. Submission files are read
// one at a time; each scenario forecast is scored by `threads` workers through a bounded queue: the
// truth is read and homogenized (marginal task for a forecast of one track, which must be the focal
// track; joint task for several tracks: the scored and focal tracks), the forecast becomes a
// Prediction (a2_forecast_prediction.h) and is scored with ScoreMarginal or ScoreJoint. Metrics:
// MetricAccumulator's aggregate (thesis keys and the official `a2.` keys side by side). A scene the
// protocol drops (e.g. a focal track not observed over all 110 steps) is counted in
// dropped_scenarios and not scored. Errors follow score_pipeline.h: a forecast without truth
// (NotFound), a scenario in two files, a subset scenario missing from the submission (unless
// allow_missing), a forecast that does not fit its scene — each naming the scenario and file.
#ifndef TRAJBENCH_SERVER_SCORING_A2_SCORE_H_
#define TRAJBENCH_SERVER_SCORING_A2_SCORE_H_

#include "absl/status/status.h"
#include "server/scoring/score_pipeline.h"

namespace trajbench::scoring {

absl::Status ScoreA2Submissions(const ScoreOptions& options, const ScoreProgress& progress,
                                ScoreResult* result);

}  // namespace trajbench::scoring

#endif  // TRAJBENCH_SERVER_SCORING_A2_SCORE_H_
