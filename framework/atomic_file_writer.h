#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace iac {

/// A file written under a temporary name and given its final name only by Commit(), so
/// that a file under its final name is always complete.
///
/// The temporary is PATH.partial-<pid>-<k>, in PATH's directory (so that the final
/// rename(2) is atomic): a process killed while writing leaves only that file, never a
/// half-written PATH. Commit() writes what is buffered, syncs the data to disk
/// (fdatasync), closes, and renames the temporary over PATH. Destroyed without a Commit()
/// (an exception, an abandoned run), it removes its temporary.
///
/// Text goes through a buffer of `buffer_bytes`; each full buffer is written with one
/// write(2) call. Append() never throws: the first I/O error (disk full, file too large)
/// is kept, later text is dropped, and Commit() throws it naming the file and the errno
/// text, after removing the temporary. failed() lets a caller stop early.
class AtomicFileWriter {
 public:
  static constexpr std::size_t kDefaultBufferBytes = 64 * 1024;

  /// Creates the temporary; throws std::runtime_error naming PATH and the errno text if it
  /// cannot (a missing or unwritable directory). With `sync_bytes` > 0 the data is also
  /// synced (fdatasync) each time that many more bytes have been written, so that Commit()
  /// waits only for the last of them: for a long file written on a thread that can wait.
  explicit AtomicFileWriter(std::string path, std::size_t buffer_bytes = kDefaultBufferBytes,
                            std::size_t sync_bytes = 0);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  /// Appends `text`; writes the buffer whenever it is full. Allocates nothing.
  void Append(std::string_view text);
  /// Writes the rest, syncs, closes and renames the temporary to path(); throws
  /// std::runtime_error ("cannot write 'PATH': ...") for the first I/O error of the file's
  /// life, or for the final steps. Call once.
  void Commit();

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return temporary_path_; }
  bool failed() const { return !error_.empty(); }
  /// The first I/O error, e.g. "write: No space left on device"; empty if none.
  const std::string& error() const { return error_; }

 private:
  /// Writes the buffer's contents (one write call unless the kernel takes less).
  void WriteBuffer();
  /// With sync_bytes > 0: fdatasync once sync_bytes more have been written.
  void SyncAsItGoes();
  /// Keeps the first error: `operation` and the text of errno.
  void Fail(const char* operation);

  std::string path_;
  std::string temporary_path_;
  int fd_ = -1;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
  std::size_t sync_bytes_;
  std::size_t written_ = 0;  ///< bytes written to the file
  std::size_t synced_ = 0;   ///< bytes known to be on disk (SyncAsItGoes)
  std::string error_;
};

}  // namespace iac
