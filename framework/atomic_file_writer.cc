#include "framework/atomic_file_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace iac {

namespace {

/// The text of the current errno.
std::string ErrnoText() { return std::generic_category().message(errno); }

/// Creates PATH.partial-<pid>-<k> exclusively, for the first k of this process not in use;
/// returns its descriptor and sets `temporary`, or returns -1 with errno set.
int CreateTemporary(const std::string& path, std::string& temporary) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    temporary = path + ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  return -1;
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path, std::size_t buffer_bytes,
                                   std::size_t sync_bytes)
    : path_(std::move(path)),
      buffer_(std::max<std::size_t>(buffer_bytes, 1)),
      sync_bytes_(sync_bytes) {
  fd_ = CreateTemporary(path_, temporary_path_);
  if (fd_ < 0) {
    throw std::runtime_error("cannot write '" + path_ + "': cannot create '" + temporary_path_ +
                             "': " + ErrnoText());
  }
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;  // committed
  ::close(fd_);
  ::unlink(temporary_path_.c_str());
}

void AtomicFileWriter::Append(std::string_view text) {
  if (failed()) return;
  while (!text.empty()) {
    const std::size_t n = std::min(text.size(), buffer_.size() - used_);
    std::memcpy(buffer_.data() + used_, text.data(), n);
    used_ += n;
    text.remove_prefix(n);
    if (used_ == buffer_.size()) WriteBuffer();
  }
}

void AtomicFileWriter::Commit() {
  if (fd_ < 0) throw std::logic_error("AtomicFileWriter: '" + path_ + "' was committed already");
  WriteBuffer();
  if (!failed() && ::fdatasync(fd_) != 0) Fail("fdatasync");
  const int closed = ::close(fd_);
  fd_ = -1;
  if (closed != 0) Fail("close");
  if (!failed() && std::rename(temporary_path_.c_str(), path_.c_str()) != 0) Fail("rename");
  if (failed()) {
    ::unlink(temporary_path_.c_str());
    throw std::runtime_error("cannot write '" + path_ + "': " + error_);
  }
}

void AtomicFileWriter::WriteBuffer() {
  const char* data = buffer_.data();
  std::size_t left = failed() ? 0 : used_;
  used_ = 0;
  while (left > 0) {
    const ssize_t n = ::write(fd_, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      Fail("write");
      return;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
    written_ += static_cast<std::size_t>(n);
  }
  SyncAsItGoes();
}

void AtomicFileWriter::SyncAsItGoes() {
  if (sync_bytes_ == 0 || written_ - synced_ < sync_bytes_ || failed()) return;
  if (::fdatasync(fd_) != 0) Fail("fdatasync");
  synced_ = written_;
}

void AtomicFileWriter::Fail(const char* operation) {
  if (error_.empty()) error_ = std::string(operation) + ": " + ErrnoText();
}

}  // namespace iac
