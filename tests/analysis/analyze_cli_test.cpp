// `shakebox analyze` as users meet it: a run directory analysed with exit code 0 and the
// skipped snapshot named on stderr; a missing run directory or a bad option refused with
// exit code 2 naming what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "shakebox/io/atomic_file.hpp"
#include "synthetic_run.hpp"

namespace {

struct Result {
  int code;
  std::string err;
};

Result analyze(const std::string& args) {
  const auto err = std::filesystem::temp_directory_path() / ("shakebox-analyze-cli-" + std::to_string(::getpid()) + ".err");
  const std::string command = std::string("'") + SHAKEBOX_BINARY + "' analyze " + args + " > /dev/null 2> '" +
                              err.string() + "'";
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  std::filesystem::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, s.str()};
}

TEST(AnalyzeCli, AnalysesARunAndNamesTheSkippedSnapshot) {
  const auto dir = std::filesystem::temp_directory_path() / ("shakebox-analyze-cli-" + std::to_string(::getpid()));
  shakebox::testing::SyntheticRun spec;
  spec.particles = 300;
  spec.duration = 1.0;
  shakebox::testing::write_synthetic_run(dir, spec);
  shakebox::io::write_text_atomic(dir / "snapshots" / "snapshot_00000001.h5", "garbage");
  const auto r = analyze("'" + dir.string() + "' --no-figures --out '" + (dir / "out").string() + "' --plateau 0:0.5");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("snapshot_00000001.h5"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "analysis.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "report.md"));
  if (!HasFailure()) std::filesystem::remove_all(dir);
}

TEST(AnalyzeCli, MissingRunDirectoryAndBadOptionsExitWithTwo) {
  const auto missing = analyze("/nonexistent/run-dir");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/run-dir"), std::string::npos) << missing.err;
  const auto dir = std::filesystem::temp_directory_path() / ("shakebox-analyze-cli-none-" + std::to_string(::getpid()));
  for (const std::string& bad : {std::string("--msd-interval weekly"), std::string("--plateau 4-20"),
                                 std::string("--plateau 5:1")}) {
    const auto r = analyze("'" + dir.string() + "' --no-figures " + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.err;
  }
}

}  // namespace
