// Matching stripes between successive snapshots by overlap (merge, split, birth, death)
// and the onset time of stripe formation (thesis 3.5.4).
#include "shakebox/analysis/stripe_tracking.hpp"

#include <algorithm>
#include <utility>

namespace shakebox::analysis {
namespace {

// A stripe's extent as at most two plain intervals inside [0, length].
std::vector<std::pair<double, double>> pieces(const Stripe& s, double length) {
  if (s.width >= length) return {{0.0, length}};
  if (s.begin <= s.end) return {{s.begin, s.end}};
  return {{s.begin, length}, {0.0, s.end}};
}

}  // namespace

std::string to_string(StripeEvent::Kind kind) {
  switch (kind) {
    case StripeEvent::Kind::merge: return "merge";
    case StripeEvent::Kind::split: return "split";
    case StripeEvent::Kind::birth: return "birth";
    case StripeEvent::Kind::death: return "death";
  }
  return "unknown";
}

bool stripes_overlap(const Stripe& a, const Stripe& b, double length) {
  for (const auto& [a0, a1] : pieces(a, length)) {
    for (const auto& [b0, b1] : pieces(b, length)) {
      if (std::min(a1, b1) > std::max(a0, b0)) return true;
    }
  }
  return false;
}

std::vector<StripeEvent> match_stripes(const std::vector<Stripe>& before, const std::vector<Stripe>& after,
                                       double time_after, double length) {
  std::vector<int> successors(before.size(), 0), predecessors(after.size(), 0);
  for (std::size_t i = 0; i < before.size(); ++i) {
    for (std::size_t j = 0; j < after.size(); ++j) {
      if (stripes_overlap(before[i], after[j], length)) {
        ++successors[i];
        ++predecessors[j];
      }
    }
  }
  std::vector<StripeEvent> events;
  for (std::size_t j = 0; j < after.size(); ++j) {
    if (predecessors[j] >= 2) events.push_back({StripeEvent::Kind::merge, time_after, after[j].center, predecessors[j]});
    if (predecessors[j] == 0) events.push_back({StripeEvent::Kind::birth, time_after, after[j].center, 1});
  }
  for (std::size_t i = 0; i < before.size(); ++i) {
    if (successors[i] >= 2) events.push_back({StripeEvent::Kind::split, time_after, before[i].center, successors[i]});
    if (successors[i] == 0) events.push_back({StripeEvent::Kind::death, time_after, before[i].center, 1});
  }
  return events;
}

std::optional<double> onset_time(std::span<const double> time, std::span<const int> count, int min_count,
                                 int frames) {
  const std::size_t n = std::min(time.size(), count.size());
  const auto need = static_cast<std::size_t>(std::max(frames, 1));
  std::size_t streak = 0;
  for (std::size_t k = 0; k < n; ++k) {
    streak = count[k] >= min_count ? streak + 1 : 0;
    if (streak == need) return time[k + 1 - need];
  }
  return std::nullopt;
}

io::Json stripe_events_json(const std::vector<StripeEvent>& events, bool all_events) {
  io::Json ev = io::Json::object();
  int counts[4] = {0, 0, 0, 0};
  io::Json list = io::Json::array();
  for (const StripeEvent& e : events) {
    ++counts[static_cast<int>(e.kind)];
    if (!all_events && e.kind != StripeEvent::Kind::merge && e.kind != StripeEvent::Kind::split) continue;
    io::Json x = io::Json::object();
    x["time_s"] = e.time;
    x["kind"] = to_string(e.kind);
    x["position_m"] = e.position;
    x["stripes"] = e.stripes;
    list.push_back(x);
  }
  ev["merges"] = counts[0];
  ev["splits"] = counts[1];
  ev["births"] = counts[2];
  ev["deaths"] = counts[3];
  ev["events"] = list;
  return ev;
}

}  // namespace shakebox::analysis
