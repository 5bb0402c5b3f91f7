// The camera's compact record (output.camera): its frames are the run's own snapshots to
// binary32, at the same steps; full snapshots only at the start, each interval and the end;
// and a run stopped by a signal and resumed leaves the same frames, none twice, as one
// run straight through.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shakebox/core/snapshot.hpp"
#include "shakebox/io/h5md.hpp"
#include "shakebox/scenario/tray/camera_output.hpp"
#include "../../cli_runner.hpp"

namespace fs = std::filesystem;
using shakebox::core::Snapshot;
using shakebox::scenario::CameraRecorder;

namespace {

const std::string kTiny = std::string(SHAKEBOX_SOURCE_DIR) + "/examples/tiny.toml";
const std::string kCamera = " --set output.camera=true --set output.camera_batch=3 --set output.full_snapshot_interval=0.3";

std::vector<Snapshot> camera_frames(const fs::path& run) {
  std::vector<Snapshot> frames;
  for (const auto& file : CameraRecorder::batches(run)) {
    shakebox::io::read_h5md_frames(file, [&](Snapshot&& s) { frames.push_back(std::move(s)); });
  }
  return frames;
}

std::vector<Snapshot> snapshots(const fs::path& run) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(run / "snapshots")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Snapshot> out;
  for (const auto& f : files) out.push_back(shakebox::io::read_h5md(f));
  return out;
}

bool same_floats(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST(CameraOutput, FramesAreTheRunsSnapshotsInBinary32) {
  const auto dir = shakebox::test::scratch_dir("camera", "frames");
  const auto full = shakebox::test::run_cli("run " + kTiny + " --quiet --out " + (dir / "full").string());
  ASSERT_EQ(full.code, 0) << full.err;
  const auto cam = shakebox::test::run_cli("run " + kTiny + kCamera + " --quiet --out " + (dir / "camera").string());
  ASSERT_EQ(cam.code, 0) << cam.err;
  const auto reference = snapshots(dir / "full");
  const auto frames = camera_frames(dir / "camera");
  ASSERT_GE(reference.size(), 4u);
  ASSERT_EQ(frames.size(), reference.size());
  // ceil(frames / 3) batch files.
  EXPECT_EQ(CameraRecorder::batches(dir / "camera").size(), (frames.size() + 2) / 3);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].step, reference[k].step);
    EXPECT_EQ(frames[k].time, reference[k].time);
    EXPECT_EQ(frames[k].tray_displacement, reference[k].tray_displacement);
    for (std::size_t i = 0; i < frames[k].size(); ++i) {
      const double x = reference[k].x[i], z = reference[k].z[i];
      EXPECT_LE(std::fabs(frames[k].x[i] - x), std::ldexp(std::fabs(x), -24) + 1e-15 * std::fabs(x));
      EXPECT_LE(std::fabs(frames[k].z[i] - z), std::ldexp(std::fabs(z), -24) + 1e-15 * std::fabs(z));
    }
  }
  // Full snapshots: t = 0, the first frame after 0.3 s and after 0.6 s, the last frame.
  std::vector<std::int64_t> expected{reference.front().step};
  double before = 0.0;
  for (std::size_t k = 1; k < reference.size(); ++k) {
    const bool last = k + 1 == reference.size();
    if (last || std::floor(reference[k].time / 0.3) > std::floor(before / 0.3)) expected.push_back(reference[k].step);
    before = reference[k].time;
  }
  std::vector<std::int64_t> written;
  for (const auto& s : snapshots(dir / "camera")) written.push_back(s.step);
  EXPECT_EQ(written, expected);
  EXPECT_LT(written.size(), reference.size());
  // analyze reads the full snapshots only, and says so.
  const auto analysed = shakebox::test::run_cli("analyze " + (dir / "camera").string() + " --no-figures --out " +
                                                (dir / "analysis").string());
  ASSERT_EQ(analysed.code, 0) << analysed.err;
  EXPECT_NE(shakebox::test::slurp(dir / "analysis" / "report.md").find("camera batches (output.camera)"), std::string::npos);
  fs::remove_all(dir);
}

// A closed tray, so the resumed run also carries the end walls' candidates over (their
// list time is part of the checkpoint).
TEST(CameraOutput, AResumedRunLeavesTheSameFramesOnce) {
  const auto dir = shakebox::test::scratch_dir("camera", "resume");
  fs::create_directories(dir);
  const std::string config = (dir / "closed.toml").string();
  std::ofstream(config) << "[system]\nparticles = 120\nbox = [0.04, 0.02, 0.05]\nperiodic = []\n"
                           "radius_min = 0.0005\nradius_max = 0.0007\nseed = 3\n"
                           "[shaking]\namplitude = 0.004\nangular_frequency = 25.0\n"
                           "[run]\nduration = 2.0\ntimestep = 8.0e-6\n[prepare]\nplacement = \"random\"\n"
                           "settling_time = 0.02\n[output]\nsnapshot_turning_points = 1\ncamera = true\n"
                           "camera_batch = 2\nfull_snapshot_interval = 0.5\n";
  const auto whole = shakebox::test::run_cli("run " + config + " --quiet --out " + (dir / "whole").string());
  ASSERT_EQ(whole.code, 0) << whole.err;

  const fs::path parts = dir / "parts";
  // Stopped once a first batch is written and before the end: the frames after the
  // signal's checkpoint come again from the resumed run.
  ASSERT_EQ(shakebox::test::run_cli_until("run " + config + " --threads 1 --quiet --out " + parts.string(),
                                          [&] { return CameraRecorder::batches(parts).size() >= 2; }),
            0);
  ASSERT_TRUE(fs::exists(parts / "checkpoint.bin")) << "the run ended before the signal";
  const auto resumed = shakebox::test::run_cli("run --resume " + parts.string() + " --threads 2 --quiet");
  ASSERT_EQ(resumed.code, 0) << resumed.err;

  const auto a = camera_frames(dir / "whole"), b = camera_frames(parts);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].step, b[k].step);
    EXPECT_TRUE(same_floats(a[k].x, b[k].x)) << "frame " << k;
    EXPECT_TRUE(same_floats(a[k].y, b[k].y)) << "frame " << k;
  }
  const auto last_a = snapshots(dir / "whole").back(), last_b = snapshots(parts).back();
  EXPECT_EQ(last_a.step, last_b.step);
  EXPECT_TRUE(same_floats(last_a.vx, last_b.vx));
  EXPECT_TRUE(same_floats(last_a.wz, last_b.wz));
  fs::remove_all(dir);
}

TEST(CameraOutput, DiscardAfterRemovesOnlyLaterBatches) {
  const auto dir = shakebox::test::scratch_dir("camera", "discard");
  fs::create_directories(dir / "camera");
  for (const char* name : {"frames_000000000000.h5md", "frames_000000000100.h5md", "frames_000000000250.h5md",
                           "notes.txt", "frames_x.h5md"}) {
    std::ofstream(dir / "camera" / name) << "x";
  }
  EXPECT_EQ(CameraRecorder::batches(dir).size(), 3u);
  CameraRecorder::discard_after(dir, 100);
  const auto kept = CameraRecorder::batches(dir);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept.back().filename(), "frames_000000000100.h5md");
  EXPECT_TRUE(fs::exists(dir / "camera" / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "camera" / "frames_x.h5md"));
  fs::remove_all(dir);
}
