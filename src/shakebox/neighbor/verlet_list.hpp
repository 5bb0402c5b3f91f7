// Verlet neighbour list over link cells: every pair closer than R_i + R_j + skin, stored
// for both partners (a full list) so that each particle sums its own forces in a fixed
// order: results are bit-identical for any thread count, with no atomics. The list stays
// valid while relative displacements stay below the skin (see needs_rebuild).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shakebox/core/box.hpp"
#include "shakebox/neighbor/link_cells.hpp"

namespace shakebox::neighbor {

// The upper entries of a block's rows (see VerletList::upper_begin), collected by one
// thread while others collect theirs; the lower entries follow from them.
struct VerletRows {
  std::vector<std::uint32_t> neighbors;  // the first entries() are the rows, the rest scratch
  std::vector<std::size_t> row_end;      // cumulative entry count after each particle of the block
  std::vector<std::uint32_t> partner_count;  // per particle j: this block's entries with partner j
  std::vector<std::size_t> lower_next;       // per particle j: where this block's next (j, i) goes
  std::size_t row_entries = 0, row_uppers = 0;  // count_rows: the entries of the block's rows, all and upper
  [[nodiscard]] std::size_t entries() const noexcept { return row_end.empty() ? 0 : row_end.back(); }
};

// One role's entries of the list (see VerletList::upper_begin), in row order, with what
// the pair loops read of each, so that they stream instead of gathering.
struct ListHalf {
  std::vector<std::uint32_t> entry;     // the entry in the full list
  std::vector<std::uint32_t> owner;     // the particle whose row holds it
  std::vector<std::uint32_t> neighbor;  // its partner
  // Upper entries: the mirror (a lower entry of the full list). Lower entries: where the
  // mirror sits among the upper entries.
  std::vector<std::uint32_t> other;
  void resize(std::size_t k) {
    entry.resize(k);
    owner.resize(k);
    neighbor.resize(k);
    other.resize(k);
  }
};

class VerletList {
 public:
  // Builds the list of particles binned by `cells` (order/start from LinkCells::bin).
  void build(const LinkCells& cells, const core::Box& box, const double* x, const double* y,
             const double* z, const double* radius, std::size_t n, double skin,
             const std::vector<std::size_t>& order, const std::vector<std::size_t>& start);

  // build() in parts, so that threads share it and the list is the same for any split:
  // index_cells once; collect_rows for blocks [first, last) covering 0..n, in parallel;
  // arrange once, with every block's rows in block order; place_rows each block, in
  // parallel. Row i holds its upper entries in the order the link cells give them, then
  // its lower entries by ascending partner: each pair is tested once, from its upper
  // entry, and its lower entry written as the upper one is placed.
  void index_cells(const std::vector<std::size_t>& order, const std::vector<std::size_t>& start,
                   std::size_t n);
  // index_cells from a binning in blocks (LinkCells::place_block): size_cells once, then
  // index_block for each block, in parallel.
  void size_cells(std::size_t n);
  void index_block(std::size_t first, const BinBlock& block) noexcept;
  void collect_rows(const LinkCells& cells, const core::Box& box, const double* x, const double* y,
                    const double* z, const double* radius, double skin,
                    const std::vector<std::size_t>& order, const std::vector<std::size_t>& start,
                    std::size_t first, std::size_t last, VerletRows& out) const;
  void arrange(std::span<VerletRows* const> blocks);
  // arrange in parts, block b being rows of blocks[b]: count_rows for each block, in
  // parallel; then offset_rows for each, in parallel, and size_entries once. On one
  // thread, while the others waited, arrange was 1.3 % of the twin's two-thread step.
  void count_rows(std::span<VerletRows* const> blocks, std::size_t block);
  void offset_rows(std::span<VerletRows* const> blocks, std::size_t block) noexcept;
  void size_entries(std::span<VerletRows* const> blocks);
  // Writes the block's upper entries and, in other rows too, their mirrors: slots no
  // other block writes.
  void place_rows(VerletRows& rows, std::size_t first) noexcept;
  // The gap of each upper entry of rows [first, last) at the build: its distance less
  // R_i + R_j, from the positions the list was built from, rounded down (less 1e-6 of
  // R_i + R_j, then to the float below). Two spheres whose gap exceeds the largest
  // relative displacement since the build (DisplacementBounds) cannot touch, so the pair
  // loops may skip their test (contact::select_near). Once per block, after place_rows.
  void measure_gaps(const core::Box& box, const double* x, const double* y, const double* z,
                    const double* radius, std::size_t first, std::size_t last) noexcept;
  [[nodiscard]] const float* upper_gaps() const noexcept { return upper_gap_.data(); }

