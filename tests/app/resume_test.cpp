// Long runs never lose their work: SIGTERM writes a checkpoint and exits cleanly, and
// `shakebox run --resume DIR` then ends exactly, bit for bit, where an uninterrupted run
// ends.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>

#include "shakebox/core/snapshot.hpp"
#include "shakebox/io/h5md.hpp"
#include "shakebox/io/json.hpp"
#include "../same_bits.hpp"
#include "../cli_runner.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kConfig = std::string(SHAKEBOX_SOURCE_DIR) + "/examples/tiny.toml";

int run_to_end(const std::string& args) {
  const int status = std::system((std::string(SHAKEBOX_BINARY) + " run " + args + " --quiet >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

using shakebox::test::last_snapshot;

using shakebox::test::same_bits;
}  // namespace

TEST(Resume, InterruptedAndResumedRunEqualsUninterruptedBitForBit) {
  const fs::path base = fs::temp_directory_path() / ("shakebox_resume_" + std::to_string(::getpid()));
  fs::remove_all(base);
  const fs::path whole = base / "whole", parts = base / "parts";
  ASSERT_EQ(run_to_end(kConfig + " --threads 2 --out " + whole.string()), 0);

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(SHAKEBOX_BINARY, SHAKEBOX_BINARY, "run", kConfig.c_str(), "--threads", "1", "--quiet", "--out",
          parts.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Interrupt once the first turning point is written, well before the end.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(parts / "snapshots" / "snapshot_00009817.h5") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  ASSERT_TRUE(fs::exists(parts / "checkpoint.bin")) << "the run ended before the signal";

  // Resumed with another thread count: the result must not change.
  ASSERT_EQ(run_to_end("--resume " + parts.string() + " --threads 2"), 0);
  const auto a = shakebox::io::read_h5md(last_snapshot(whole));
  const auto b = shakebox::io::read_h5md(last_snapshot(parts));
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(same_bits(a.x, b.x));
  EXPECT_TRUE(same_bits(a.z, b.z));
  EXPECT_TRUE(same_bits(a.vx, b.vx));
  EXPECT_TRUE(same_bits(a.wy, b.wy));
  // The summary counts every part's steps, and says which part its rate is of.
  auto number = [](const shakebox::io::Json& j, std::string_view object, std::string_view key) {
    const shakebox::io::Json* o = object.empty() ? &j : j.find(object);
    const shakebox::io::Json* v = o == nullptr ? nullptr : o->find(key);
    return v != nullptr && v->is_number() ? v->as_number() : -1.0;
  };
  const auto sw = shakebox::io::Json::parse(shakebox::test::slurp(whole / "summary.json"));
  const auto sp = shakebox::io::Json::parse(shakebox::test::slurp(parts / "summary.json"));
  EXPECT_EQ(number(sp, "", "steps"), number(sw, "", "steps"));
  EXPECT_EQ(number(sw, "part", "first_step"), 0.0);
  EXPECT_EQ(number(sw, "part", "steps"), number(sw, "", "steps"));
  EXPECT_GT(number(sp, "part", "first_step"), 0.0);
  EXPECT_EQ(number(sp, "part", "first_step") + number(sp, "part", "steps"), number(sp, "", "steps"));
  EXPECT_GT(number(sp, "part", "loop_seconds"), 0.0);
  fs::remove_all(base);
}

TEST(Resume, WithoutACheckpointExitsWithTwo) {
  const fs::path empty = fs::temp_directory_path() / ("shakebox_noresume_" + std::to_string(::getpid()));
  fs::create_directories(empty);
  EXPECT_EQ(run_to_end("--resume " + empty.string()), 2);
  fs::remove_all(empty);
}
