#include "diagrams/sweep/sweep_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "diagrams/sweep/sweep_table.h"
#include "framework/atomic_file_writer.h"
#include "framework/number_text.h"

namespace iac {

namespace {

std::string ErrnoText() { return std::strerror(errno); }

std::string Hex(std::uint64_t value) {
  char text[17];
  const auto end = std::to_chars(text, text + 16, value, 16).ptr;
  return std::string(16 - (end - text), '0') + std::string(text, end);
}

/// Reads exactly `length` bytes at `offset`; false on an error or a short file.
bool ReadAt(int fd, std::string& buffer, long long offset, int length) {
  buffer.resize(static_cast<std::size_t>(length));
  std::size_t done = 0;
  while (done < buffer.size()) {
    const ssize_t n = pread(fd, buffer.data() + done, buffer.size() - done,
                            static_cast<off_t>(offset + static_cast<long long>(done)));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

SweepJournal::SweepJournal(std::string path, std::uint64_t fingerprint, std::string header,
                           int run_count, bool resume)
    : path_(std::move(path)),
      fingerprint_(fingerprint),
      header_("wall_time_s," + header),
      lines_(static_cast<std::size_t>(run_count)) {
  std::error_code error;
  const bool exists = std::filesystem::exists(path_, error);
  if (exists && !resume) {
    throw std::invalid_argument("'" + path_ +
                                "' exists: that folder holds a sweep already; pass --resume to "
                                "finish it, or choose another --out");
  }
  fd_ = open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open '" + path_ + "': " + ErrnoText());
  try {
    if (exists) Load();
    if (size_ == 0) Create();  // new, or killed before its header was complete
  } catch (...) {
    close(fd_);
    throw;
  }
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) close(fd_);
}

std::string SweepJournal::FirstLine() const {
  return "# iac sweep journal 1, fingerprint " + Hex(fingerprint_);
}

void SweepJournal::Create() {
  if (ftruncate(fd_, 0) != 0)
    throw std::runtime_error("cannot truncate '" + path_ + "': " + ErrnoText());
  WriteAll(FirstLine() + "\n" + header_ + "\n");
}

/// Reads the rows of an existing journal; a partial last line (a write cut short) is cut
/// off, and so is all of a file whose header lines are incomplete.
void SweepJournal::Load() {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path_ + "': " + ErrnoText());
  std::string line;
  long long offset = 0;
  int number = 0;
  while (std::getline(in, line) && !in.eof()) {  // eof: the line has no newline
    ++number;
    if (number == 1 && line != FirstLine()) {
      const bool journal = line.rfind("# iac sweep journal", 0) == 0;
      throw std::invalid_argument(
          "'" + path_ + "' " +
          (journal ? "belongs to another sweep (the sweep file or its base scenario changed "
                     "since it was written); finish that sweep with its own files, or choose "
                     "another --out"
                   : "is not a sweep journal; choose another --out"));
    }
    if (number == 2 && line != header_) {
      throw std::invalid_argument("'" + path_ +
                                  "' has another table's header; choose another --out");
    }
    if (number > 2) Record(line, offset, number);
    offset += static_cast<long long>(line.size()) + 1;
  }
  size_ = number >= 2 ? offset : 0;
  if (ftruncate(fd_, static_cast<off_t>(size_)) != 0) {
    throw std::runtime_error("cannot truncate '" + path_ + "': " + ErrnoText());
  }
}

void SweepJournal::Record(const std::string& row, long long offset, int number) {
  const std::string where = path_ + ":" + std::to_string(number) + ": ";
  const auto fields = SweepTable::Split(row);
  const std::size_t expected = SweepTable::Split(header_)->size();
  if (!fields || fields->size() != expected) {
    throw std::runtime_error(where + "not a row of this sweep's table (expected " +
                             std::to_string(expected) + " fields); the journal is corrupt");
  }
  const std::string& index_text = (*fields)[1];
  int index = -1;
  const char* end = index_text.data() + index_text.size();
  const auto parsed = std::from_chars(index_text.data(), end, index);
  if (parsed.ptr != end || index < 0 || index >= static_cast<int>(lines_.size())) {
    throw std::runtime_error(where + "run index '" + index_text + "' is not one of this sweep's");
  }
  if (finished(index)) {
    throw std::runtime_error(where + "run " + index_text + " is recorded twice");
  }
  const std::string& status = (*fields)[expected - 2];
  Line& line = lines_[static_cast<std::size_t>(index)];
  if (status == "ok") {
    line.status = SweepStatus::kOk;
  } else if (status == "diverged") {
    line.status = SweepStatus::kDiverged;
  } else if (status == "failed") {
    line.status = SweepStatus::kFailed;
  } else {
    throw std::runtime_error(where + "unknown status '" + status + "'");
  }
  line.offset = offset;
  line.length = static_cast<int>(row.size());
  ++finished_;
}

int SweepJournal::count(SweepStatus status) const {
  int n = 0;
  for (const Line& line : lines_) n += line.offset >= 0 && line.status == status ? 1 : 0;
  return n;
}

void SweepJournal::Append(const SweepRow& row) {
  if (row.status == SweepStatus::kInterrupted || finished(row.index)) {
    throw std::logic_error("SweepJournal::Append: run " + std::to_string(row.index) +
                           " is interrupted or recorded already");
  }
  const std::string text = NumberText(row.wall_time_s) + "," + row.line + "\n";
  const long long offset = size_;
  WriteAll(text);
  if (fdatasync(fd_) != 0) throw std::runtime_error("cannot sync '" + path_ + "': " + ErrnoText());
  Line& line = lines_[static_cast<std::size_t>(row.index)];
  line = {offset, static_cast<int>(text.size()) - 1, row.status};
  ++finished_;
}

/// Appends `text` with write(2) (one call unless the kernel takes less); on an error the
/// file is cut back to its last complete line and std::runtime_error thrown.
void SweepJournal::WriteAll(const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string reason = ErrnoText();
      const bool cut = ftruncate(fd_, static_cast<off_t>(size_)) == 0;
      throw std::runtime_error("cannot write '" + path_ + "': " + reason +
                               (cut ? "" : " (a partial line remains: --resume cuts it off)"));
    }
    done += static_cast<std::size_t>(n);
  }
  size_ += static_cast<long long>(text.size());
}

void SweepJournal::WriteTable(const std::string& table_path, const std::string& times_path) const {
  if (finished_ != static_cast<int>(lines_.size())) {
    throw std::logic_error("SweepJournal::WriteTable: the sweep has not finished");
  }
  const int fd = open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open '" + path_ + "': " + ErrnoText());
  AtomicFileWriter table(table_path), times(times_path);
  table.Append(header_.substr(header_.find(',') + 1) + "\n");
  times.Append("index,wall_time_s\n");
  std::string row;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (!ReadAt(fd, row, lines_[i].offset, lines_[i].length)) {
      close(fd);
      throw std::runtime_error("cannot read '" + path_ + "': the file changed while in use");
    }
    const std::size_t comma = row.find(',');
    table.Append(std::string_view(row).substr(comma + 1));
    table.Append("\n");
    times.Append(std::to_string(i) + "," + row.substr(0, comma) + "\n");
  }
  close(fd);
  table.Commit();
  times.Commit();
}

}  // namespace iac
