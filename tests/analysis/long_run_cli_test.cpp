// `shakebox long-run RUN_DIR` as a user meets it: the stripe tracks, lifetimes and the
// density-map autocorrelation of a run, with figures; a missing run exits with code 2.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "shakebox/io/json.hpp"
#include "synthetic_run.hpp"

namespace {

namespace fs = std::filesystem;

int shakebox(const std::string& args) {
  const int status = std::system((std::string(SHAKEBOX_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(LongRunCli, WritesTracksLifetimesAutocorrelationAndFigures) {
  const auto dir = fs::temp_directory_path() / ("shakebox_long_run_cli_" + std::to_string(::getpid()));
  shakebox::testing::SyntheticRun spec;
  spec.particles = 1000;
  spec.duration = 3.0;
  spec.every_turning_point = false;
  shakebox::testing::write_synthetic_run(dir, spec);
  ASSERT_EQ(shakebox("long-run " + dir.string()), 0);
  const auto out = dir / "long_run";
  for (const char* f : {"long_run.json", "stripe_tracks.csv", "stripe_count.csv", "density_autocorrelation.csv",
                        "stripe_tracks.png", "density_autocorrelation.png", "density_map.h5", "tracer.csv",
                        "density_map_split.png", "tracer.png"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  const auto j = shakebox::io::Json::parse(shakebox::io::read_text(out / "long_run.json"));
  EXPECT_DOUBLE_EQ(j.find("density_autocorrelation")->find("C")->as_array()[0].as_number(), 1.0);
  EXPECT_EQ(shakebox("long-run " + (dir / "missing").string()), 2);
  fs::remove_all(dir);
}

}  // namespace
