#ifndef ANTENNA_IO_CLEANUP_H_
#define ANTENNA_IO_CLEANUP_H_

// What must not outlive an interrupted run: staging folders and child
// processes (gnuplot). The CLI owns one CleanupRegistry and a thread that
// waits for SIGINT, SIGTERM and SIGHUP; on a signal it takes the registry's
// lock (so no commit is half done), kills the children, removes the
// folders and exits. Code that creates such things registers them here.

#include <sys/types.h>

#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace antenna {

/// The marker file that makes a folder a job's output (its content: one
/// JSON object naming the tool and the version that wrote it;
/// io/output_folder.h).
inline constexpr const char* kOutputMarker = ".antenna-output";

/// Removes the folder `path` and what it holds, its kOutputMarker last: a
/// removal cut short (SIGKILL) leaves a folder that still carries the
/// marker (which names the output folder it was written for), so the next
/// claim of that output recognises it as a dead staging folder and removes
/// it (a folder that lost its marker first would be kept forever as not
/// the tool's own). No error is reported.
void RemoveOutputTree(const std::string& path);

class CleanupRegistry {
 public:
  /// Creates the folder and registers it, atomically with respect to a
  /// signal: false (nothing created) once the cleanup has run.
  bool MakeDirectory(const std::string& path);
  void RemovePath(const std::string& path);
  /// Runs `step` under the registry's lock, so that a signal's cleanup runs
  /// wholly before or wholly after it (a signal that arrives meanwhile waits
  /// for it). What `step` creates and registers (below) is then never left
  /// behind by a signal. The lock is recursive: `step` may call the
  /// registry's other members.
  void Atomically(const std::function<void()>& step);
  /// A lock file this process holds: a signal unlinks it (after the staging
  /// folders are gone; the flock itself goes with the process).
  void AddLockFile(const std::string& path);
  void RemoveLockFile(const std::string& path);
  /// A parent folder that a claim created (register them in the order made):
  /// a signal removes them again, deepest first, each only while empty.
  void AddCreatedFolder(const std::string& path);
  void RemoveCreatedFolder(const std::string& path);
  /// Runs `spawn` (which returns the child's pid, or -1) and registers the
  /// child, atomically with respect to a signal; -1 without running it once
  /// the cleanup has run.
  pid_t SpawnChild(const std::function<pid_t()>& spawn);
  void RemoveChild(pid_t pid);

  /// Held while a folder is swapped into place: a signal waits for it.
  std::mutex& commit_mutex() { return commit_mutex_; }
  /// True once CleanUp ran: nothing may be committed after it.
  bool stopped() const { return stopped_; }

  /// Kills the children (SIGTERM, then SIGKILL), removes the paths, the lock
  /// files and the created (still empty) parent folders, prints one line
  /// and exits with 128 + `signal_number`, all under the
  /// registry's lock, so no other thread creates anything after it. Called
  /// by the signal thread with commit_mutex held.
  [[noreturn]] void CleanUpAndExit(int signal_number);

 private:
  std::recursive_mutex mutex_;
  std::mutex commit_mutex_;
  std::set<std::string> paths_;
  std::set<std::string> lock_files_;
  std::vector<std::string> created_folders_;  ///< in the order made
  std::set<pid_t> children_;
  bool stopped_ = false;
};

/// Blocks SIGINT, SIGTERM and SIGHUP in the calling thread (call it in main
/// before any other thread starts, so every thread inherits the mask) and
/// starts the thread that waits for them and runs `registry.CleanUpAndExit()`:
/// exits with 128 + the signal number.
void StartSignalCleanup(CleanupRegistry* registry);

}  // namespace antenna

#endif  // ANTENNA_IO_CLEANUP_H_
