// run.timestep = "auto" under a schedule: each stretch of the shaking takes 1/16 of the
// collision duration at its own largest tray speed (eq. 3.19: tau ~ v^(-1/5)), a slower
// segment only after its ramp; the run's frames carry the clock's times, run.json says
// the steps, and a run stopped after a change of step and resumed gives the same bits.
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "shakebox/analysis/run_directory.hpp"
#include "shakebox/io/collision_time.hpp"
#include "shakebox/io/config.hpp"
#include "shakebox/io/h5md.hpp"
#include "shakebox/scenario/tray_motion.hpp"
#include "../../cli_runner.hpp"
#include "../../same_bits.hpp"

namespace fs = std::filesystem;
using namespace shakebox;

namespace {

// A closed tray: 0.3 s at 40 rad/s and 4 mm, then 20 rad/s and 2 mm reached over 0.1 s;
// 6 s in all, long enough for the signal to land after the change and before the end.
const std::string kTray =
    "[system]\nparticles = 120\nbox = [0.04, 0.02, 0.05]\nperiodic = []\nradius_min = 0.0005\n"
    "radius_max = 0.0007\nseed = 3\n"
    "[[shaking.segment]]\nangular_frequency = 40.0\namplitude = 0.004\nduration = 0.3\n"
    "[[shaking.segment]]\nangular_frequency = 20.0\namplitude = 0.002\nramp = 0.1\n"
    "[run]\nduration = 6.0\ntimestep = \"auto\"\n[prepare]\nplacement = \"random\"\nsettling_time = 0.02\n"
    "[output]\nsnapshot_turning_points = 1\n";

}  // namespace

TEST(StepPerStretch, EachStretchTakesItsOwnStepAndTheSlowerOneAfterItsRamp) {
  const io::Config c = io::parse_config(kTray, "stretch.toml", {});
  const sim::StepClock clock = scenario::run_clock(c);
  // Three stretches: the first segment (A omega = 0.16 m/s), the second's ramp (bounded
  // by 1.5 |dA| / ramp + the larger A omega = 0.19 m/s, the tray's fastest: the run's own
  // smallest step), then the second segment after its ramp (0.04 m/s) from t = 0.4 s.
  ASSERT_EQ(clock.pieces().size(), 3u);
  const auto& first = clock.pieces()[0], & ramp = clock.pieces()[1], & slow = clock.pieces()[2];
  const auto step_at_speed = [&](double v) { return io::collision_time_at(c, v) / io::kAutoStepsPerCollision; };
  EXPECT_EQ(first.timestep, step_at_speed(0.004 * 40.0));
  EXPECT_EQ(ramp.timestep, c.run.timestep);
  EXPECT_EQ(ramp.first_step, std::llround(0.3 / first.timestep));
  EXPECT_EQ(slow.first_step, ramp.first_step + std::llround((0.4 - ramp.start_time) / ramp.timestep));
  // Hertz: tau ~ v^(-1/5) at v = 2 A omega.
  EXPECT_NEAR(slow.timestep / first.timestep, std::pow((0.004 * 40.0) / (0.002 * 20.0), 0.2), 1e-12);
  EXPECT_NEAR(ramp.timestep / first.timestep, std::pow((0.004 * 40.0) / (0.03 + 0.004 * 40.0), 0.2), 1e-12);

  // A number keeps one step throughout, schedule or not.
  const io::Config fixed = io::parse_config(kTray, "stretch.toml", {"run.timestep=1e-5"});
  EXPECT_EQ(scenario::run_clock(fixed).pieces().size(), 1u);
  // "auto" survives the resolved config, so a resumed run has the same clock.
  const io::Config again = io::parse_config(io::resolved_toml(c), "resolved.toml", {});
  EXPECT_TRUE(again.run.timestep_auto);
  EXPECT_EQ(io::resolved_toml(again), io::resolved_toml(c));
}

TEST(StepPerStretch, FramesCarryTheClocksTimesAndAResumedRunTheSameBits) {
  const auto dir = test::scratch_dir("stretch", "resume");
  fs::create_directories(dir);
  const std::string config = (dir / "stretch.toml").string();
  std::ofstream(config) << kTray;
  const auto whole = test::run_cli("run " + config + " --quiet --out " + (dir / "whole").string());
  ASSERT_EQ(whole.code, 0) << whole.err;

  const sim::StepClock clock = scenario::run_clock(io::parse_config(kTray, "stretch.toml", {}));
  const analysis::RunInfo run = analysis::read_run_info(dir / "whole");
  ASSERT_EQ(run.timesteps.size(), 3u);
  const auto files = analysis::list_snapshots(dir / "whole");
  ASSERT_GT(files.size(), 10u);
  const std::int64_t change = clock.pieces()[2].first_step;
  EXPECT_GT(files.back().step, change);
  for (const auto& f : files) {
    const auto s = io::read_h5md(f.path);
    EXPECT_EQ(s.time, clock.time_at(f.step)) << f.step;
    EXPECT_EQ(run.time_of(f.step), s.time) << f.step;
  }

  // Stopped once a frame after the change is written, then resumed on another thread count.
  const fs::path parts = dir / "parts";
  const auto past_change = [&] {
    std::error_code ec;
    if (!fs::is_directory(parts / "snapshots", ec)) return false;
    const auto written = analysis::list_snapshots(parts);
    return !written.empty() && written.back().step > change;
  };
  ASSERT_EQ(test::run_cli_until("run " + config + " --threads 1 --quiet --out " + parts.string(), past_change), 0);
  ASSERT_TRUE(fs::exists(parts / "checkpoint.bin")) << "the run ended before the signal";
  const auto resumed = test::run_cli("run --resume " + parts.string() + " --threads 2 --quiet");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  const auto a = io::read_h5md(files.back().path);
  const auto b = io::read_h5md(analysis::list_snapshots(parts).back().path);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_TRUE(test::same_bits(a.x, b.x));
  EXPECT_TRUE(test::same_bits(a.vz, b.vz));
  EXPECT_TRUE(test::same_bits(a.wy, b.wy));
  fs::remove_all(dir);
}
