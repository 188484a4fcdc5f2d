#include "salto/batch.hpp"

#include <cassert>

namespace salto {

std::vector<SimulationResult> SimulateBatch(std::span<const Dive> dives,
                                            const SimulateOptions& options,
                                            const ParallelOptions& parallel) {
  assert(options.IsValid(nullptr));
  std::vector<SimulationResult> results(dives.size());
  ParallelFor(dives.size(), parallel, [&](std::size_t i) {
    try {
      results[i] = Simulate(dives[i], options);
    } catch (const SimulationError& e) {
      throw BatchError(i, e.what());
    }
  });
  return results;
}

}  // namespace salto
