// Trajectory extraction for the empirical Bayes analysis (thesis 3.5 and 3.6.1) from raw scenes:
// per agent class and target duration T', one seeded random segment of the nominal T' / dt + 1
// samples per track (A2 / WO rule), then the outlier checks of poly/outlier_filter.h (timing
// window [T' - 0.5, T' + 0.5), static, RTS-smoother deviation and longitudinal acceleration),
// counted per reason as in the thesis' outlier table, in that order of precedence.
//
// Static (thesis 3.5.1: "spatial length <= 0.5 m"): the start-to-end displacement of the segment,
// |z_end - z_start| <= filter.static_max_length. The thesis does not define the length further;
// the summed distance between consecutive observations would grow with the observation noise
// (a parked car observed with sigma = 5 cm at 10 Hz adds about 9 cm per step, 4 m over 5 s), so
// no noisy track would ever be static, while the thesis finds 20-25 % static ego tracks. The
// displacement is also what the thesis' released analysis code measures (noted in
// poly/outlier_filter.h).
//
// Segment choice: the start step is uniform over the steps from which the whole segment lies in
// the track's observed span (first to last valid step). The random stream of a track is seeded
// from (seed, scenario id, track id), so the choice does not depend on the order scenes are read.
// Tracks whose observed span is shorter than the segment are `too_short` (not candidates, not
// outliers). A segment with an invalid (pre-flagged) step is `out_of_view` — the thesis reports
// those for WO separately; here they are counted and excluded before the other checks. For
// non-ego classes every kept step also needs a valid ego state (the polar model's geometry);
// otherwise the segment counts as `no_ego_pose`.
#ifndef TRAJBENCH_DATASETS_ANALYSIS_TRAJECTORY_EXTRACTION_H_
#define TRAJBENCH_DATASETS_ANALYSIS_TRAJECTORY_EXTRACTION_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/analysis/analysis_trajectory.h"
#include "datasets/poly/outlier_filter.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::analysis {

enum class AnalysisClass { kEgo, kVehicle, kCyclist, kPedestrian };

// "ego", "vehicle", "cyclist", "pedestrian".
std::string AnalysisClassName(AnalysisClass analysis_class);
absl::StatusOr<AnalysisClass> ParseAnalysisClass(const std::string& name);
// kEgo for the ego class, kPolar otherwise.
NoiseModelKind NoiseModelOf(AnalysisClass analysis_class);

struct ExtractionOptions {
  AnalysisClass analysis_class = AnalysisClass::kVehicle;
  double duration = 5.0;  // T' [s]
  uint64_t seed = 1;
  poly::OutlierFilterOptions filter;
};

struct ExtractionCounts {
  int64_t tracks = 0;  // tracks of the class
  int64_t too_short = 0;
  int64_t candidates = 0;  // tracks with a segment
  int64_t out_of_view = 0;
  int64_t no_ego_pose = 0;
  int64_t timing = 0;
  int64_t static_tracks = 0;
  int64_t rts_deviation = 0;
  int64_t rts_acceleration = 0;
  int64_t kept = 0;
};

struct Extraction {
  std::vector<AnalysisTrajectory> trajectories;
  ExtractionCounts counts;
};

// Adds the segments of one scene to `extraction`. Errors: a scene that fails
// scene::ValidateRawScene, an ego class without an ego track is not an error (nothing added).
absl::Status ExtractTrajectories(const scene::RawScene& raw, const ExtractionOptions& options,
                                 Extraction& extraction);

}  // namespace trajbench::analysis

#endif  // TRAJBENCH_DATASETS_ANALYSIS_TRAJECTORY_EXTRACTION_H_
