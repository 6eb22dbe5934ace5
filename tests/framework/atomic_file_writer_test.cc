#include "framework/atomic_file_writer.h"

#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/file_size_limit.h"
#include "tests/file_text.h"
#include "tests/scratch_dir.h"

namespace {

/// fdatasync calls of this test program (counted by the fdatasync below).
std::atomic<int> data_syncs{0};

}  // namespace

// fdatasync, interposed for this test program (it is defined in the executable, so the
// library's calls come here): counts the call and makes the system call itself.
extern "C" int fdatasync(int fd) {
  ++data_syncs;
  return static_cast<int>(::syscall(SYS_fdatasync, fd));
}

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
  EXPECT_EQ(testing::FileText(path), "a,b\n1,2\n");
  EXPECT_FALSE(fs::exists(file.temporary_path()));
  EXPECT_FALSE(file.failed());
}

TEST(AtomicFileWriterTest, EachFullBufferIsWrittenAsItFills) {
  const fs::path path = TestDir() / "blocks.txt";
  AtomicFileWriter file(path.string(), 8);
  file.Append("abc");
  file.Append("defgh");  // fills the buffer exactly
  EXPECT_EQ(testing::FileText(file.temporary_path()), "abcdefgh");
  file.Append("ijklmnopqrstu");  // crosses one more boundary, 5 bytes stay buffered
  EXPECT_EQ(testing::FileText(file.temporary_path()), "abcdefghijklmnop");
  file.Commit();
  EXPECT_EQ(testing::FileText(path), "abcdefghijklmnopqrstu");
}

TEST(AtomicFileWriterTest, WithSyncBytesTheDataIsSyncedAsItGoesAndAtCommit) {
  const fs::path path = TestDir() / "long.txt";
  AtomicFileWriter file(path.string(), 10, 25);
  const int before = data_syncs.load();
  file.Append("0123456789abcdefghijklmn");  // 20 bytes written, 4 buffered: under 25
  EXPECT_EQ(data_syncs.load() - before, 0);
  file.Append("opqrst");  // 30 written: synced
  EXPECT_EQ(data_syncs.load() - before, 1);
  file.Append("uvwxyzABCDEFGHIJKLMNOPQRSTUVWX");  // 60 written, 30 since: synced again
  EXPECT_EQ(data_syncs.load() - before, 2);
  file.Commit();  // nothing left to write; synced once more
  EXPECT_EQ(data_syncs.load() - before, 3);
  EXPECT_EQ(testing::FileText(path),
            "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWX");
}

TEST(AtomicFileWriterTest, WithoutSyncBytesOnlyCommitSyncs) {
  const fs::path path = TestDir() / "short.txt";
  AtomicFileWriter file(path.string(), 10);
  const int before = data_syncs.load();
  file.Append(std::string(1000, 'x'));
  EXPECT_EQ(data_syncs.load() - before, 0);
  file.Commit();
  EXPECT_EQ(data_syncs.load() - before, 1);
}

TEST(AtomicFileWriterTest, CommitReplacesAnOldFileOnlyWhenComplete) {
  const fs::path path = TestDir() / "summary.json";
  std::ofstream(path) << "old\n";
  AtomicFileWriter file(path.string(), 2);
  file.Append("new contents\n");
  EXPECT_EQ(testing::FileText(path), "old\n");
  file.Commit();
  EXPECT_EQ(testing::FileText(path), "new contents\n");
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
  EXPECT_EQ(testing::FileText(path), "b\n");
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
