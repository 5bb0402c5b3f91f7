// End to end: `analyze_run` over a synthetic run directory whose answers are known (four
// bands forming between 1 s and 2.5 s, rolling by (2/7) A), with a truncated, a foreign and
// a missing snapshot among the good ones; and over a real tiny run when examples/tiny.toml
// exists.
#include "shakebox/analysis/analyze_run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "shakebox/core/input_error.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/figure.hpp"
#include "synthetic_run.hpp"

namespace shakebox::analysis {
namespace {

std::filesystem::path scratch(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("shakebox-analyze-test-" + std::to_string(::getpid()) + "-" + name);
}

double number(const io::Json& j, std::string_view key) { return j.find(key)->as_number(); }

TEST(AnalyzeRun, SyntheticRunGivesItsStripesOnsetAndRollingDisplacement) {
  const auto dir = scratch("synthetic");
  const testing::SyntheticRun spec;
  const auto files = testing::write_synthetic_run(dir, spec);
  // A truncated copy, a file that is not HDF5, a dangling link and a temporary.
  const std::string good = io::read_text(files[3]);
  io::write_text_atomic(dir / "snapshots" / "snapshot_00050001.h5", good.substr(0, good.size() / 2));
  io::write_text_atomic(dir / "snapshots" / "snapshot_00050002.h5", "not a snapshot\n");
  std::filesystem::create_symlink(dir / "nowhere.h5", dir / "snapshots" / "snapshot_00050003.h5");
  io::write_text_atomic(dir / "snapshots" / "snapshot_00050004.h5.tmp99", good);

  AnalyzeOptions options;
  options.plateau_windows = {{0.0, 0.9}, {3.0, 5.0}};
  options.figures = io::gnuplot_available();
  const auto started = std::chrono::steady_clock::now();
  const io::Json j = analyze_run(dir, dir / "analysis", options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  // Seconds, not minutes (the issue's budget), with room for a shared, loaded machine.
  EXPECT_LT(seconds, 60.0);

  const io::Json& snaps = *j.find("snapshots");
  EXPECT_EQ(number(snaps, "analysed"), static_cast<double>(files.size()));
  const auto& skipped = snaps.find("skipped")->as_array();
  ASSERT_EQ(skipped.size(), 3u);
  for (const auto& s : skipped) {
    EXPECT_NE(s.find("file")->as_string().find("snapshot_0005000"), std::string::npos);
    EXPECT_FALSE(s.find("reason")->as_string().empty());
  }
  EXPECT_TRUE(snaps.find("stroboscopic")->as_bool());

  EXPECT_EQ(number(j, "final_stripe_count"), 4.0);
  ASSERT_TRUE(j.find("onset_time")->is_number());
  EXPECT_GT(number(j, "onset_time"), 1.0);
  EXPECT_LT(number(j, "onset_time"), 2.6);
  EXPECT_EQ(j.find("stripe_count")->find("count")->as_array().size(),
            j.find("stripe_count")->find("time_s")->as_array().size());
  // Bands gather from a uniform layer: they merge, none splits.
  EXPECT_EQ(number(*j.find("stripe_events"), "splits"), 0.0);

  const io::Json& msd = *j.find("msd");
  EXPECT_EQ(msd.find("interval")->as_string(), "half-period");
  const auto& plateaus = j.find("msd_plateaus")->as_array();
  ASSERT_EQ(plateaus.size(), 2u);
  for (const auto& p : plateaus) EXPECT_NEAR(number(p, "value_m2"), spec.half_period_d(), 0.05 * spec.half_period_d());
  // Over whole periods only the slow gas drift is left.
  const auto& period_d = msd.find("period")->find("D_m2")->as_array();
  EXPECT_LT(period_d.back().as_number(), 0.01 * spec.half_period_d());

  // Radii are assigned at random to bands and gas: no segregation.
  EXPECT_NEAR(number(*j.find("radius"), "relative_change_percent"), 0.0, 3.0);
  EXPECT_TRUE(j.find("tracer")->find("found")->as_bool());

  const auto out = dir / "analysis";
  EXPECT_EQ(io::Json::parse(io::read_text(out / "analysis.json")).dump(), j.dump());
  const std::string report = io::read_text(out / "report.md");
  EXPECT_NE(report.find("snapshot_00050002.h5"), std::string::npos);
  for (const char* f : {"density_map.h5", "density_map.csv", "stripes.csv", "msd_half_period.csv", "profile_final.csv",
                        "tracer.csv", "radius_distribution.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  if (options.figures) {
    EXPECT_TRUE(j.find("warnings")->as_array().empty()) << j.find("warnings")->dump();
    for (const char* f : {"density_map.png", "msd.png", "top_view.png", "side_view_closeup.png"}) {
      EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
      EXPECT_NE(report.find(std::string("(") + f + ")"), std::string::npos) << f;
    }
  }
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(AnalyzeRun, OneSnapshotPerPeriodFallsBackToFullPeriodsAndSaysSo) {
  const auto dir = scratch("per-period");
  testing::SyntheticRun spec;
  spec.particles = 400;
  spec.duration = 2.0;
  spec.every_turning_point = false;
  testing::write_synthetic_run(dir, spec);
  AnalyzeOptions options;
  options.figures = false;
  const io::Json j = analyze_run(dir, dir / "analysis", options);
  EXPECT_EQ(j.find("msd")->find("interval")->as_string(), "period");
  EXPECT_TRUE(j.find("msd")->find("half_period")->is_null());
  const auto& notes = j.find("notes")->as_array();
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.front().as_string().find("snapshot_turning_points"), std::string::npos);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(AnalyzeRun, FurtherSamplesAreAveragedIntoD) {
  const auto dir = scratch("samples");
  testing::SyntheticRun spec;
  spec.particles = 400;
  spec.duration = 1.0;
  testing::write_synthetic_run(dir / "a", spec);
  testing::write_synthetic_run(dir / "b", spec);
  AnalyzeOptions options;
  options.figures = false;
  options.samples = {dir / "b"};
  const io::Json j = analyze_run(dir / "a", dir / "analysis", options);
  const io::Json& msd = *j.find("msd");
  EXPECT_EQ(number(msd, "samples"), 2.0);
  // Both samples roll alike, so the average is the rolling value itself.
  for (const auto& d : msd.find("D_m2")->as_array()) EXPECT_NEAR(d.as_number(), spec.half_period_d(), 0.05 * spec.half_period_d());
  EXPECT_NE(io::read_text(dir / "analysis" / "msd_half_period.csv").find(",2,"), std::string::npos);
  EXPECT_EQ(j.find("final_stripe_count_samples")->find("counts")->as_array().size(), 2u);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(AnalyzeRun, NoReadableSnapshotIsAnErrorAndNoRunJsonABadInput) {
  const auto dir = scratch("empty");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "snapshots");
  EXPECT_THROW((void)analyze_run(dir, dir / "analysis", {}), core::InputError);
  io::write_text_atomic(dir / "run.json", R"({"box": [0.4, 0.02, 0.1], "periodic": ["x"],
                                              "shaking": {"amplitude": 0.025, "angular_frequency": 20}})");
  io::write_text_atomic(dir / "snapshots" / "snapshot_00000001.h5", "garbage");
  try {
    (void)analyze_run(dir, dir / "analysis", {});
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("snapshot_00000001.h5"), std::string::npos) << e.what();
  }
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(AnalyzeRun, RealTinyRun) {
  const std::filesystem::path config = std::filesystem::path(SHAKEBOX_SOURCE_DIR) / "examples" / "tiny.toml";
  if (!std::filesystem::exists(config)) GTEST_SKIP() << "examples/tiny.toml not there yet";
  const auto dir = scratch("tiny");
  std::filesystem::remove_all(dir);
  // A quarter of a second: the initial frame and both turning points of the first period.
  // One thread: OpenMP threads spinning on a loaded machine only slow a run this small.
  const std::string command = std::string("'") + SHAKEBOX_BINARY + "' run '" + config.string() +
                              "' --quiet --threads 1 --set run.duration=0.25 --out '" + (dir / "run").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  AnalyzeOptions options;
  options.figures = false;
  const io::Json j = analyze_run(dir / "run", dir / "analysis", options);
  EXPECT_GE(number(*j.find("snapshots"), "analysed"), 3.0);
  EXPECT_TRUE(j.find("snapshots")->find("skipped")->as_array().empty());
  EXPECT_TRUE(j.find("final_stripe_count")->is_number());
  EXPECT_FALSE(j.find("msd")->find("D_m2")->as_array().empty());
  EXPECT_TRUE(std::filesystem::exists(dir / "analysis" / "report.md"));
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shakebox::analysis
