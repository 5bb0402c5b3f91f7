// The neighbour list's build in the parts of LinkCells' binning and VerletList's (thesis
// 3.5.1, link cells and a Verlet skin): count, the cells' sums and starts, bin, rows,
// their counts and offsets, place (with the planes' candidates) and carry on every thread
// for its block; begin, sort, size and end on one thread. A build every
// sort_every-th time also sorts the particles by cell, and contact springs are carried
// over to the new list by partner.
#include "shakebox/sim/simulation.hpp"

#include <algorithm>
#include <numeric>

namespace shakebox::sim {

void Simulation::rebuild_list() {
  if (slots_.empty()) slots_.resize(1);
  use_blocks(1);
  const std::size_t n = p_.size();
  rebuild_count(slots_[0], 0, n);
  cells_.sum_cells(bin_blocks_, 0);
  rebuild_begin();
  cells_.start_cells(bin_blocks_, 0, bin_start_);
  rebuild_bin(slots_[0], 0, n);
  if (sorted_) rebuild_sort();
  rebuild_rows(slots_[0], 0, n);
  list_.count_rows(block_rows_, 0);
  list_.offset_rows(block_rows_, 0);
  rebuild_size();
  rebuild_place(slots_[0], 0, n, time());
  rebuild_carry(0, n);
  rebuild_end(time());
}

void Simulation::use_blocks(int team) {
  // Reused: no allocation per build.
  bin_blocks_.clear();
  block_rows_.clear();
  candidate_blocks_.clear();
  for (std::size_t t = 0; t < static_cast<std::size_t>(team); ++t) {
    bin_blocks_.push_back(&slots_[t].bin);
    block_rows_.push_back(&slots_[t].rows);
    candidate_blocks_.push_back(&slots_[t].candidates);
  }
}

void Simulation::rebuild_count(ThreadSlot& slot, std::size_t first, std::size_t last) {
  cells_.count_block(p_.x.data(), p_.y.data(), p_.z.data(), first, last, slot.bin);
}

void Simulation::rebuild_begin() {
  const std::size_t n = p_.size();
  bin_start_.resize(cells_.cell_count() + 1);
  bin_order_.resize(n);
  sorted_ = settings_.sort_every > 0 && list_builds_ % settings_.sort_every == 0;
  // The old list is kept only to carry contact springs over; swapping reuses its storage.
  if (has_history_) std::swap(old_list_, list_);
  list_.size_cells(n);
  x_ref_.resize(n);
  y_ref_.resize(n);
  z_ref_.resize(n);
  mark_tracked_planes();
}

void Simulation::rebuild_bin(ThreadSlot& slot, std::size_t first, std::size_t last) {
  neighbor::LinkCells::place_block(first, last, slot.bin, bin_order_);
  if (!sorted_) list_.index_block(first, slot.bin);  // a sort renumbers the spheres (rebuild_sort)
}

void Simulation::rebuild_sort() {
  const std::size_t n = p_.size();
  sort_order_ = bin_order_;
  p_.permute(sort_order_);
  auto permute_array = [&](core::ParticleArray<double>& a) {
    if (a.empty()) return;
    permute_scratch_.resize(n);
    for (std::size_t k = 0; k < n; ++k) permute_scratch_[k] = a[sort_order_[k]];
    a.swap(permute_scratch_);
  };
  permute_array(law_vx_);
  permute_array(law_vy_);
  permute_array(law_vz_);
  visit_history(laws_, [&](auto& t) {
    t.new_history = t.wall_history;
    for (std::size_t w = 0; w < planes_.size(); ++w) {
      for (std::size_t k = 0; k < n; ++k) t.wall_history[w * n + k] = t.new_history[w * n + sort_order_[k]];
    }
  });
  std::iota(bin_order_.begin(), bin_order_.end(), std::size_t{0});
  list_.index_cells(bin_order_, bin_start_, n);
}

void Simulation::rebuild_rows(ThreadSlot& slot, std::size_t first, std::size_t last) {
  list_.collect_rows(cells_, box_, p_.x.data(), p_.y.data(), p_.z.data(), p_.radius.data(),
                     settings_.skin, bin_order_, bin_start_, first, last, slot.rows);
}

void Simulation::rebuild_size() {
  list_.size_entries(block_rows_);
  const std::size_t entries = list_.entries();
  pair_shares_.resize(entries);
  visit_history(laws_, [&](auto& t) { t.new_history.assign(entries, {}); });
}

void Simulation::rebuild_place(ThreadSlot& slot, std::size_t first, std::size_t last, double list_time) {
  list_.place_rows(slot.rows, first);
  // Laws with history test every entry (pair_forces): no gaps needed.
  if (!has_history_) list_.measure_gaps(box_, p_.x.data(), p_.y.data(), p_.z.data(), p_.radius.data(), first, last);
  std::copy(p_.x.begin() + first, p_.x.begin() + last, x_ref_.begin() + first);
  std::copy(p_.y.begin() + first, p_.y.begin() + last, y_ref_.begin() + first);
  std::copy(p_.z.begin() + first, p_.z.begin() + last, z_ref_.begin() + first);
  boundary::PlaneCandidates::collect(planes_.data(), planes_.size(), tracked_planes_, x_ref_.data(), y_ref_.data(),
                                     z_ref_.data(), p_.radius.data(), first, last, settings_.skin, list_time,
                                     slot.candidates);
  slot.plane_touching.resize(planes_.size());
  for (std::size_t w = 0; w < planes_.size(); ++w) slot.plane_touching[w] = touching_at_build(w, first, last, list_time);
}

void Simulation::rebuild_carry(std::size_t first, std::size_t last) {
  // Carry each contact's spring over to the new list, matching partners by old index.
  visit_history(laws_, [&](auto& t) {
    const std::size_t old_rows = old_list_.offsets().size();
    for (std::size_t i = first; i < last; ++i) {
      const std::size_t oi = sorted_ ? sort_order_[i] : i;
      if (oi + 1 >= old_rows) continue;
      for (std::size_t e = list_.begin(i); e < list_.end(i); ++e) {
        const std::size_t oj = sorted_ ? sort_order_[list_.neighbor(e)] : list_.neighbor(e);
        for (std::size_t f = old_list_.begin(oi); f < old_list_.end(oi); ++f) {
          if (old_list_.neighbor(f) == oj) { t.new_history[e] = t.pair_history[f]; break; }
        }
      }
    }
  });
}

void Simulation::rebuild_end(double list_time) {
  list_time_ = list_time;
  visit_history(laws_, [](auto& t) { t.pair_history.swap(t.new_history); });
  for (double& c : list_shift_) c = 0.0;
  plane_candidates_.gather(planes_.data(), planes_.size(), tracked_planes_, candidate_blocks_, settings_.skin,
                           list_time);
  dense_springs_.assign(planes_.size(), false);
  for (std::size_t w = 0; w < planes_.size(); ++w) {
    std::size_t touching = 0;
    for (std::size_t t = 0; t < candidate_blocks_.size(); ++t) touching += slots_[t].plane_touching[w];
    dense_springs_[w] = dense_springs_for(w, touching);
  }
  visit_history(laws_, [&](auto& t) {
    // A sphere that is no candidate of a plane cannot be touching it.
    const std::size_t n = p_.size();
    for (std::size_t w = 0; w < planes_.size(); ++w) {
      if (!plane_candidates_.tracked(w)) continue;
      const auto& c = plane_candidates_.of(w);
      std::size_t k = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (k < c.size() && c[k] == i) ++k; else t.wall_history[w * n + i] = {};
      }
    }
  });
  ++list_builds_;
}

