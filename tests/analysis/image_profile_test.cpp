// The experiment's image pipeline (thesis 2.2.5) on synthetic camera frames made here: two
// bright bands at known places over a background with a brightness gradient come back as
// two stripes at those places once the averaged background is subtracted; a flat field
// divides out uneven lighting; PNG, BMP and JPEG read alike; and bad input is named.
#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "shakebox/analysis/image_frames.hpp"
#include "shakebox/analysis/image_profile.hpp"
#include "shakebox/analysis/image_profile_run.hpp"
#include "shakebox/core/input_error.hpp"
#include "shakebox/core/rng.hpp"
#include "shakebox/io/atomic_file.hpp"
#include "shakebox/io/image.hpp"

namespace fs = std::filesystem;
using shakebox::analysis::CropBox;
using shakebox::analysis::ImageProfileOptions;
using shakebox::io::GreyImage;

namespace {

constexpr int kW = 400, kH = 60;   // 1 mm per pixel over a 0.4 m tray
constexpr double kLength = 0.4;    // [m]

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("shakebox_image_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// The empty tray: darker at the left end, brighter at the right (uneven LED lighting).
float tray(int x) { return 0.15f + 0.35f * static_cast<float>(x) / kW; }

// Bands of grains at x in [80, 120) and [250, 300) px, i.e. centred at 0.100 and 0.275 m,
// plus a few loose grains in between; the tray shows through between the grains.
GreyImage frame(std::uint64_t seed, int width = kW) {
  shakebox::core::Rng rng(seed);
  GreyImage img(width, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < width; ++x) {
      const bool band = (x >= 80 && x < 120) || (x >= 250 && x < 300);
      const bool loose = !band && rng.uniform() < 0.02;
      img.at(x, y) = tray(x) + (band ? 0.4f : loose ? 0.3f : 0.0f) + 0.02f * static_cast<float>(rng.uniform() - 0.5);
    }
  return img;
}

GreyImage background(std::uint64_t seed) {
  shakebox::core::Rng rng(seed);
  GreyImage img(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) img.at(x, y) = tray(x) + 0.02f * static_cast<float>(rng.uniform() - 0.5);
  return img;
}

void write_frames(const fs::path& dir, int n, std::uint64_t seed0) {
  for (int k = 0; k < n; ++k) shakebox::io::write_grey_png(dir / ("frame_" + std::to_string(k) + ".png"), frame(seed0 + k));
}

ImageProfileOptions options_for(const fs::path& frames) {
  ImageProfileOptions o;
  o.frames_dir = frames;
  o.length = kLength;
  o.frame_interval = 0.25;
  o.figures = false;
  o.threads = 2;
  return o;
}

std::vector<double> final_centres(const shakebox::io::Json& json) {
  std::vector<double> c;
  for (const auto& s : json.find("final_stripes")->as_array()) c.push_back(s.find("center_m")->as_number());
  return c;
}

}  // namespace

TEST(ImageFrames, NaturalOrderComparesNumbersAsNumbers) {
  using shakebox::analysis::natural_less;
  EXPECT_TRUE(natural_less("frame_9.png", "frame_10.png"));
  EXPECT_FALSE(natural_less("frame_10.png", "frame_9.png"));
  EXPECT_TRUE(natural_less("frame_009.png", "frame_010.png"));
  EXPECT_TRUE(natural_less("a.png", "b.png"));
  EXPECT_TRUE(natural_less("img2.bmp", "img2a.bmp"));
  EXPECT_FALSE(natural_less("x1", "x1"));
}

TEST(ImageFrames, ListsImagesInNaturalOrderAndNamesAnEmptyFolder) {
  const fs::path dir = scratch("list");
  for (const char* f : {"f10.png", "f9.bmp", "f100.JPG", "notes.txt", ".hidden.png"}) std::ofstream(dir / f) << "x";
  const auto frames = shakebox::analysis::list_frames(dir, "FRAMES_DIR");
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].filename(), "f9.bmp");
  EXPECT_EQ(frames[2].filename(), "f100.JPG");
  const fs::path empty = scratch("empty");
  try {
    (void)shakebox::analysis::list_frames(empty, "FRAMES_DIR");
    FAIL() << "an empty folder must be refused";
  } catch (const shakebox::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(empty.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)shakebox::analysis::list_frames(empty / "missing", "--background"), shakebox::core::InputError);
  fs::remove_all(dir);
  fs::remove_all(empty);
}

