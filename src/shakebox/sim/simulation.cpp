#include "shakebox/sim/simulation.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "shakebox/core/snapshot.hpp"

namespace shakebox::sim {

namespace {
double largest_radius(const core::Particles& p) {
  double r = 0.0;
  for (double v : p.radius) r = std::max(r, v);
  return r > 0.0 ? r : 1e-3;
}

// A law's states as the bytes a SimulationState keeps, and back (trivially copyable:
// contact::ContactLaw asserts it).
template <class State>
std::vector<std::byte> to_bytes(const std::vector<State>& states) {
  std::vector<std::byte> bytes(states.size() * sizeof(State));
  if (!bytes.empty()) std::memcpy(bytes.data(), states.data(), bytes.size());
  return bytes;
}

template <class State>
void from_bytes(const std::vector<std::byte>& bytes, std::vector<State>& states) {
  states.resize(bytes.size() / sizeof(State));
  if (!states.empty()) std::memcpy(states.data(), bytes.data(), states.size() * sizeof(State));
}

std::string describe(const HistoryLayout& h) {
  return h.law.empty() ? "no contact history" : "the contact history of the " + h.law + " law";
}

std::string history_mismatch(const SimulationState& st, const HistoryLayout& law) {
  const HistoryLayout saved{st.history_law, st.history_entry_bytes};
  if (saved.law != law.law) return "the saved state holds " + describe(saved) + ", this run's contacts keep " + describe(law);
  if (saved.entry_bytes != law.entry_bytes) {
    return "the saved state's " + law.law + " springs have " + std::to_string(saved.entry_bytes) +
           "-byte entries, this build's " + std::to_string(law.entry_bytes) + "-byte ones (another shakebox version)";
  }
  return {};
}

}  // namespace

std::string history_mismatch(const SimulationState& state, const ContactSetup& contacts) {
  return history_mismatch(state, history_layout(contacts));
}

Simulation::Simulation(core::Particles particles, const core::Box& box,
                       std::vector<boundary::Plane> planes, const ContactSetup& contacts,
                       const Settings& settings, double start_time, std::int64_t start_step)
    : p_(std::move(particles)),
      box_(box),
      planes_(std::move(planes)),
      settings_(settings),
      particle_material_count_(contacts.particle_materials.size()),
      wall_material_count_(contacts.wall_materials.size()),
      cells_(box, 2.0 * largest_radius(p_) + settings.skin),
      start_time_(start_time),
      start_step_(start_step),
      step_(start_step) {
  select_laws(contacts);
  for (const auto& m : p_.material) {
    if (m < 0 || static_cast<std::size_t>(m) >= particle_material_count_) {
      throw std::invalid_argument("particle material index out of range");
    }
  }
  for (const auto& w : planes_) {
    if (w.material < 0 || static_cast<std::size_t>(w.material) >= wall_material_count_) {
      throw std::invalid_argument("wall material index out of range");
    }
  }
  const std::size_t n = p_.size();
  if (settings_.scheme == integrate::Scheme::Thesis) {
    law_vx_ = p_.vx;
    law_vy_ = p_.vy;
    law_vz_ = p_.vz;
  }
  visit_history(laws_, [&](auto& t) { t.wall_history.assign(planes_.size() * n, {}); });
  for (double& c : p_.x) c = box_.wrap(c, 0);
  for (double& c : p_.y) c = box_.wrap(c, 1);
  rebuild_list();
}

template <class Self, class State, class F>
void Simulation::each_saved(Self& sim, State& st, F&& f) {
  f(sim.law_vx_, st.law_vx);
  f(sim.law_vy_, st.law_vy);
  f(sim.law_vz_, st.law_vz);
  f(sim.x_ref_, st.x_ref);
  f(sim.y_ref_, st.y_ref);
  f(sim.z_ref_, st.z_ref);
  f(sim.list_builds_, st.list_builds);
  f(sim.forces_current_, st.forces_current);
  f(sim.thesis_started_, st.thesis_started);
  f(sim.overlaps_.max_overlap, st.max_overlap);
  f(sim.overlaps_.max_fraction, st.max_overlap_fraction);
  f(sim.timers_, st.timers);
}

Simulation::Simulation(SimulationState st, const core::Box& box, std::vector<boundary::Plane> planes,
                       const ContactSetup& contacts, const Settings& settings)
    : p_(std::move(st.particles)),
      box_(box),
      planes_(std::move(planes)),
      settings_(settings),
      particle_material_count_(contacts.particle_materials.size()),
      wall_material_count_(contacts.wall_materials.size()),
      cells_(box, 2.0 * largest_radius(p_) + settings.skin),
      start_time_(st.start_time),
      start_step_(st.start_step),
      step_(st.step) {
  select_laws(contacts);
  const HistoryLayout history = history_layout(laws_);
  if (std::string e = history_mismatch(st, history); !e.empty()) throw std::invalid_argument(e);
  const std::size_t n = p_.size();
  const std::size_t entry = history.entry_bytes;
  const bool sizes_match =
      st.x_ref.size() == n && st.list_offsets.size() == n + 1 &&
      (settings_.scheme != integrate::Scheme::Thesis || st.law_vx.size() == n) &&
      st.pair_history.size() == st.list_neighbors.size() * entry &&
      st.wall_history.size() == planes_.size() * n * entry;
  if (!sizes_match) throw std::invalid_argument("saved state does not fit this configuration");
  each_saved(*this, st, [](auto& member, auto& field) { member = std::move(field); });
  visit_history(laws_, [&](auto& t) {
    from_bytes(st.pair_history, t.pair_history);
    from_bytes(st.wall_history, t.wall_history);
  });
  list_.assign(std::move(st.list_offsets), std::move(st.list_neighbors), std::move(st.list_upper_offsets));
  // Older checkpoints lack the shift; zero is a bound too, only a looser one.
  if (st.list_shift.size() == 3) std::copy(st.list_shift.begin(), st.list_shift.end(), list_shift_);
  pair_shares_.resize(list_.entries());
  // Older checkpoints lack it: the state's own time is a consistent reference too, only
  // not the one an uninterrupted run kept.
  list_time_ = st.list_built_at.size() == 1 ? st.list_built_at[0] : time();
  track_planes(list_time_);
}

void Simulation::select_laws(const ContactSetup& contacts) {
  if (!(settings_.timestep > 0.0)) throw std::invalid_argument("timestep must be positive");
  if (box_.periodic[2]) throw std::invalid_argument("z cannot be periodic: the floor closes it");
  if (settings_.threads < 1) settings_.threads = 1;
  laws_ = make_tables(contacts);
  has_history_ = std::visit([](const auto& t) { return std::decay_t<decltype(t)>::Law::has_history; }, laws_);
}

void Simulation::change_timestep(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("timestep must be positive");
  if (dt == settings_.timestep) return;
  start_time_ = time();
  start_step_ = step_;
  settings_.timestep = dt;
}

SimulationState Simulation::state() const {
  SimulationState st;
  st.particles = p_;
  each_saved(*this, st, [](const auto& member, auto& field) { field = member; });
  const HistoryLayout history = history_layout(laws_);
  st.history_law = history.law;
  st.history_entry_bytes = history.entry_bytes;
  visit_history(laws_, [&](const auto& t) {
    st.pair_history = to_bytes(t.pair_history);
    st.wall_history = to_bytes(t.wall_history);
  });
  st.list_offsets = list_.offsets();
  st.list_upper_offsets = list_.upper_offsets();
  st.list_neighbors = list_.neighbors();
  st.list_shift.assign(std::begin(list_shift_), std::end(list_shift_));
  st.list_built_at = {list_time_};
  st.start_time = start_time_;
  st.start_step = start_step_;
  st.step = step_;
  return st;
}

contact::ForceView Simulation::force_view() noexcept {
  return {p_.fx.data(), p_.fy.data(), p_.fz.data(), p_.tx.data(), p_.ty.data(), p_.tz.data()};
}

contact::KinematicsView Simulation::law_view() const noexcept {
  const bool thesis = settings_.scheme == integrate::Scheme::Thesis;
  return {p_.x.data(), p_.y.data(), p_.z.data(),
          thesis ? law_vx_.data() : p_.vx.data(), thesis ? law_vy_.data() : p_.vy.data(),
          thesis ? law_vz_.data() : p_.vz.data(),
          p_.wx.data(), p_.wy.data(), p_.wz.data(), p_.radius.data(), p_.material.data()};
}

}  // namespace shakebox::sim
