// Stripe history (thesis 3.5.4, figs. 3.27 and 3.34): stripes of successive stroboscopic
// snapshots are matched by overlap of their extents, so that a stripe overlapping two
// earlier ones is a merge and one overlapping two later ones a split ("branching"); and
// the onset of stripe formation, the first time the count stays >= 2 for a while.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "shakebox/analysis/stripes.hpp"
#include "shakebox/io/json.hpp"

namespace shakebox::analysis {

struct StripeEvent {
  enum class Kind { merge, split, birth, death };
  Kind kind = Kind::merge;
  double time = 0.0;      // [s] of the later snapshot
  double position = 0.0;  // [m] centre of the merged stripe, or of the stripe that split
  int stripes = 0;        // how many stripes went into the merge or came out of the split
};

[[nodiscard]] std::string to_string(StripeEvent::Kind kind);

// The "stripe_events" object of analysis.json: counts of each kind, and the events
// listed (merges and splits only, or every event when all_events).
[[nodiscard]] io::Json stripe_events_json(const std::vector<StripeEvent>& events, bool all_events);

// True if the extents [begin, end) of a and b (each possibly wrapping) share a length.
[[nodiscard]] bool stripes_overlap(const Stripe& a, const Stripe& b, double length);

// Events between two successive frames of stripes found on a box of the given length.
[[nodiscard]] std::vector<StripeEvent> match_stripes(const std::vector<Stripe>& before,
                                                     const std::vector<Stripe>& after,
                                                     double time_after, double length);

// The first time[k] from which count stays >= min_count for `frames` consecutive frames;
// none if that never happens (e.g. a run still in progress before it had the chance).
[[nodiscard]] std::optional<double> onset_time(std::span<const double> time, std::span<const int> count,
                                               int min_count, int frames);

}  // namespace shakebox::analysis
