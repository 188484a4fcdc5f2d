// The optimiser's last step for --maximise twists: of the techniques whose shortest flight fits
// the flight time (the landing candidates, the most margin first), the first one the designer
// can design at that flight time. A shortest flight below T promises a dive at T, but the
// designer's shooting from its starting guess may still fail at T for one technique; the next
// candidate is then tried, all of them if need be, so that a failure of one solve never hides a
// dive that the search found (docs/optimise.md, "Most twists").
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "salto/design/designer.hpp"
#include "salto/parallel.hpp"

namespace salto::design::detail {

/// Candidates designed in parallel per batch; fixed so that which candidate wins (the first in
/// order that designs) does not depend on the thread count.
inline constexpr std::size_t kDesignBatch = 8;

/// The outcome of FirstDesign.
struct FirstDesignResult {
  std::optional<Design> design;            ///< the first candidate's design that succeeded
  std::size_t index = 0;                   ///< its candidate's index (valid with a design)
  std::size_t tried = 0;                   ///< candidates designed (the batches run)
  std::optional<DesignError> first_error;  ///< the first candidate's failure, if it failed
};

/// Designs candidates 0, 1, ... with `design` (which throws DesignError for a candidate it
/// cannot design) in batches of kDesignBatch on `threads` threads and returns the first in
/// order that succeeds, or no design with the first candidate's error. The same for every
/// thread count.
inline FirstDesignResult FirstDesign(std::size_t candidates,
                                     const std::function<Design(std::size_t)>& design,
                                     int threads) {
  FirstDesignResult r;
  for (std::size_t begin = 0; begin < candidates && !r.design; begin += kDesignBatch) {
    const std::size_t count = std::min(kDesignBatch, candidates - begin);
    std::vector<std::optional<Design>> designs(count);
    std::vector<std::optional<DesignError>> errors(count);
    ParallelFor(count, {threads, {}}, [&](std::size_t k) {
      try {
        designs[k].emplace(design(begin + k));
      } catch (const DesignError& e) {
        errors[k].emplace(e);
      }
    });
    r.tried += count;
    if (begin == 0 && errors[0]) r.first_error = errors[0];
    for (std::size_t k = 0; k < count && !r.design; ++k)
      if (designs[k]) {
        r.design = std::move(designs[k]);
        r.index = begin + k;
      }
  }
  return r;
}

}  // namespace salto::design::detail
