// Reading a run directory: run.json, snapshot listing in step order without temporaries,
// and the choice of the snapshots at one tray phase (thesis 3.5.3).
#include "shakebox/analysis/run_directory.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <numbers>

#include "shakebox/core/input_error.hpp"
#include "shakebox/io/atomic_file.hpp"

namespace shakebox::analysis {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("shakebox-rundir-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "snapshots");
  return dir;
}

TEST(ReadRunInfo, ReadsBoxPeriodicAxesAndTrayMotion) {
  const auto dir = scratch("info");
  io::write_text_atomic(dir / "run.json",
                        R"({"particles": 4000, "box": [0.4, 0.02, 0.1], "periodic": ["x", "y"], "timestep": 8e-6,
                            "duration": 20, "shaking": {"amplitude": 0.025, "angular_frequency": 20, "phase": 0.5},
                            "snapshot_interval": 0.314})");
  const RunInfo run = read_run_info(dir);
  EXPECT_EQ(run.particles, 4000u);
  EXPECT_DOUBLE_EQ(run.box.length[1], 0.02);
  EXPECT_TRUE(run.box.periodic[0]);
  EXPECT_TRUE(run.box.periodic[1]);
  EXPECT_FALSE(run.box.periodic[2]);
  EXPECT_NEAR(run.period(), 2.0 * std::numbers::pi / 20.0, 1e-15);
  EXPECT_NEAR(run.tray_phase(0.0), 0.5, 1e-15);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(ReadRunInfo, MissingOrBrokenRunJsonNamesTheFile) {
  const auto dir = scratch("broken");
  try {
    (void)read_run_info(dir);
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json"), std::string::npos);
  }
  io::write_text_atomic(dir / "run.json", R"({"box": [0.4, 0.02, 0.1]})");
  EXPECT_THROW((void)read_run_info(dir), core::InputError);  // no "shaking"
  EXPECT_THROW((void)read_run_info(dir / "nonexistent"), core::InputError);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(ListSnapshots, SortsByStepAndIgnoresTemporaries) {
  const auto dir = scratch("list");
  for (const char* name : {"snapshot_100000000.h5", "snapshot_00000010.h5", "snapshot_99999999.h5",
                           "snapshot_00000020.h5.tmp1234", "notes.txt", "snapshot_x.h5"}) {
    io::write_text_atomic(dir / "snapshots" / name, "");
  }
  const auto files = list_snapshots(dir);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].step, 10);
  EXPECT_EQ(files[1].step, 99999999);
  EXPECT_EQ(files[2].step, 100000000);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(SelectStroboscopic, KeepsOnePhaseOfBothTurningPointsAndDropsTheInitialFrame) {
  RunInfo run;
  run.angular_frequency = 20.0;
  const double pi = std::numbers::pi;
  std::vector<double> t{0.0};
  for (int k = 0; k < 10; ++k) t.push_back((0.5 * pi + k * pi) / 20.0);
  const auto s = select_stroboscopic(t, run);
  EXPECT_TRUE(s.stroboscopic);
  ASSERT_EQ(s.frames.size(), 5u);
  // Equal counts: the phase of the latest snapshot (3 pi / 2) wins.
  EXPECT_EQ(s.frames.front(), 2u);
  EXPECT_NEAR(s.phase, 1.5 * pi, 1e-9);
}

TEST(SelectStroboscopic, WithoutACommonPhaseKeepsEverything) {
  RunInfo run;
  run.angular_frequency = 20.0;
  std::vector<double> t;
  for (int k = 0; k < 40; ++k) t.push_back(0.1 * k);  // incommensurate with T = 0.314 s
  const auto s = select_stroboscopic(t, run);
  EXPECT_FALSE(s.stroboscopic);
  EXPECT_EQ(s.frames.size(), 40u);
}

}  // namespace
}  // namespace shakebox::analysis
