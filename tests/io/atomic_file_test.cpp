// Atomic output: the target holds either its old content or the complete new one, never a
// partial write, and no temporary survives a writer that throws.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

#include "shakebox/io/atomic_file.hpp"

namespace fs = std::filesystem;
using shakebox::io::read_text;
using shakebox::io::write_atomic;
using shakebox::io::write_text_atomic;

namespace {

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("shakebox_atomic_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(AtomicFile, TextRoundTripsByteForByte) {
  const char raw[] = "line one\r\nline two\n\0binary\xff tail";
  const std::string content(raw, sizeof raw - 1);
  write_text_atomic(dir_ / "a.txt", content);
  EXPECT_EQ(read_text(dir_ / "a.txt"), content);
  EXPECT_EQ(entries(), std::vector<std::string>{"a.txt"});
}

TEST_F(AtomicFile, ReplacesExistingContent) {
  write_text_atomic(dir_ / "a.txt", "a much longer first version of the file");
  write_text_atomic(dir_ / "a.txt", "short");
  EXPECT_EQ(read_text(dir_ / "a.txt"), "short");
}

TEST_F(AtomicFile, CreatesMissingDirectories) {
  const auto file = dir_ / "runs" / "r1" / "summary.json";
  write_text_atomic(file, "{}\n");
  EXPECT_EQ(read_text(file), "{}\n");
}

TEST_F(AtomicFile, WriterGetsATemporaryBesideTheTarget) {
  const auto file = dir_ / "frame.h5";
  fs::path seen;
  write_atomic(file, [&](const fs::path& temporary) {
    seen = temporary;
    EXPECT_NE(temporary, file);
    EXPECT_EQ(temporary.parent_path(), file.parent_path());  // same file system, so the rename is atomic
    EXPECT_FALSE(fs::exists(file));
    std::ofstream(temporary) << "payload";
  });
  EXPECT_EQ(read_text(file), "payload");
  EXPECT_FALSE(fs::exists(seen));
}

TEST_F(AtomicFile, ThrowingWriterLeavesOldContentAndNoTemporary) {
  const auto file = dir_ / "summary.json";
  write_text_atomic(file, "old content\n");
  EXPECT_THROW(write_atomic(file,
                            [](const fs::path& temporary) {
                              std::ofstream(temporary) << "half a new fi";
                              throw std::runtime_error("disk full");
                            }),
               std::runtime_error);
  EXPECT_EQ(read_text(file), "old content\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"summary.json"});
}

TEST_F(AtomicFile, ThrowingWriterCreatesNothing) {
  const auto file = dir_ / "new.txt";
  EXPECT_THROW(write_atomic(file,
                            [](const fs::path& temporary) {
                              std::ofstream(temporary) << "partial";
                              throw std::logic_error("bug");
                            }),
               std::logic_error);  // the writer's own exception, unchanged
  EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFile, WriterThatNeverCreatesTheTemporaryFails) {
  const auto file = dir_ / "a.txt";
  write_text_atomic(file, "old");
  EXPECT_THROW(write_atomic(file, [](const fs::path&) {}), fs::filesystem_error);
  EXPECT_EQ(read_text(file), "old");
}

TEST_F(AtomicFile, UnwritableTargetThrows) {
  fs::create_directories(dir_ / "taken");  // a directory where the file should go
  EXPECT_THROW(write_text_atomic(dir_ / "taken", "x"), std::exception);
  EXPECT_EQ(entries(), std::vector<std::string>{"taken"});
}

TEST_F(AtomicFile, ReadingAMissingFileThrows) {
  EXPECT_THROW((void)read_text(dir_ / "missing.txt"), std::runtime_error);
}
