#include "io/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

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

// What a path is when symbolic links are followed (a parent folder may be
// a link to a folder: `results -> ../scratch`).
enum class PathKind { kMissing, kFolder, kNotFolder, kLinkLoop, kUnreadable };

PathKind KindFollowingLinks(const std::string& path, int* error = nullptr) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) return S_ISDIR(st.st_mode) ? PathKind::kFolder : PathKind::kNotFolder;
  if (error) *error = errno;
  if (errno == ENOENT) return PathKind::kMissing;
  if (errno == ELOOP) return PathKind::kLinkLoop;
  if (errno == ENOTDIR) return PathKind::kNotFolder;
  return PathKind::kUnreadable;
}

// "a folder 'inner'", "a symbolic link 'l'", ...: the kind of a non-regular entry.
std::string EntryKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device file";
  return "a special file";
}

// The first entry of `dir` that is not a regular file, described ("a
// symbolic link 'l'"), or "" if every entry is a regular file.
std::string FirstForeignEntry(const std::string& dir) {
  std::error_code ec;
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    struct stat st {};
    if (::lstat(entry.path().c_str(), &st) != 0) return "an entry that cannot be read ('" + entry.path().filename().string() + "')";
    if (!S_ISREG(st.st_mode)) found.push_back(EntryKind(st.st_mode) + " '" + entry.path().filename().string() + "'");
  }
  if (ec) return "a listing that cannot be read";
  if (found.empty()) return "";
  std::sort(found.begin(), found.end());
  return found.front();
}