  [[nodiscard]] std::size_t begin(std::size_t i) const noexcept { return offsets_[i]; }
  [[nodiscard]] std::size_t end(std::size_t i) const noexcept { return offsets_[i + 1]; }
  [[nodiscard]] std::uint32_t neighbor(std::size_t k) const noexcept { return neighbors_[k]; }
  // The particle whose list holds entry k.
  [[nodiscard]] std::uint32_t owner(std::size_t k) const noexcept { return owners_[k]; }
  [[nodiscard]] const std::uint32_t* neighbor_data() const noexcept { return neighbors_.data(); }
  [[nodiscard]] const std::uint32_t* owner_data() const noexcept { return owners_.data(); }
  [[nodiscard]] std::size_t entries() const noexcept { return neighbors_.size(); }
  [[nodiscard]] const std::vector<std::uint32_t>& neighbors() const noexcept { return neighbors_; }
  [[nodiscard]] const std::vector<std::size_t>& offsets() const noexcept { return offsets_; }

  // Each pair appears twice, as (i, j) in row i and (j, i) in row j. Its upper entry is
  // the one in the row of the sphere that came first, at the build, in the order of the
  // link cells and then of the indices (the sphere whose half stencil found the pair);
  // the other is its lower entry; the mirror of an entry is the pair's other one. Each
  // row holds its upper entries, then its lower ones. Upper and lower entries of rows
  // [i, k) are, in row order, positions upper_begin(i) .. upper_begin(k) of upper() and
  // lower_begin(i) .. lower_begin(k) of lower().
  [[nodiscard]] std::size_t upper_begin(std::size_t i) const noexcept { return upper_offsets_[i]; }
  [[nodiscard]] std::size_t lower_begin(std::size_t i) const noexcept { return offsets_[i] - upper_offsets_[i]; }
  [[nodiscard]] const ListHalf& upper() const noexcept { return upper_; }
  [[nodiscard]] const ListHalf& lower() const noexcept { return lower_; }
  [[nodiscard]] const std::uint32_t* mirror_data() const noexcept { return mirror_.data(); }
  [[nodiscard]] const std::vector<std::size_t>& upper_offsets() const noexcept { return upper_offsets_; }
  // A list saved earlier (checkpoints), taken as it is: upper_offsets as saved, or empty
  // for a list saved without them (its upper entries are then those of higher index).
  void assign(std::vector<std::size_t> offsets, std::vector<std::uint32_t> neighbors,
              std::vector<std::size_t> upper_offsets = {});

 private:
  void resize(std::size_t n, std::size_t entries);
  void resize_entries(std::size_t entries);
  // Each entry's mirror for rows [first, last), found by search (a list taken as saved).
  void link_mirrors(std::size_t first, std::size_t last) noexcept;
  template <bool kPeriodicX, bool kPeriodicY, bool kPeriodicZ>
  void collect_rows_in(const LinkCells& cells, const core::Box& box, const double* x, const double* y,
                       const double* z, const double* radius, double skin,
                       const std::vector<std::size_t>& order, const std::vector<std::size_t>& start,
                       std::size_t first, std::size_t last, VerletRows& out) const;

