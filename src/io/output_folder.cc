#include "io/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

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

// Writes `content` to `path` (created or truncated) and fsyncs it.
void WriteSynced(const std::string& path, const std::string& content, const std::string& shown) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(Errno("cannot write " + shown));
  try {
    WriteAll(fd, content, shown);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    throw std::runtime_error(Errno("cannot write " + shown));
  }
  if (::close(fd) != 0) throw std::runtime_error(Errno("cannot write " + shown));
}

void SyncDirectory(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

bool IsDirectory(const std::string& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool HasMarker(const std::string& dir) {
  struct stat st {};
  return ::lstat((fs::path(dir) / kOutputMarker).c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string LockPathOf(const fs::path& folder) {
  return (folder.parent_path() / ("." + folder.filename().string() + ".lock")).string();
}

// The pid written into a held lock file; the holder writes it just after
// taking the lock, so a reader may have to wait a moment for it.
std::string HolderOf(int fd) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    char holder[32] = {0};
    const ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
    std::string who = n > 0 ? std::string(holder, static_cast<size_t>(n)) : "";
    while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
    if (!who.empty() && who.find_first_not_of("0123456789") == std::string::npos) return "pid " + who;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return "pid unknown";
}

// "pid N" of the process holding the lock of `folder`, or "" if none does.
std::string LockHolder(const fs::path& folder) {
  const std::string path = LockPathOf(folder);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return "";
  std::string holder;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
    holder = errno == EWOULDBLOCK ? HolderOf(fd) : "";
  } else {
    ::flock(fd, LOCK_UN);
  }
  ::close(fd);
  return holder;
}

// `inner` lies strictly below `outer` (both absolute and normal).
bool IsBelow(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty() && std::next(o) == outer.end()) break;  // "a/b/" ends with an empty name
    if (i == inner.end() || *i != *o) return false;
  }
  return i != inner.end();
}

fs::path Resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) p = fs::absolute(path, ec).lexically_normal();
  return p;
}

// A staging folder that a killed run left: its name is exactly
// ".<base>.staging-<pid>", it is a folder holding nothing or only the
// marker and files, and its pid is not alive.
bool IsDeadStaging(const fs::directory_entry& entry, const std::string& prefix) {
  const std::string name = entry.path().filename().string();
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() || name.size() > prefix.size() + 10) return false;
  const std::string pid_text = name.substr(prefix.size());
  if (pid_text.find_first_not_of("0123456789") != std::string::npos) return false;
  const long pid = std::stol(pid_text);
  if (!IsDirectory(entry.path().string())) return false;
  std::error_code ec;
  const bool empty = fs::is_empty(entry.path(), ec);
  if (ec || !(empty || IsJobOutputFolder(entry.path().string()))) return false;
  if (pid == ::getpid()) return true;
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

std::string MarkerContent() {
  return std::string("{\"written_by\": \"antenna ") + ANTENNA_VERSION +
         "\", \"meaning\": \"this folder is a job's output; the next job with this --out replaces it whole\"}\n";
}

}  // namespace