bool HasMarker(const std::string& dir) {
  struct stat st {};
  return ::lstat((fs::path(dir) / kOutputMarker).c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// The output folder (its name) that the marker in `dir` was written for,
// or "" (no marker, unreadable, or one written before markers named it).
std::string MarkerTarget(const std::string& dir) {
  const int fd = ::open((fs::path(dir) / kOutputMarker).c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return "";
  char buffer[4096];
  const ssize_t n = ::read(fd, buffer, sizeof buffer);
  ::close(fd);
  if (n <= 0) return "";
  const nlohmann::json marker = nlohmann::json::parse(std::string(buffer, static_cast<size_t>(n)), nullptr, false);
  if (!marker.is_object() || !marker.contains("output_folder") || !marker["output_folder"].is_string()) return "";
  return marker["output_folder"].get<std::string>();
}

std::string LockPathOf(const fs::path& folder) {
  return (folder.parent_path() / std::string(".").append(folder.filename().string()).append(".lock")).string();
}

// The pid written into a lock file, or "" if none is (yet).
std::string WrittenPid(int fd) {
  char holder[32] = {0};
  const ssize_t n = ::pread(fd, holder, sizeof holder - 1, 0);
  std::string who = n > 0 ? std::string(holder, static_cast<size_t>(n)) : "";
  while (!who.empty() && (who.back() == '\n' || who.back() == ' ')) who.pop_back();
  if (who.empty() || who.size() > 10 || who.find_first_not_of("0123456789") != std::string::npos) return "";
  return who;
}

bool IsAlive(const std::string& pid) {
  const long p = std::stol(pid);
  return p > 0 && (::kill(static_cast<pid_t>(p), 0) == 0 || errno == EPERM);
}

// The pid written into a held lock file; the holder writes it just after
// taking the lock, so a reader may have to wait a moment for it.
std::string HolderOf(int fd) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    const std::string who = WrittenPid(fd);
    if (!who.empty()) return std::string("pid ").append(who);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return "pid unknown";
}

// "pid N" of the process holding the lock of `folder`, or "" if none does.
// The probe holds a shared flock for the moment of the test only; a claim
// that meets it retries (see the constructor), so it cannot refuse one.
std::string LockHolder(const fs::path& folder) {
  const std::string path = LockPathOf(folder);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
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

// The pid in a staging folder's name ".<base>.staging-<pid>[-<k>]", or -1.
long StagingPid(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0) return -1;
  std::string rest = name.substr(prefix.size());
  const size_t dash = rest.find('-');
  if (dash != std::string::npos) {
    const std::string k = rest.substr(dash + 1);
    if (k.empty() || k.size() > 4 || k.find_first_not_of("0123456789") != std::string::npos) return -1;
    rest = rest.substr(0, dash);
  }
  if (rest.empty() || rest.size() > 10 || rest.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stol(rest);
}

// A staging folder of the output folder `base`: its name is
// ".<base>.staging-<pid>[-<k>]", it is a real folder (not a link) holding
// only regular files, and it is empty (a kill between its mkdir and its
// marker) or its marker names `base` as the folder it was written for. A
// job's output that merely has such a name (`--out .x.staging-7`) names
// itself in its marker and is never taken for one.
bool IsStagingOf(const std::string& path, const std::string& base) {
  if (StagingPid(fs::path(path).filename().string(), "." + base + ".staging-") < 0 || !IsDirectory(path)) return false;
  std::error_code ec;
  if (fs::is_empty(path, ec) && !ec) return true;
  return FirstForeignEntry(path).empty() && MarkerTarget(path) == base;
}

// A staging folder of `base` whose pid (from its name) is not alive.
bool IsDeadStaging(const fs::directory_entry& entry, const std::string& base) {
  const std::string path = entry.path().string();
  if (!IsStagingOf(path, base)) return false;
  const long pid = StagingPid(entry.path().filename().string(), "." + base + ".staging-");
  if (pid == ::getpid()) return true;  // a leftover of an earlier process with our pid
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

std::string MarkerContent(const std::string& base) {
  nlohmann::json marker;
  marker["written_by"] = std::string("antenna ") + ANTENNA_VERSION;
  marker["output_folder"] = base;
  marker["meaning"] = "this folder is a job's output; the next job with this --out replaces it whole";
  return marker.dump() + "\n";
}

// A lock file is the tool's if it is a regular file with one link that is
// empty or holds a pid (what the tool writes into it).
std::string NotALockFile(int fd, const std::string& path) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return Errno(path + ": cannot read the lock file");
  if (!S_ISREG(st.st_mode)) return path + ": is " + EntryKind(st.st_mode) + ", not the tool's lock file; nothing written";
  if (st.st_nlink != 1) {
    return path + ": has " + std::to_string(st.st_nlink) +
           " hard links, so it is not the tool's lock file (which has one); nothing written";
  }
  if (st.st_size > 0 && (st.st_size > 16 || WrittenPid(fd).empty())) {
    return path + ": holds something other than a pid, so it is not the tool's lock file; nothing written";
  }
  return "";
}

}  // namespace

bool IsJobOutputFolder(const std::string& path) {
  return IsDirectory(path) && HasMarker(path) && FirstForeignEntry(path).empty();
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

  // The parent folders: each one a folder (a symbolic link to a folder is
  // one), missing ones made below.
  std::vector<fs::path> missing;
  for (fs::path a = fs::path(parent_); !a.empty(); a = a.parent_path()) {
    const PathKind kind = KindFollowingLinks(a.string());
    if (kind == PathKind::kFolder) break;
    if (kind == PathKind::kLinkLoop) {
      throw OutputFolderError(a.string() + ": a loop of symbolic links, not a folder; nothing written");
    }
    if (kind == PathKind::kNotFolder) throw OutputFolderError(a.string() + ": is not a folder; nothing written");
    if (kind == PathKind::kUnreadable) throw OutputFolderError(Errno(a.string() + ": cannot be read; nothing written"));
    missing.push_back(a);
    if (a == a.root_path() || !a.has_parent_path() || a.parent_path() == a) break;
  }

  struct stat st {};
  if (::lstat(dir_.c_str(), &st) == 0) {
    if (S_ISLNK(st.st_mode)) {
      throw OutputFolderError(dir_ + ": is a symbolic link; an output folder must be a folder of its own (a folder "
                                     "above it may be a link); nothing written");
    }
    if (!S_ISDIR(st.st_mode)) throw OutputFolderError(dir_ + ": exists and is not a folder; nothing written");
    std::error_code ec;
    if (!fs::is_empty(dir_, ec) && !IsJobOutputFolder(dir_)) {
      throw OutputFolderError(dir_ + ": exists and holds something other than a job's output (" +
                              (HasMarker(dir_) ? FirstForeignEntry(dir_) + " inside it" : std::string("no ") + kOutputMarker) +
                              "); refusing to replace it");
    }
    existed_ = true;
  }

  try {
    Claim(missing);
  } catch (...) {
    Release();
    throw;
  }
}

void OutputFolder::Claim(const std::vector<fs::path>& missing) {
  // Parent folders: made here, removed again if nothing is committed (a
  // signal removes them too: they are registered as they are made).
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    std::string reason;
    cleanup_->Atomically([&] {
      if (::mkdir(it->c_str(), 0755) == 0) {
        created_.push_back(it->string());
        cleanup_->AddCreatedFolder(it->string());
      } else if (errno != EEXIST) {
        reason = Errno(it->string() + ": cannot create the parent folder");
      } else if (KindFollowingLinks(it->string()) != PathKind::kFolder) {
        reason = it->string() + ": is not a folder (a dangling symbolic link?); nothing written";
      }
    });
    if (!reason.empty()) throw OutputFolderError(reason);
  }
  if (KindFollowingLinks(parent_) != PathKind::kFolder) throw OutputFolderError(parent_ + ": is not a folder; nothing written");

  // The lock. Its file is removed when the claim ends, so a lock is only
  // ours once the file we locked is still the one at its path. It is never
  // followed through a link, and only a file the tool could have made (one
  // link, empty or a pid) is taken. Another claim's probe of its parents
  // (LockHolder) holds a shared lock for a moment: a busy lock without a
  // live pid in it is tried again for up to a second.
  lock_path_ = (fs::path(parent_) / ("." + base_ + ".lock")).string();
  for (int attempt = 0;; ++attempt) {
    std::string refusal, busy;
    bool held = false, changed = false, live_holder = false;
    cleanup_->Atomically([&] {
      const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644);
      if (fd < 0) {
        refusal = errno == ELOOP ? lock_path_ + ": is a symbolic link, not the tool's lock file; nothing written"
                                 : Errno(lock_path_ + ": cannot create the lock file");
        return;
      }
      refusal = NotALockFile(fd, lock_path_);
      if (!refusal.empty()) {
        ::close(fd);
        return;
      }
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const std::string pid = WrittenPid(fd);
        busy = pid.empty() ? "unknown" : pid;
        live_holder = !pid.empty() && IsAlive(pid);  // a writer: refused at once
        ::close(fd);
        return;
      }
      struct stat mine {}, now {};
      if (::fstat(fd, &mine) != 0 || ::lstat(lock_path_.c_str(), &now) != 0 || mine.st_ino != now.st_ino ||
          mine.st_dev != now.st_dev) {
        changed = true;
        ::close(fd);
        return;
      }
      refusal = NotALockFile(fd, lock_path_);  // what was checked before the lock may have changed
      if (!refusal.empty()) {
        ::close(fd);
        return;
      }
      lock_fd_ = fd;
      cleanup_->AddLockFile(lock_path_);
      held = true;
    });
    if (!refusal.empty()) throw OutputFolderError(refusal);
    if (held) break;
    if (!busy.empty() && (live_holder || attempt >= kLockAttempts)) {
      throw OutputFolderError(dir_ + ": another antenna process (pid " + busy + ") is writing this folder; nothing written");
    }
    if (changed && attempt >= kLockAttempts) {
      throw OutputFolderError(lock_path_ + ": the lock file keeps changing; nothing written");
    }
    if (!busy.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(lock_fd_, 0) != 0) throw std::runtime_error(Errno("cannot write the lock file " + lock_path_));
  WriteAll(lock_fd_, pid, lock_path_);

  // Leftovers of runs that were killed (we hold the lock: none is alive).
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent_, ec)) {
    if (IsDeadStaging(entry, base_)) RemoveOutputTree(entry.path().string());
  }
}

