// The configuration written back as TOML with every key resolved (config.resolved.toml,
// the checkpoint's record of what a run used): numbers in their shortest round-trip form,
// so that reading the file back gives the same Config bit for bit.
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

#include "shakebox/io/config.hpp"

namespace shakebox::io {
namespace {

std::string number(double v) {
  char buf[40];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string toml_quote(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string resolved_toml(const Config& c) {
  std::ostringstream o;
  auto b = [](bool v) { return v ? "true" : "false"; };
  auto q = [](const std::string& s) { return toml_quote(s); };
  const auto& s = c.system;
  o << "# The configuration as used, every key resolved (shakebox " << SHAKEBOX_VERSION << ").\n";
  o << "[system]\nparticles = " << s.particles << "\nbox = [" << number(s.box[0]) << ", "
    << number(s.box[1]) << ", " << number(s.box[2]) << "]\nperiodic = [";
  bool first = true;
  for (int a = 0; a < 2; ++a) {
    if (s.periodic[a]) { o << (first ? "" : ", ") << (a == 0 ? "\"x\"" : "\"y\""); first = false; }
  }
  o << "]\nradius_min = " << number(s.radius_min) << "\nradius_max = " << number(s.radius_max)
    << "\nseed = " << s.seed << "\ninitial_state = " << q(s.initial_state)
    << "\nside_walls = " << b(s.side_walls) << "\n";
  // Only what differs from the defaults, so that a config without the newer keys resolves
  // to the same text (and its checkpoints resume).
  if (s.radius_distribution == RadiusDistribution::Normal) {
    o << "radius_distribution = \"normal\"\nradius_mean = " << number(s.radius_mean) << "\nradius_std = " << number(s.radius_std) << "\n";
  }
  if (s.radius_distribution == RadiusDistribution::Empirical) {
    o << "radius_distribution = \"empirical\"\nradius_values = [";
    for (std::size_t k = 0; k < s.radius_values.size(); ++k) o << (k ? ", " : "") << number(s.radius_values[k]);
    o << "]\n";
  }
  auto material = [&](const char* name, const contact::Material& m, bool particles) {
    o << "\n[" << name << "]\n";
    if (particles) o << "density = " << number(m.density) << "\n";
    // walls.rigid stands for the infinite Y that no TOML number may hold.
    if (std::isinf(m.youngs_modulus)) o << "rigid = true\n";
    else o << "youngs_modulus = " << number(m.youngs_modulus) << "\n";
    o << "poisson_ratio = " << number(m.poisson_ratio)
      << "\ndissipation = " << number(m.dissipation) << "\nfriction = " << number(m.friction)
      << "\ntangential_damping = " << number(m.tangential_damping)
      << "\nrolling_friction = " << number(m.rolling_friction)
      << "\ntangential_stiffness = " << number(m.tangential_stiffness)
      << "\nnormal_stiffness = " << number(m.normal_stiffness)
      << "\nnormal_damping = " << number(m.normal_damping) << "\n";
    if (particles) o << "dissipation_factor = " << number(c.contact.dissipation_factor) << "\n";
  };
  material("material", c.material, true);
  material("walls", c.walls, false);
  o << "\n[contact]\nnormal = " << q(std::string(c.contact.normal.name()))
    << "\ntangential = " << q(std::string(c.contact.tangential.name()))
    << "\nrolling = " << q(std::string(c.contact.rolling.name())) << "\n";
  o << "\n[shaking]\n";
  if (c.shaking.segments.empty()) {
    o << "amplitude = " << number(c.shaking.amplitude) << "\nangular_frequency = " << number(c.shaking.angular_frequency) << "\n";
  }
  o << "phase = " << number(c.shaking.phase) << "\n";
  for (std::size_t k = 0; k < c.shaking.segments.size(); ++k) {
    const auto& g = c.shaking.segments[k];
    o << "\n[[shaking.segment]]\namplitude = " << number(g.amplitude)
      << "\nangular_frequency = " << number(g.angular_frequency);
    if (k + 1 < c.shaking.segments.size() || g.duration > 0.0) o << "\nduration = " << number(g.duration);
    o << "\nramp = " << number(g.ramp) << "\nsnapshot_interval = " << number(g.snapshot_interval) << "\n";
  }
  o << "\n[run]\nduration = " << number(c.run.duration) << "\ntimestep = ";
  // "auto" stays "auto": under a schedule it is a step per stretch of the shaking, which
  // one number cannot say; the comment gives the smallest.
  if (c.run.timestep_auto) {
    o << "\"auto\"   # " << number(c.run.timestep) << " s where the tray is fastest";
  } else {
    o << number(c.run.timestep);
  }
  o << "\ngravity = " << number(c.run.gravity) << "\nintegrator = " << q(integrate::to_string(c.run.integrator))
    << "\nconfine_to_floor = " << b(c.run.confine_to_floor)
    << "\nmax_overlap_fraction = " << number(c.run.max_overlap_fraction)
    << "\nthreads = " << c.run.threads << "\nsteps_per_chunk = " << c.run.steps_per_chunk << "\n";
  o << "\n[study]\nparticle_friction = " << b(c.study.particle_friction)
    << "\nparticle_dissipation = " << b(c.study.particle_dissipation)
    << "\nrolling_friction = " << b(c.study.rolling_friction) << "\n";
  o << "\n[output]\nsnapshot_turning_points = " << c.output.snapshot_turning_points
    << "\nsnapshot_interval = " << number(c.output.snapshot_interval) << "\nh5md = " << b(c.output.h5md)
    << "\nvtk = " << b(c.output.vtk) << "\ncamera = " << b(c.output.camera)
    << "\ncamera_batch = " << c.output.camera_batch
    << "\nfull_snapshot_interval = " << number(c.output.full_snapshot_interval) << "\n";
  o << "\n[prepare]\n" << (c.prepare.placement == Placement::Random ? "placement = \"random\"\n" : "")
    << "layers = " << c.prepare.layers << "\nvelocity_min = " << number(c.prepare.velocity_min)
    << "\nvelocity_max = " << number(c.prepare.velocity_max)
    << "\nsettling_time = " << number(c.prepare.settling_time)
    << "\nlattice_gap = " << number(c.prepare.lattice_gap) << "\n";
  o << "\n[neighbor]\nskin = " << number(c.neighbor.skin) << "\nsort_every = " << c.neighbor.sort_every << "\n";
  auto triple = [&](const std::array<double, 3>& v) {
    return "[" + number(v[0]) + ", " + number(v[1]) + ", " + number(v[2]) + "]";
  };
  for (const auto& p : c.particle) {
    o << "\n[[particle]]\nposition = " << triple(p.position) << "\nvelocity = " << triple(p.velocity)
      << "\nangular_velocity = " << triple(p.angular_velocity) << "\nradius = " << number(p.radius) << "\n";
  }
  return o.str();
}

}  // namespace shakebox::io
