// Top-K mode selection by probability, as both the thesis and A2 evaluate "K predictions": the K
// modes with the highest probabilities, in decreasing order of probability; ties keep the lower
// mode index first (a stable sort), so the order is deterministic and matches A2's stable sort.
// With fewer than K modes every mode is kept.
#ifndef TRAJBENCH_SERVER_METRICS_MARGINAL_TOP_MODES_H_
#define TRAJBENCH_SERVER_METRICS_MARGINAL_TOP_MODES_H_

#include <span>

namespace trajbench::metrics {

// Writes the min(selected.size(), probabilities.size()) most probable mode indices to the front of
// `selected`, most probable first, and returns how many were written. Allocates nothing.
int SelectTopModes(std::span<const double> probabilities, std::span<int> selected);

// The probabilities of the selected modes divided by their sum (A2's renormalisation), written to
// `renormalised` (size >= selected.size()). When they sum to 0 every selected mode gets
// 1 / selected.size().
void RenormaliseSelected(std::span<const double> probabilities, std::span<const int> selected,
                         std::span<double> renormalised);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_MARGINAL_TOP_MODES_H_