bool IsJobOutputFolder(const std::string& path) {
  if (!IsDirectory(path) || !HasMarker(path)) return false;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    struct stat st {};
    if (::lstat(entry.path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  }
  return !ec;
}

OutputFolder::OutputFolder(const std::string& dir, CleanupRegistry* cleanup, const std::vector<std::string>& inputs)
    : cleanup_(cleanup) {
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

  // The folders the job reads (merge's shards) are never its output.
  const fs::path target = Resolved(dir_);
  for (const std::string& input : inputs) {
    const fs::path in = Resolved(input);
    if (in == target) throw OutputFolderError(dir_ + ": is one of the folders being read (" + input + "); nothing written");
    if (IsBelow(in, target)) {
      throw OutputFolderError(dir_ + ": holds " + input + ", one of the folders being read; nothing written");
    }
    if (IsBelow(target, in)) {
      throw OutputFolderError(dir_ + ": lies inside " + input + ", one of the folders being read; nothing written");
    }
  }
  // No folder above may be a job's output (its next run would replace this
  // one with it) or be claimed by a running job (its commit would).
  for (fs::path a = target.parent_path(); !a.empty(); a = a.parent_path()) {
    if (HasMarker(a.string())) {
      throw OutputFolderError(dir_ + ": lies inside the job output folder " + a.string() +
                              ", which its next run replaces whole; choose a folder outside it");
    }
    if (a.has_filename()) {
      const std::string holder = LockHolder(a);
      if (!holder.empty()) {
        throw OutputFolderError(dir_ + ": lies inside " + a.string() + ", which another antenna process (" + holder +
                                ") is writing; nothing written");
      }
    }
    if (a == a.root_path()) break;
  }

  struct stat st {};
  if (::lstat(dir_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw OutputFolderError(dir_ + ": exists and is not a folder; nothing written");
    std::error_code ec;
    if (!fs::is_empty(dir_, ec) && !IsJobOutputFolder(dir_)) {
      throw OutputFolderError(dir_ + ": exists and holds something other than a job's output (" +
                              (HasMarker(dir_) ? std::string("a folder inside it") : std::string("no ") + kOutputMarker) +
                              "); refusing to replace it");
    }
    existed_ = true;
  }

  // Parent folders: made here, removed again if nothing is committed.
  std::vector<fs::path> missing;
  for (fs::path a = fs::path(parent_); !a.empty() && !fs::exists(a); a = a.parent_path()) missing.push_back(a);
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0755) != 0 && errno != EEXIST) {
      const std::string reason = Errno(it->string() + ": cannot create the parent folder");
      for (auto c = created_.rbegin(); c != created_.rend(); ++c) ::rmdir(c->c_str());
      throw OutputFolderError(reason);
    }
    created_.push_back(it->string());
  }
  if (!IsDirectory(parent_)) {
    for (auto c = created_.rbegin(); c != created_.rend(); ++c) ::rmdir(c->c_str());
    throw OutputFolderError(parent_ + ": is not a folder; nothing written");
  }

  // The lock. Its file is removed when the claim ends, so a lock is only
  // ours once the file we locked is still the one at its path.
  lock_path_ = (fs::path(parent_) / ("." + base_ + ".lock")).string();
  for (int attempt = 0;; ++attempt) {
    lock_fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0) {
      const std::string reason = Errno(lock_path_ + ": cannot create the lock file");
      for (auto c = created_.rbegin(); c != created_.rend(); ++c) ::rmdir(c->c_str());
      throw OutputFolderError(reason);
    }
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      const std::string who = HolderOf(lock_fd_);
      ::close(lock_fd_);
      lock_fd_ = -1;
      throw OutputFolderError(dir_ + ": another antenna process (" + who + ") is writing this folder; nothing written");
    }
    struct stat held {}, now {};
    if (::fstat(lock_fd_, &held) == 0 && ::stat(lock_path_.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
        held.st_dev == now.st_dev) {
      break;
    }
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (attempt == 100) throw OutputFolderError(lock_path_ + ": the lock file keeps changing; nothing written");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) == 0) WriteAll(lock_fd_, pid, lock_path_);
  // Leftovers of runs that were killed (we hold the lock: none is alive).
  const std::string prefix = "." + base_ + ".staging-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent_, ec)) {
    if (IsDeadStaging(entry, prefix)) RemoveOutputTree(entry.path().string());
  }
}

OutputFolder::~OutputFolder() {
  if (!staging_.empty() && !committed_) {
    RemoveOutputTree(staging_);
    cleanup_->RemovePath(staging_);
  }
  if (lock_fd_ >= 0) {
    ::unlink(lock_path_.c_str());  // while held: a process that opened it retries
    ::close(lock_fd_);             // releases the flock
  }
  if (!committed_) {
    for (auto c = created_.rbegin(); c != created_.rend(); ++c) ::rmdir(c->c_str());  // only if still empty
  }
}

const std::string& OutputFolder::staging() {
  if (staging_.empty()) {
    const std::string path = (fs::path(parent_) / ("." + base_ + ".staging-" + std::to_string(::getpid()))).string();
    std::error_code ec;
    if (IsDirectory(path)) RemoveOutputTree(path);  // our own pid's: a leftover of a pid reused
    if (!cleanup_->MakeDirectory(path)) {
      throw std::runtime_error(cleanup_->stopped() ? "stopped by a signal" : Errno("cannot create " + path));
    }
    staging_ = path;
    WriteSynced((fs::path(path) / kOutputMarker).string(), MarkerContent(), (fs::path(dir_) / kOutputMarker).string());
  }
  return staging_;
}

void OutputFolder::Write(const OutputFiles& files) {
  const std::string& dir = staging();
  for (const auto& [name, content] : files) {
    WriteSynced((fs::path(dir) / name).string(), content, (fs::path(dir_) / name).string());
  }
}

void OutputFolder::CheckTargetIsStillOurs() const {
  struct stat st {};
  if (::lstat(dir_.c_str(), &st) != 0) return;
  std::error_code ec;
  if (S_ISDIR(st.st_mode) && (fs::is_empty(dir_, ec) || IsJobOutputFolder(dir_))) return;
  throw OutputFolderError(dir_ + (existed_ ? ": something other than a job's output was put into it while the job ran"
                                           : ": appeared while the job ran and is not a job's output") +
                          "; refusing to replace it, nothing written");
}

void OutputFolder::Commit() {
  const std::string& from = staging();
  SyncDirectory(from);
  {
    std::lock_guard<std::mutex> lock(cleanup_->commit_mutex());
    if (cleanup_->stopped()) throw std::runtime_error("stopped by a signal before the output was committed");
    CheckTargetIsStillOurs();
    struct stat st {};
    if (::lstat(dir_.c_str(), &st) != 0) {
      if (::rename(from.c_str(), dir_.c_str()) != 0) throw std::runtime_error(Errno("cannot move the output into " + dir_));
    } else if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
      throw std::runtime_error(Errno("cannot swap the output into " + dir_));
    }
    committed_ = true;
  }
  // `from` now holds the previous folder, if there was one (its marker
  // goes last: see RemoveOutputTree).
  RemoveOutputTree(from);
  cleanup_->RemovePath(from);
  SyncDirectory(parent_);
}

}  // namespace antenna
