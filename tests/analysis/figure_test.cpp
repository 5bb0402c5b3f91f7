// Figures through gnuplot (io/figure.hpp, analysis/particle_view.hpp): a line plot, a heat
// map with a gap and a particle view come out as PNG files; a missing gnuplot is an error
// that says so, never a silently absent figure.
#include "shakebox/io/figure.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "shakebox/analysis/particle_view.hpp"

namespace shakebox {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("shakebox-figure-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

bool is_png(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG" && std::filesystem::file_size(file) > 1000;
}

TEST(Figure, LinePlotAndHeatMapArePngFiles) {
  if (!io::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const auto dir = scratch("plots");
  io::LinePlot lines{"A sine, with a gap", "t [s]", "x [m]", {}, false, false, 800, 500};
  io::Series s{{}, {}, "x(t) = sin t", "lines"};
  for (int k = 0; k < 100; ++k) {
    s.x.push_back(0.1 * k);
    s.y.push_back(k == 50 ? NAN : std::sin(0.1 * k));
  }
  lines.series.push_back(s);
  io::plot_lines(lines, dir / "lines.png");
  EXPECT_TRUE(is_png(dir / "lines.png"));

  io::HeatMap map{"A map", "x [m]", "t [s]", "value", {}, {}, {}, 800, 600};
  for (int ix = 0; ix < 40; ++ix) map.x.push_back(0.01 * ix + 0.005);
  for (int iy = 0; iy < 10; ++iy) map.y.push_back(0.3 * iy);
  for (int iy = 0; iy < 10; ++iy) {
    for (int ix = 0; ix < 40; ++ix) map.z.push_back(iy == 4 ? NAN : ix * iy);
  }
  io::plot_heatmap(map, dir / "map.png");
  EXPECT_TRUE(is_png(dir / "map.png"));
  map.y[9] = 5.0;  // irregular rows are drawn cell by cell
  io::plot_heatmap(map, dir / "irregular.png");
  EXPECT_TRUE(is_png(dir / "irregular.png"));
  // Nothing but the figures is left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 3);
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(Figure, EmptyPlotStillDraws) {
  if (!io::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const auto dir = scratch("empty");
  io::plot_lines({"nothing", "x [m]", "y [m]", {{{}, {}, "none", "lines"}}, false, false, 400, 300}, dir / "e.png");
  EXPECT_TRUE(is_png(dir / "e.png"));
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(Figure, ParticleViewIsAPngFile) {
  if (!io::gnuplot_available()) GTEST_SKIP() << "gnuplot not installed";
  const auto dir = scratch("view");
  analysis::ParticleView v;
  v.title = "three discs";
  v.xlabel = "x [m]";
  v.ylabel = "y [m]";
  v.colorbar_label = "z [m]";
  v.u = {0.01, 0.02, 0.03};
  v.v = {0.01, 0.012, 0.005};
  v.radius = {0.0005, 0.001, 0.002};
  v.colour = {0.0005, 0.001, 0.003};
  v.panels = {{0.0, 0.02}, {0.02, 0.04}, {0.04, 0.06}};  // the last one empty
  v.v_min = 0.0;
  v.v_max = 0.02;
  v.width_px = 800;
  analysis::plot_particles(v, dir / "view.png");
  EXPECT_TRUE(is_png(dir / "view.png"));
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(Figure, MissingGnuplotIsAClearError) {
  const auto dir = scratch("missing");
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", "/nonexistent", 1);
  EXPECT_FALSE(io::gnuplot_available());
  try {
    io::plot_lines({"t", "x", "y", {}, false, false, 400, 300}, dir / "x.png");
    ADD_FAILURE() << "no error without gnuplot";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot not found"), std::string::npos) << e.what();
  }
  ::setenv("PATH", path.c_str(), 1);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shakebox
