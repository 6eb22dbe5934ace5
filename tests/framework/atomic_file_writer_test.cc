#include "framework/atomic_file_writer.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/file_size_limit.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

/// A fresh directory of this test's own.
fs::path TestDir() {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  static const testing::ScratchDir scratch("atomic_file_writer");
  const fs::path dir = scratch.path() / test->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(AtomicFileWriterTest, TheFileHasItsNameOnlyAfterCommit) {
  const fs::path path = TestDir() / "run.csv";
  AtomicFileWriter file(path.string());
  EXPECT_THAT(file.temporary_path(), StartsWith(path.string() + ".partial-"));
  EXPECT_EQ(fs::path(file.temporary_path()).parent_path(), path.parent_path());
  file.Append("a,b\n");
  file.Append("1,2\n");
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(file.temporary_path()));
  file.Commit();
  EXPECT_EQ(Contents(path), "a,b\n1,2\n");
  EXPECT_FALSE(fs::exists(file.temporary_path()));
  EXPECT_FALSE(file.failed());
}

TEST(AtomicFileWriterTest, EachFullBufferIsWrittenAsItFills) {
  const fs::path path = TestDir() / "blocks.txt";
  AtomicFileWriter file(path.string(), 8);
  file.Append("abc");
  file.Append("defgh");  // fills the buffer exactly
  EXPECT_EQ(Contents(file.temporary_path()), "abcdefgh");
  file.Append("ijklmnopqrstu");  // crosses one more boundary, 5 bytes stay buffered
  EXPECT_EQ(Contents(file.temporary_path()), "abcdefghijklmnop");
  file.Commit();
  EXPECT_EQ(Contents(path), "abcdefghijklmnopqrstu");
}

TEST(AtomicFileWriterTest, CommitReplacesAnOldFileOnlyWhenComplete) {
  const fs::path path = TestDir() / "summary.json";
  std::ofstream(path) << "old\n";
  AtomicFileWriter file(path.string(), 2);
  file.Append("new contents\n");
  EXPECT_EQ(Contents(path), "old\n");
  file.Commit();
  EXPECT_EQ(Contents(path), "new contents\n");
}

TEST(AtomicFileWriterTest, AnAbandonedWriterLeavesNoFile) {
  const fs::path dir = TestDir();
  std::string temporary;
  {
    AtomicFileWriter file((dir / "run.csv").string(), 4);
    file.Append("partial rows\n");
    temporary = file.temporary_path();
    EXPECT_TRUE(fs::exists(temporary));
  }
  EXPECT_FALSE(fs::exists(temporary));
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(AtomicFileWriterTest, AKilledWriterLeavesOnlyItsTemporary) {
  const fs::path dir = TestDir();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // writes 100 full buffers, then dies without a chance to clean up
    AtomicFileWriter file((dir / "run.csv").string(), 1024);
    for (int k = 0; k < 100; ++k) file.Append(std::string(1024, 'x'));
    ::kill(::getpid(), SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  ASSERT_EQ(names.size(), 1u);
  EXPECT_THAT(names[0], StartsWith("run.csv.partial-" + std::to_string(child) + "-"));
  EXPECT_EQ(fs::file_size(dir / names[0]), 100u * 1024u);
}

TEST(AtomicFileWriterTest, WritersOfOnePathHaveTheirOwnTemporaries) {
  const fs::path path = TestDir() / "run.csv";
  AtomicFileWriter a(path.string()), b(path.string());
  EXPECT_NE(a.temporary_path(), b.temporary_path());
  a.Append("a\n");
  b.Append("b\n");
  a.Commit();
  b.Commit();
  EXPECT_EQ(Contents(path), "b\n");
}

TEST(AtomicFileWriterTest, AnUncreatableFileIsNamedWithTheReason) {
  try {
    AtomicFileWriter file("/nonexistent/dir/run.csv");
    FAIL() << "created " << file.temporary_path();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write '/nonexistent/dir/run.csv'"));
    EXPECT_THAT(e.what(), HasSubstr("No such file or directory"));
  }
}

TEST(AtomicFileWriterTest, AWriteErrorIsKeptAndReportedAtCommit) {
  const fs::path path = TestDir() / "big.csv";
  AtomicFileWriter file(path.string(), 1024);
  {
    const testing::FileSizeLimit limit(4096);
    for (int k = 0; k < 100; ++k) file.Append(std::string(100, 'x'));  // never throws
  }
  EXPECT_TRUE(file.failed());
  EXPECT_EQ(file.error(), "write: File too large");
  EXPECT_LE(fs::file_size(file.temporary_path()), 4096u);
  try {
    file.Commit();
    FAIL() << "a failed file was committed";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + path.string() + "': write: File too large");
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(file.temporary_path()));
}

TEST(AtomicFileWriterTest, AFailedRenameIsReportedAndCleansUp) {
  const fs::path path = TestDir() / "taken";
  fs::create_directories(path / "child");  // a non-empty directory cannot be replaced
  AtomicFileWriter file(path.string());
  file.Append("text\n");
  EXPECT_THROW(
      {
        try {
          file.Commit();
        } catch (const std::runtime_error& e) {
          EXPECT_THAT(e.what(), HasSubstr("cannot write '" + path.string() + "': rename: "));
          throw;
        }
      },
      std::runtime_error);
  EXPECT_FALSE(fs::exists(file.temporary_path()));
  EXPECT_THROW(file.Commit(), std::logic_error);  // once only
}

}  // namespace
}  // namespace iac
