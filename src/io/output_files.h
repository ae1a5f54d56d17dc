#ifndef ANTENNA_IO_OUTPUT_FILES_H_
#define ANTENNA_IO_OUTPUT_FILES_H_

// Writing results: every file goes to a temporary name first and is renamed
// into place, so a failed job never leaves partial output.

#include <string>
#include <utility>
#include <vector>

namespace antenna {

/// Named file contents of one job ("summary.json", "eigenvalues.csv", ...).
using OutputFiles = std::vector<std::pair<std::string, std::string>>;

/// Writes `content` to `path` through a temporary file in the same
/// directory and an atomic rename. Throws std::runtime_error on failure.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// Creates `directory` if needed and writes every file into it atomically.
void WriteOutputFiles(const std::string& directory, const OutputFiles& files);

}  // namespace antenna

#endif  // ANTENNA_IO_OUTPUT_FILES_H_
