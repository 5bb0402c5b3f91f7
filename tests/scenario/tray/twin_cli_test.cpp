// A 1-s twin of a small closed tray, end to end as a user runs the experiment's: seeds
// resampled from table 2.1, placed at random, fluidised and then shaken by a schedule with
// the automatic time step, each snapshot drawn by `shakebox render` and the frames turned
// into brightness profiles by `shakebox image-profile`. The example of the hour-long twin,
// examples/experiment.toml, is valid and lays its 4800 seeds.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../../cli_runner.hpp"
#include "shakebox/io/config.hpp"
#include "shakebox/io/h5md.hpp"
#include "shakebox/io/image.hpp"
#include "shakebox/scenario/tray/random_placement.hpp"

namespace shakebox::scenario {
namespace {

namespace fs = std::filesystem;

TEST(Twin, ASmallClosedTrayRunsThroughRenderAndImageProfile) {
  const auto dir = test::scratch_dir("twin", "small");
  fs::create_directories(dir / "frames");
  std::ofstream(dir / "twin.toml")
      << "[system]\nparticles = 250\nbox = [0.1, 0.04, 0.05]\nperiodic = []\nradius_distribution = \"empirical\"\n"
         "radius_values = [0.00116, 0.00102, 0.000925, 0.00115, 0.00121, 0.0009, 0.001115, 0.00118, 0.001085, 0.00117,"
         " 0.00106, 0.001055, 0.001265, 0.00095, 0.000895, 0.001075, 0.00117, 0.001095, 0.000925, 0.001025]\n"
         "[[shaking.segment]]\nfrequency = 5.0\namplitude = 0.01\nduration = 0.4\nramp = 0.1\n"
         "[[shaking.segment]]\nfrequency = 3.0\namplitude = 0.005\nramp = 0.1\n"
         "[run]\nduration = 1.0\ntimestep = \"auto\"\nthreads = 1\n"
         "[prepare]\nplacement = \"random\"\nsettling_time = 0.05\n[output]\nsnapshot_turning_points = 1\n";
  const auto run = test::run_cli("run " + (dir / "twin.toml").string() + " --out " + (dir / "run").string() + " --quiet");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(test::slurp(dir / "run" / "run.log").find("run.timestep = \"auto\""), std::string::npos);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "run" / "snapshots")) {
    if (e.path().extension() != ".h5") continue;
    const auto png = dir / "frames" / (e.path().stem().string() + ".png");
    const auto r = test::run_cli("render " + e.path().string() + " --out " + png.string());
    ASSERT_EQ(r.code, 0) << r.err;
    ++frames;
  }
  ASSERT_GE(frames, 5);  // t = 0 and the turning points of both segments
  const auto profile = test::run_cli("image-profile " + (dir / "frames").string() + " --length 0.1 --frame-interval 0.1667 "
                                     "--grain-diameter 0.00214 --no-figures --out " + (dir / "profile").string());
  ASSERT_EQ(profile.code, 0) << profile.err;
  const io::Json j = io::Json::parse(test::slurp(dir / "profile" / "analysis.json"));
  const io::Json* used = j.find("frames");
  ASSERT_NE(used, nullptr);
  EXPECT_EQ(static_cast<int>(test::json_number(*used, "analysed")), frames);
  // And the comparison with the experiment, figures included (with gnuplot, the frames on
  // the tray's axes; without, the bare frames).
  const auto compared = test::run_cli("experiment " + (dir / "run").string() + " --recording-start 0.5 --out " +
                                      (dir / "compared").string());
  ASSERT_EQ(compared.code, 0) << compared.err;
  for (const char* figure : {"frames_first_5s.png", "frames_start_end.png"}) {
    const io::GreyImage image = io::read_grey_image(dir / "compared" / figure);
    EXPECT_GT(image.width, 0) << figure;
  }
  EXPECT_NE(test::slurp(dir / "compared" / "report.md").find("| stripes at 10 s | 12 |"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Twin, RenderDrawsAClosedTrayInItsOwnFrame) {
  // One sphere touching the end wall at x = lx, the tray displaced by +1 cm: in the lab
  // frame it lies beyond lx, off a frame of [0, lx]; the camera frames the tray.
  core::Snapshot s;
  s.box = {{0.05, 0.02, 0.05}, {false, false, false}};
  s.tray_displacement = 0.01;
  s.id = {0};
  s.radius = {0.001};
  s.x = {0.05 - 0.001 + 0.01};
  s.y = {0.01};
  s.z = {0.001};
  for (auto* v : {&s.vx, &s.vy, &s.vz, &s.wx, &s.wy, &s.wz}) *v = {0.0};
  const auto dir = test::scratch_dir("twin", "render");
  fs::create_directories(dir);
  io::write_h5md(dir / "s.h5", s);
  const auto r = test::run_cli("render " + (dir / "s.h5").string() + " --out " + (dir / "s.png").string());
  ASSERT_EQ(r.code, 0) << r.err;
  const io::GreyImage image = io::read_grey_image(dir / "s.png");
  // The disc spans the last 2 mm = 5 px (2560 px/m) at the right edge, mid-height.
  const int y = image.height / 2;
  EXPECT_GT(image.value[static_cast<std::size_t>(y * image.width + image.width - 3)], 0.5f);
  EXPECT_LT(image.value[static_cast<std::size_t>(y * image.width + image.width / 2)], 0.1f);
  fs::remove_all(dir);
}

TEST(Twin, TheExperimentsExampleIsValidAndLaysItsSeeds) {
  const io::Config c = io::load_config(std::string(SHAKEBOX_SOURCE_DIR) + "/examples/experiment.toml");
  EXPECT_EQ(c.system.particles, 4800);
  EXPECT_FALSE(c.system.periodic[0] || c.system.periodic[1]);
  ASSERT_EQ(c.shaking.segments.size(), 3u);
  EXPECT_TRUE(c.run.timestep_auto);
  EXPECT_EQ(random_sample(c).size(), 4800u);
}

}  // namespace
}  // namespace shakebox::scenario