void Simulation::mark_tracked_planes() {
  tracked_planes_.assign(planes_.size(), false);
  for (std::size_t w = 0; w < planes_.size(); ++w) {
    tracked_planes_[w] = boundary::PlaneCandidates::can_track(planes_[w]) &&
                         !boundary::takes_dense_loop(planes_[w], has_history_, particle_material_count_);
  }
}

void Simulation::track_planes(double list_time) {
  mark_tracked_planes();
  plane_candidates_.build(planes_.data(), planes_.size(), tracked_planes_, x_ref_.data(), y_ref_.data(),
                          z_ref_.data(), p_.radius.data(), p_.size(), settings_.skin, list_time);
  dense_springs_.assign(planes_.size(), false);
  for (std::size_t w = 0; w < planes_.size(); ++w) {
    dense_springs_[w] = dense_springs_for(w, touching_at_build(w, 0, p_.size(), list_time));
  }
}

std::size_t Simulation::touching_at_build(std::size_t w, std::size_t first, std::size_t last,
                                          double list_time) const noexcept {
  if (!boundary::may_take_dense_springs(planes_[w], has_history_, particle_material_count_)) return 0;
  return boundary::touching_count(planes_[w].origin_at(list_time), planes_[w].normal, x_ref_.data(), y_ref_.data(),
                                  z_ref_.data(), p_.radius.data(), first, last);
}

bool Simulation::dense_springs_for(std::size_t w, std::size_t touching) const noexcept {
  return boundary::may_take_dense_springs(planes_[w], has_history_, particle_material_count_) &&
         4 * touching >= p_.size();
}

}  // namespace shakebox::sim