void OutputFolder::Release() {
  cleanup_->Atomically([&] {
    if (!staging_.empty() && !committed_) {
      RemoveOutputTree(staging_);
      cleanup_->RemovePath(staging_);
    }
    if (lock_fd_ >= 0) {
      ::unlink(lock_path_.c_str());  // while held: a process that opened it retries
      ::close(lock_fd_);             // releases the flock
      lock_fd_ = -1;
      cleanup_->RemoveLockFile(lock_path_);
    }
    for (auto c = created_.rbegin(); c != created_.rend(); ++c) {
      if (!committed_) ::rmdir(c->c_str());  // only if still empty
      cleanup_->RemoveCreatedFolder(*c);
    }
    created_.clear();
  });
}

OutputFolder::~OutputFolder() { Release(); }

const std::string& OutputFolder::staging() {
  if (staging_.empty()) {
    // ".<base>.staging-<pid>", or the next free "-<k>" if something holds
    // that name (another job's output called so, say): never removed here.
    const std::string stem = (fs::path(parent_) / ("." + base_ + ".staging-" + std::to_string(::getpid()))).string();
    for (int k = 0;; ++k) {
      const std::string path = k == 0 ? stem : stem + "-" + std::to_string(k);
      if (cleanup_->MakeDirectory(path)) {
        staging_ = path;
        break;
      }
      if (cleanup_->stopped()) throw std::runtime_error("stopped by a signal");
      if (errno != EEXIST || k == 9999) throw std::runtime_error(Errno("cannot create " + path));
    }
    WriteSynced((fs::path(staging_) / kOutputMarker).string(), MarkerContent(base_),
                (fs::path(dir_) / kOutputMarker).string());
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
  // `from` now holds the previous folder, if there was one: its marker names
  // this output folder, so a removal cut short is a dead staging folder
  // (the marker goes last: see RemoveOutputTree).
  RemoveOutputTree(from);
  cleanup_->RemovePath(from);
  SyncDirectory(parent_);
}

}  // namespace antenna
