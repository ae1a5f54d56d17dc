#ifndef ANTENNA_IO_OUTPUT_FOLDER_H_
#define ANTENNA_IO_OUTPUT_FOLDER_H_

// A job's output folder, written as a whole. The folder belongs to the job:
//
//  1. Claim: `dir` is checked (not empty, not an existing file, not an
//     existing folder that holds anything but an earlier job's output) and
//     locked through `<parent>/.<name>.lock` (flock; a second writer gets an
//     error naming the holder's pid). Leftovers of killed runs
//     (`.<name>.staging-*`) are removed.
//  2. Write: every file goes into a fresh staging folder beside `dir`.
//  3. Commit: the staging folder is swapped with `dir` in one
//     renameat2(RENAME_EXCHANGE) and the old folder removed (rename(2) when
//     `dir` is new). After a kill at any moment there is either the previous
//     complete folder or the new complete one.

#include <memory>
#include <stdexcept>
#include <string>

#include "io/cleanup.h"
#include "io/output_files.h"

namespace antenna {

/// The output folder cannot be used (bad path, in use, not ours): exit code
/// 2, nothing written.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFolder {
 public:
  /// Claims `dir` (see above); throws OutputFolderError. `cleanup` (may be
  /// null) learns the staging folder so that a signal removes it.
  OutputFolder(const std::string& dir, CleanupRegistry* cleanup);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& dir() const { return dir_; }
  /// The staging folder (created on first use).
  const std::string& staging();
  CleanupRegistry* cleanup() { return cleanup_; }

  /// Writes the files into the staging folder (and fsyncs them). Throws
  /// std::runtime_error with the system's reason on failure.
  void Write(const OutputFiles& files);
  /// Swaps the staging folder into place (see above).
  void Commit();

 private:
  std::string dir_, parent_, base_, staging_;
  int lock_fd_ = -1;
  bool committed_ = false;
  std::unique_ptr<CleanupRegistry> own_cleanup_;
  CleanupRegistry* cleanup_ = nullptr;
};

}  // namespace antenna

#endif  // ANTENNA_IO_OUTPUT_FOLDER_H_
