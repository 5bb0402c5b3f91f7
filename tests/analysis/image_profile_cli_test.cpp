// `shakebox image-profile` as users meet it: an empty folder, a bad crop or flag exit with
// code 2 and name the folder or flag; a frame of another size or an unreadable file is
// reported on stderr by name while the other frames complete, and the run writes
// analysis.json, report.md and its figures.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../cli_runner.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/figure.hpp"
#include "shakebox/io/image.hpp"
#include "shakebox/io/json.hpp"

namespace fs = std::filesystem;

namespace {

shakebox::test::CliResult run_shakebox(const std::string& args) { return shakebox::test::run_cli(args); }

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("shakebox_imgcli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A dark tray with bright bands at x in [40, 60) and [120, 150) px of 200.
shakebox::io::GreyImage frame(int width) {
  shakebox::io::GreyImage g(width, 20, 0.0f);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < width; ++x)
      if ((x >= 40 && x < 60) || (x >= 120 && x < 150)) g.at(x, y) = 0.8f;
  return g;
}

}  // namespace

TEST(ImageProfileCli, EmptyFolderExitsWithTwoAndNamesIt) {
  const fs::path empty = scratch("empty");
  const auto r = run_shakebox("image-profile " + empty.string() + " --out " + (empty / "out").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(empty.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("empty"), std::string::npos) << r.err;
  const auto missing = run_shakebox("image-profile " + (empty / "nowhere").string());
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nowhere"), std::string::npos) << missing.err;
  fs::remove_all(empty);
}

TEST(ImageProfileCli, BadCropAndFlagsExitWithTwoAndNameTheFlag) {
  const fs::path frames = scratch("flags");
  shakebox::io::write_grey_png(frames / "f0.png", frame(200));
  const std::string base = "image-profile " + frames.string() + " --out " + (frames / "out").string() + " ";
  for (const std::string& bad : {std::string("--crop 0,0,300,20"), std::string("--crop 1,2,3"),
                                 std::string("--polarity inverted"), std::string("--length -1"),
                                 std::string("--frame-interval 0"), std::string("--background ") + (frames / "no").string()}) {
    const auto r = run_shakebox(base + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(frames / "out"));
  fs::remove_all(frames);
}

TEST(ImageProfileCli, BadFramesAreNamedOthersCompleteWithReport) {
  const fs::path frames = scratch("run");
  for (int k = 0; k < 3; ++k) shakebox::io::write_grey_png(frames / ("f" + std::to_string(k) + ".png"), frame(200));
  shakebox::io::write_grey_png(frames / "f3.png", frame(180));
  std::ofstream(frames / "f4.jpg") << "not a jpeg";
  const fs::path out = frames / "out";
  const auto r = run_shakebox("image-profile " + frames.string() + " --length 0.2 --frame-interval 0.5 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("f3.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("f4.jpg"), std::string::npos) << r.err;
  const auto json = shakebox::io::Json::parse(shakebox::io::read_text(out / "analysis.json"));
  EXPECT_EQ(json.find("frames")->find("analysed")->as_number(), 3);
  EXPECT_EQ(json.find("final_stripe_count")->as_number(), 2);
  EXPECT_TRUE(fs::exists(out / "report.md"));
  EXPECT_TRUE(fs::exists(out / "space_time.png"));
  if (shakebox::io::gnuplot_available()) {
    for (const char* f : {"density_map.png", "profile_final.png", "stripe_count.png"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  fs::remove_all(frames);
}
