// The overlap test of the WO motion metrics: the box of a predicted point against the ground truth
// boxes of the other objects.
//
// PredictedHeading: the heading of predicted point i from its neighbours: the direction of the
// segment to the next point at i = 0, from the previous point at the last point, otherwise the
// circular mean (atan2 of the summed sines and cosines) of the directions of the incoming and the
// outgoing segment. 0 for a trajectory of fewer than two points.
// BoxesOverlapWithPositiveArea: true when the intersection of the two boxes has positive area
// (the reference counts an overlap only when the intersection area is > 0, so touching boxes and
// boxes of zero length or width never overlap). Separating-axis test with strict inequalities.
#ifndef TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_PREDICTED_BOX_OVERLAP_H_
#define TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_PREDICTED_BOX_OVERLAP_H_

#include <Eigen/Core>
#include <vector>

#include "datasets/scene/oriented_box.h"

namespace trajbench::metrics {

double PredictedHeading(const std::vector<Eigen::Vector2d>& points, int index);

bool BoxesOverlapWithPositiveArea(const scene::OrientedBox& a, const scene::OrientedBox& b);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_PREDICTED_BOX_OVERLAP_H_
