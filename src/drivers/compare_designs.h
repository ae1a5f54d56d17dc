#ifndef ANTENNA_JOBS_COMPARE_DESIGNS_H_
#define ANTENNA_JOBS_COMPARE_DESIGNS_H_

// Runs every design problem of a directory and tabulates what each
// formulation buys under the same motor limit.

#include <string>

#include <nlohmann/json.hpp>

#include "io/output_files.h"

namespace antenna {

/// The design summaries of every `kind: design` problem under `directory`
/// (sorted by file name), as a JSON array of rows.
nlohmann::json CompareDesigns(const std::string& directory);

/// designs.md (a Markdown table) and designs.json from those rows.
OutputFiles DesignComparisonFiles(const nlohmann::json& rows, const std::string& title);

}  // namespace antenna

#endif  // ANTENNA_JOBS_COMPARE_DESIGNS_H_
