#ifndef ANTENNA_IO_OUTPUT_FOLDER_H_
#define ANTENNA_IO_OUTPUT_FOLDER_H_

// A job's output folder, written as a whole. The folder belongs to the job:
//
//  1. Claim: `dir` is checked: not empty, not an existing file, not a
//     symbolic link, and if it exists, the tool's own (it carries the
//     marker file `.antenna-output` and holds only regular files) or empty.
//     The folders above it may be symbolic links to folders (followed); a
//     loop of links is refused. No folder above it may be a job's output
//     folder or be claimed by a running job (its commit would replace `dir`
//     with it), and `dir` may not be one of `inputs` or lie above or below
//     one. It is locked through `<parent>/.<name>.lock` (flock; a second
//     writer gets an error naming the holder's pid). The lock file is
//     opened without following links and taken only if the tool could have
//     made it: a regular file with one link, empty or holding a pid;
//     anything else at that path (a link, a hard link to a user's file, a
//     FIFO, a file with other content) is refused and left alone.
//     Leftovers of killed runs are removed: `.<name>.staging-<pid>[-<k>]`
//     folders of a dead pid that hold only regular files and whose marker
//     names `<name>` as the folder they were written for (or that are
//     empty). A folder of that name whose marker names another folder (a
//     job's output called `.x.staging-7`), or that is not the tool's own,
//     is never touched.
//  2. Write: every file goes into a fresh staging folder beside `dir`,
//     which starts with the marker (naming `dir`'s name); a name taken by
//     something else gets the next free `-<k>` suffix.
//  3. Commit: the target is checked again (a folder that appeared inside it,
//     or in its place, while the job ran is refused: OutputFolderError), the
//     staging folder is swapped with `dir` in one renameat2(RENAME_EXCHANGE)
//     and the old folder removed (rename(2) when `dir` is new). After a kill
//     at any moment there is either the previous complete folder or the new
//     complete one.
//
// A claim that is never committed (bad input found while the job ran, a
// failure, a full disk when the lock's pid is written, SIGINT/SIGTERM/
// SIGHUP) leaves nothing: the staging folder, the lock file and every
// parent folder the claim created are removed again (a signal's cleanup
// through the CleanupRegistry, where each is registered as it is made).

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/cleanup.h"
#include "io/output_files.h"

namespace antenna {

/// The output folder cannot be used (bad path, in use, not ours): exit code
/// 2, nothing written.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// True if `path` is a folder that carries kOutputMarker and holds no
/// folder (a job's output is flat): one that a new job may replace whole.
bool IsJobOutputFolder(const std::string& path);

class OutputFolder {
 public:
  /// Claims `dir` (see above); throws OutputFolderError. `cleanup` (may be
  /// null) learns the staging folder so that a signal removes it. `inputs`:
  /// folders the job reads (antenna merge's shards): `dir` may be none of
  /// them, nor above or below one.
  OutputFolder(const std::string& dir, CleanupRegistry* cleanup, const std::vector<std::string>& inputs = {});
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& dir() const { return dir_; }
  /// The staging folder (created on first use, with the marker).
  const std::string& staging();
  CleanupRegistry* cleanup() { return cleanup_; }

  /// Writes the files into the staging folder (and fsyncs them). Throws
  /// std::runtime_error with the system's reason on failure.
  void Write(const OutputFiles& files);
  /// Swaps the staging folder into place (see above).
  void Commit();

 private:
  /// How often a busy lock (or a lock file that changed under us) is tried
  /// again, 5 ms apart, before the claim is refused.
  static constexpr int kLockAttempts = 200;

  /// The claim after the path checks: parent folders, the lock, the dead
  /// staging folders. Throws; the constructor then
  /// Release()s what was made.
  void Claim(const std::vector<std::filesystem::path>& missing);
  /// Undoes the claim (staging folder unless committed, lock file, parent
  /// folders the claim made while still empty), atomically with respect
  /// to a signal.
  void Release();
  void CheckTargetIsStillOurs() const;

  std::string dir_, parent_, base_, staging_, lock_path_;
  bool existed_ = false;                 ///< `dir` existed when claimed
  std::vector<std::string> created_;     ///< parent folders the claim made, deepest last
  int lock_fd_ = -1;
  bool committed_ = false;
  std::unique_ptr<CleanupRegistry> own_cleanup_;
  CleanupRegistry* cleanup_ = nullptr;
};

}  // namespace antenna

#endif  // ANTENNA_IO_OUTPUT_FOLDER_H_
