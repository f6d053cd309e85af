#include "server/metrics/marginal/top_modes.h"

#include <algorithm>
#include <cstddef>

namespace trajbench::metrics {

int SelectTopModes(std::span<const double> probabilities, std::span<int> selected) {
  const int capacity = static_cast<int>(std::min(selected.size(), probabilities.size()));
  int count = 0;
  // Insertion into a sorted prefix: a mode moves ahead only of strictly less probable modes, so
  // among equal probabilities the earlier index stays first.
  for (int mode = 0; mode < static_cast<int>(probabilities.size()); ++mode) {
    const double p = probabilities[mode];
    int position = count;
    while (position > 0 && probabilities[selected[position - 1]] < p) --position;
    if (position >= capacity) continue;
    const int last = std::min(count, capacity - 1);
    for (int i = last; i > position; --i) selected[i] = selected[i - 1];
    selected[position] = mode;
    count = std::min(count + 1, capacity);
  }
  return count;
}

void RenormaliseSelected(std::span<const double> probabilities, std::span<const int> selected,
                         std::span<double> renormalised) {
  double sum = 0.0;
  for (int mode : selected) sum += probabilities[mode];
  for (size_t i = 0; i < selected.size(); ++i) {
    renormalised[i] =
        sum > 0.0 ? probabilities[selected[i]] / sum : 1.0 / static_cast<double>(selected.size());
  }
}

}  // namespace trajbench::metrics