TEST(ImageProfile, CropParsingNamesTheFlag) {
  const CropBox c = shakebox::analysis::parse_crop("10, 5,390,55");
  EXPECT_EQ(c.x0, 10);
  EXPECT_EQ(c.y1, 55);
  EXPECT_EQ(c.width(), 380);
  for (const char* bad : {"1,2,3", "a,b,c,d", "10,5,5,55", "1,2,3,4,5", "-1,0,10,10"}) {
    try {
      (void)shakebox::analysis::parse_crop(bad);
      FAIL() << bad;
    } catch (const shakebox::core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--crop"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(shakebox::analysis::check_crop({0, 0, 500, 60}, kW, kH), shakebox::core::InputError);
  EXPECT_NO_THROW(shakebox::analysis::check_crop({0, 0, 400, 60}, kW, kH));
}

TEST(ImageProfile, GreyscaleOfColourFormatsMatchesBt601) {
  const fs::path dir = scratch("formats");
  // One colour pixel block: R = 200, G = 100, B = 50 -> 0.299*200 + 0.587*100 + 0.114*50 = 124.2.
  std::vector<unsigned char> rgb(8 * 8 * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = 200;
    rgb[i + 1] = 100;
    rgb[i + 2] = 50;
  }
  ASSERT_NE(stbi_write_png((dir / "c.png").c_str(), 8, 8, 3, rgb.data(), 8 * 3), 0);
  ASSERT_NE(stbi_write_bmp((dir / "c.bmp").c_str(), 8, 8, 3, rgb.data()), 0);
  ASSERT_NE(stbi_write_jpg((dir / "c.jpg").c_str(), 8, 8, 3, rgb.data(), 95), 0);
  for (const char* f : {"c.png", "c.bmp", "c.jpg"}) {
    const GreyImage g = shakebox::io::read_grey_image(dir / f);
    EXPECT_EQ(g.width, 8);
    EXPECT_NEAR(g.at(4, 4), 124.2 / 255.0, f == std::string("c.jpg") ? 0.02 : 1e-3) << f;
  }
  std::ofstream(dir / "broken.png") << "not an image";
  try {
    (void)shakebox::io::read_grey_image(dir / "broken.png");
    FAIL();
  } catch (const shakebox::io::ImageError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.png"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(ImageProfile, BackgroundSubtractionGivesBackTheBandsAtTheirPlaces) {
  const fs::path frames = scratch("bands"), bg = scratch("bands_bg"), out = scratch("bands_out");
  write_frames(frames, 6, 100);
  for (int k = 0; k < 4; ++k) shakebox::io::write_grey_png(bg / ("bg_" + std::to_string(k) + ".png"), background(k));
  ImageProfileOptions o = options_for(frames);
  o.background_dir = bg;
  const auto json = shakebox::analysis::run_image_profile(o, out);
  EXPECT_EQ(json.find("frames")->find("analysed")->as_number(), 6);
  EXPECT_EQ(json.find("final_stripe_count")->as_number(), 2);
  const auto centres = final_centres(json);
  ASSERT_EQ(centres.size(), 2u);
  EXPECT_NEAR(centres[0], 0.100, 0.002);
  EXPECT_NEAR(centres[1], 0.275, 0.002);
  const auto& widths = json.find("final_stripes")->as_array();
  EXPECT_NEAR(widths[0].find("width_m")->as_number(), 0.040, 0.002);
  EXPECT_NEAR(widths[1].find("width_m")->as_number(), 0.050, 0.002);
  for (const auto& c : json.find("stripe_count")->find("count")->as_array()) EXPECT_EQ(c.as_number(), 2);
  EXPECT_DOUBLE_EQ(json.find("stripe_count")->find("time_s")->as_array()[5].as_number(), 1.25);
  EXPECT_DOUBLE_EQ(json.find("onset_time")->as_number(), 0.0);
  for (const char* f : {"profiles.csv", "profiles.h5", "density_map.h5", "frames.csv", "stripe_count.csv", "stripes.csv",
                        "stripe_events.csv", "space_time.png", "analysis.json", "report.md"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // Without the background the gradient swamps the bands: the whole tray reads as one stripe.
  ImageProfileOptions raw = options_for(frames);
  const auto none = shakebox::analysis::run_image_profile(raw, scratch("bands_raw"));
  EXPECT_EQ(none.find("final_stripe_count")->as_number(), 1);
  for (const auto& d : {frames, bg, out, scratch("bands_raw")}) fs::remove_all(d);
}

TEST(ImageProfile, CropRestrictsTheTrayAndItsLength) {
  const fs::path frames = scratch("crop"), bg = scratch("crop_bg"), out = scratch("crop_out");
  write_frames(frames, 2, 7);
  shakebox::io::write_grey_png(bg / "bg.png", background(1));
  ImageProfileOptions o = options_for(frames);
  o.background_dir = bg;
  o.crop = CropBox{200, 10, 400, 50};  // only the second band, at 50..100 px of the crop
  o.length = 0.2;
  const auto json = shakebox::analysis::run_image_profile(o, out);
  const auto centres = final_centres(json);
  ASSERT_EQ(centres.size(), 1u);
  EXPECT_NEAR(centres[0], 0.075, 0.002);
  fs::remove_all(frames);
  fs::remove_all(bg);
  fs::remove_all(out);
}

TEST(ImageProfile, FlatFieldDividesOutUnevenLighting) {
  // Grains cover every other pixel evenly; the light falls from 1 at the left to 1/3 at the right.
  const auto light = [](int x) { return 1.0f - 0.667f * static_cast<float>(x) / kW; };
  GreyImage lit(kW, kH), empty(kW, kH), white(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      empty.at(x, y) = 0.1f * light(x);
      lit.at(x, y) = light(x) * ((x + y) % 2 == 0 ? 0.7f : 0.1f);
      white.at(x, y) = 0.9f * light(x);
    }
  shakebox::analysis::ProfileSetup setup;
  setup.width = kW;
  setup.height = kH;
  setup.crop = {0, 0, kW, kH};
  setup.background = empty;
  const auto uneven = shakebox::analysis::brightness_profile(lit, setup, "lit.png");
  EXPECT_NEAR(uneven.front() / uneven.back(), 3.0, 0.1);
  for (const GreyImage* flat : {&white, &empty}) {  // a white sheet, or the empty tray itself
    setup.flat = shakebox::analysis::normalised_flat(*flat, setup.crop);
    const auto even = shakebox::analysis::brightness_profile(lit, setup, "lit.png");
    EXPECT_NEAR(even.front() / even.back(), 1.0, 0.01);
  }
}

TEST(ImageProfile, BadFramesAreSkippedAndNamedTheOthersComplete) {
  const fs::path frames = scratch("bad"), out = scratch("bad_out");
  write_frames(frames, 4, 30);
  shakebox::io::write_grey_png(frames / "frame_2.png", frame(5, 300));  // another size
  std::ofstream(frames / "frame_3.png") << "truncated";                 // unreadable
  const auto json = shakebox::analysis::run_image_profile(options_for(frames), out);
  EXPECT_EQ(json.find("frames")->find("files")->as_number(), 4);
  EXPECT_EQ(json.find("frames")->find("analysed")->as_number(), 2);
  const auto& skipped = json.find("frames")->find("skipped")->as_array();
  ASSERT_EQ(skipped.size(), 2u);
  EXPECT_NE(skipped[0].find("reason")->as_string().find("frame_2.png"), std::string::npos);
  EXPECT_NE(skipped[0].find("reason")->as_string().find("300 x 60"), std::string::npos);
  EXPECT_NE(skipped[1].find("reason")->as_string().find("frame_3.png"), std::string::npos);
  const std::string report = shakebox::io::read_text(out / "report.md");
  EXPECT_NE(report.find("frame_3.png"), std::string::npos);
  fs::remove_all(frames);
  fs::remove_all(out);
}

TEST(ImageProfile, FatalInputIsRefusedNamingFileOrFlag) {
  const fs::path frames = scratch("fatal"), bg = scratch("fatal_bg"), out = scratch("fatal_out");
  write_frames(frames, 2, 1);
  const auto message = [&](const ImageProfileOptions& o) -> std::string {
    try {
      (void)shakebox::analysis::run_image_profile(o, out);
    } catch (const shakebox::core::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  ImageProfileOptions o = options_for(frames);
  o.crop = CropBox{0, 0, 401, 60};
  EXPECT_NE(message(o).find("--crop"), std::string::npos) << message(o);
  o = options_for(frames);
  shakebox::io::write_grey_png(bg / "a.png", background(1));
  shakebox::io::write_grey_png(bg / "b.png", frame(1, 300));
  o.background_dir = bg;
  EXPECT_NE(message(o).find("b.png"), std::string::npos) << message(o);
  o = options_for(scratch("fatal_empty"));
  EXPECT_NE(message(o).find("empty"), std::string::npos) << message(o);
  // Every frame unreadable: nothing to analyse is bad input too.
  const fs::path junk = scratch("fatal_junk");
  std::ofstream(junk / "a.png") << "x";
  std::ofstream(junk / "b.jpg") << "y";
  o = options_for(junk);
  EXPECT_NE(message(o).find("a.png"), std::string::npos) << message(o);
  for (const auto& d : {frames, bg, out, scratch("fatal_empty"), junk}) fs::remove_all(d);
}
