// Stripes (thesis 3.5.4): connected runs of a sampled density profile above a threshold
// and at least a minimal width, with a run across the periodic edge counted once. The
// same routine serves simulated profiles, camera brightness profiles and the automaton.
#pragma once

#include <span>
#include <vector>

namespace shakebox::analysis {

struct StripeCriteria {
  double threshold = 0.0;  // density above which a cell belongs to a stripe (profile's unit)
  double min_width = 0.0;  // [m] narrower runs are not stripes
};

struct Stripe {
  double begin = 0.0;   // [m] first cell edge (may exceed end when it wraps)
  double end = 0.0;     // [m]
  double center = 0.0;  // [m] density-weighted centre, wrapped into [0, length)
  double width = 0.0;   // [m]
  double mass = 0.0;    // integral of the profile over the stripe (profile unit x m)
};

// density[k] is the profile on cell k of n uniform cells covering [0, length).
[[nodiscard]] std::vector<Stripe> find_stripes(std::span<const double> density, double length,
                                               bool periodic, const StripeCriteria& criteria);

}  // namespace shakebox::analysis