  std::vector<std::size_t> offsets_{0};
  std::vector<std::size_t> upper_count_, lower_count_;  // each row's entries (count_rows), reused between builds
  std::vector<std::uint32_t> neighbors_;
  std::vector<std::uint32_t> owners_;
  std::vector<std::size_t> upper_offsets_{0};
  ListHalf upper_, lower_;
  std::vector<std::uint32_t> mirror_;
  std::vector<float> upper_gap_;  // [m] measure_gaps; -inf (always tested) for a list taken by assign
  std::vector<std::uint32_t> upper_position_;  // of each upper entry, among the upper ones (assign)
  std::vector<std::size_t> cell_of_particle_, slot_of_particle_;  // scratch, reused between builds
};

// Rebuild criterion. No pair can have closed the skin while |d_i - d_j| < skin for every
// pair of present displacements d from where the list was built; two bounds on that
// largest relative displacement are kept, and the smaller is used:
// - the diagonal of the bounding box of all d (a layer carried as a whole by the tray
//   keeps its list, whatever the distance it is carried);
// - for any common shift c, |d_i - d_j| <= |d_i - c| + |d_j - c| <= 2 max_k |d_k - c|, with
//   c the centre of the previous step's bounding box (a step older, still a bound). For
//   spheres spreading alike in every direction this is up to sqrt(3) tighter than the
//   diagonal: the box's corners are made by different spheres along each axis.
// Only present positions matter, so both are taken anew each step. Min and max are exact
// in any order, so the decision is the same for any thread count.
struct DisplacementBounds {
  static constexpr double kEmptyLo = 1e300, kEmptyHi = -1e300;
  double lo[3] = {kEmptyLo, kEmptyLo, kEmptyLo};
  double hi[3] = {kEmptyHi, kEmptyHi, kEmptyHi};
  double shift[3] = {0.0, 0.0, 0.0};  // c [m], set before a pass, kept by reset()
  double reach_squared = 0.0;         // max |d - c|^2 [m^2]
  void reset() noexcept {
    for (int a = 0; a < 3; ++a) { lo[a] = kEmptyLo; hi[a] = kEmptyHi; }
    reach_squared = 0.0;
  }
  void include(double dx, double dy, double dz) noexcept {
    lo[0] = dx < lo[0] ? dx : lo[0]; hi[0] = dx > hi[0] ? dx : hi[0];
    lo[1] = dy < lo[1] ? dy : lo[1]; hi[1] = dy > hi[1] ? dy : hi[1];
    lo[2] = dz < lo[2] ? dz : lo[2]; hi[2] = dz > hi[2] ? dz : hi[2];
    const double r2 = reach_from_shift_squared(dx, dy, dz, shift);
    reach_squared = r2 > reach_squared ? r2 : reach_squared;
  }
  void merge(const DisplacementBounds& o) noexcept {
    for (int a = 0; a < 3; ++a) {
      lo[a] = o.lo[a] < lo[a] ? o.lo[a] : lo[a];
      hi[a] = o.hi[a] > hi[a] ? o.hi[a] : hi[a];
    }
    reach_squared = o.reach_squared > reach_squared ? o.reach_squared : reach_squared;
  }
  [[nodiscard]] double diagonal_squared() const noexcept {
    double s = 0.0;
    for (int a = 0; a < 3; ++a) {
      if (hi[a] < lo[a]) return 0.0;  // nothing included
      s += (hi[a] - lo[a]) * (hi[a] - lo[a]);
    }
    return s;
  }
  // The bound on max |d_i - d_j|, squared, that the rebuild is decided on.
  [[nodiscard]] double relative_squared() const noexcept {
    const double around_shift = 4.0 * reach_squared;
    const double diagonal = diagonal_squared();
    return around_shift < diagonal ? around_shift : diagonal;
  }
  // The bounding box's centre, the next step's shift (zero when nothing was included).
  void centre(double c[3]) const noexcept {
    for (int a = 0; a < 3; ++a) c[a] = hi[a] < lo[a] ? 0.0 : 0.5 * (lo[a] + hi[a]);
  }
  // Explicit fused multiply-adds: the same bits in a vectorised loop and in its scalar
  // remainder, whatever the compiler would contract.
  static double reach_from_shift_squared(double dx, double dy, double dz, const double c[3]) noexcept {
    const double ex = dx - c[0], ey = dy - c[1], ez = dz - c[2];
    return std::fma(ex, ex, std::fma(ey, ey, ez * ez));
  }
};

}  // namespace shakebox::neighbor
