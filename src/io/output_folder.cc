#include "io/output_folder.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>

namespace antenna {
namespace fs = std::filesystem;

namespace {

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

void WriteAll(int fd, const std::string& content, const std::string& path) {
  size_t off = 0;
  while (off < content.size()) {
    const ssize_t w = ::write(fd, content.data() + off, content.size() - off);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(Errno("cannot write " + path));
    }
    off += static_cast<size_t>(w);
  }
}

void SyncDirectory(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir, CleanupRegistry* cleanup) : cleanup_(cleanup) {
  if (!cleanup_) {
    own_cleanup_ = std::make_unique<CleanupRegistry>();
    cleanup_ = own_cleanup_.get();
  }
  if (dir.empty()) throw OutputFolderError("--out: the output folder must not be empty");
  fs::path p = fs::path(dir).lexically_normal();
  if (p.has_filename() == false) p = p.parent_path();  // "a/b/" -> "a/b"
  const std::string base = p.filename().string();
  if (base.empty() || base == "." || base == ".." || p == p.root_path()) {
    throw OutputFolderError(dir + ": not usable as an output folder (it must name a folder of its own)");
  }
  dir_ = p.string();
  base_ = base;
  parent_ = p.has_parent_path() ? p.parent_path().string() : ".";
  std::error_code ec;
  fs::create_directories(parent_, ec);
  if (ec) throw OutputFolderError(parent_ + ": cannot create the parent folder: " + ec.message());
  struct stat st {};
  if (::lstat(dir_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw OutputFolderError(dir_ + ": exists and is not a folder; nothing written");
    const bool ours = fs::exists(fs::path(dir_) / "summary.json", ec);
    if (!ours && !fs::is_empty(dir_, ec)) {
      throw OutputFolderError(dir_ + ": exists and holds something other than a job's output (no summary.json); "
                              "refusing to replace it");
    }
  }
  const std::string lock_path = (fs::path(parent_) / ("." + base_ + ".lock")).string();
  lock_fd_ = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw OutputFolderError(Errno(lock_path + ": cannot create the lock file"));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {0};
    const ssize_t n = ::pread(lock_fd_, holder, sizeof holder - 1, 0);
    ::close(lock_fd_);
    lock_fd_ = -1;
    std::string who = n > 0 ? std::string(holder, static_cast<size_t>(n)) : "another process";
    while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
    throw OutputFolderError(dir_ + ": another antenna process (pid " + who + ") is writing this folder; nothing written");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) == 0) WriteAll(lock_fd_, pid, lock_path);
  // Leftovers of runs that were killed (we hold the lock: none is alive).
  const std::string prefix = "." + base_ + ".staging-";
  for (const auto& entry : fs::directory_iterator(parent_, ec)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(entry.path(), ec);
  }
}

OutputFolder::~OutputFolder() {
  if (!staging_.empty() && !committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
    cleanup_->RemovePath(staging_);
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the flock
}

const std::string& OutputFolder::staging() {
  if (staging_.empty()) {
    const std::string path = (fs::path(parent_) / ("." + base_ + ".staging-" + std::to_string(::getpid()))).string();
    std::error_code ec;
    fs::remove_all(path, ec);
    if (!cleanup_->MakeDirectory(path)) {
      throw std::runtime_error(cleanup_->stopped() ? "stopped by a signal" : Errno("cannot create " + path));
    }
    staging_ = path;
  }
  return staging_;
}

void OutputFolder::Write(const OutputFiles& files) {
  const std::string& dir = staging();
  for (const auto& [name, content] : files) {
    const std::string path = (fs::path(dir) / name).string();
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error(Errno("cannot write " + (fs::path(dir_) / name).string()));
    try {
      WriteAll(fd, content, (fs::path(dir_) / name).string());
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
      throw std::runtime_error(Errno("cannot write " + (fs::path(dir_) / name).string()));
    }
  }
}

void OutputFolder::Commit() {
  const std::string& from = staging();
  SyncDirectory(from);
  {
    std::lock_guard<std::mutex> lock(cleanup_->commit_mutex());
    if (cleanup_->stopped()) throw std::runtime_error("stopped by a signal before the output was committed");
    struct stat st {};
    if (::lstat(dir_.c_str(), &st) != 0) {
      if (::rename(from.c_str(), dir_.c_str()) != 0) throw std::runtime_error(Errno("cannot move the output into " + dir_));
    } else if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
      throw std::runtime_error(Errno("cannot swap the output into " + dir_));
    }
    committed_ = true;
  }
  // `from` now holds the previous folder, if there was one.
  std::error_code ignored;
  fs::remove_all(from, ignored);
  cleanup_->RemovePath(from);
  SyncDirectory(parent_);
}

}  // namespace antenna
