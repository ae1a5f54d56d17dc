#ifndef ANTENNA_KINDS_JOB_KIND_H_
#define ANTENNA_KINDS_JOB_KIND_H_

// What every job kind brings (design/architecture.md, "Adding a job kind"):
//
//   struct FooKind {
//     using Input = FooJobInput;                 // the pure job's input
//     static constexpr const char* kName = "foo";  // `kind: foo`
//     static constexpr bool kUsesModel = true;   // reads variant: and model:
//     static Input Read(YamlMap& top);           // its sections; IsValid at the line
//     static JobOutcome Run(const Problem&, const Input&, const RunControl&);
//   };
//
// and one entry in the JobKinds list of kinds/problem.h. Read only reads and
// validates; Run calls the pure job, then turns its result into the summary,
// the tables and the plot specs. Nothing here touches a file.

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/run_control.h"
#include "io/output_files.h"
#include "io/plots.h"

namespace antenna {

struct Problem;
class YamlMap;

/// What a job kind's Run returns; the driver adds the common fields
/// (problem, file, kind, success, termination, overrides, wall time).
struct JobOutcome {
  nlohmann::json summary = nlohmann::json::object();
  OutputFiles tables;           ///< CSV files, name -> content
  std::string plot_csv;         ///< the table the plots are drawn from ("" none)
  std::vector<PlotSpec> plots;  ///< the kind's diagrams
  bool success = true;          ///< false: exit code 3, summary with success: false
  std::string termination = "completed";  ///< the typed termination's name
  std::string failure;          ///< one line: why it is not a success
  /// False on the MPI ranks other than 0: they computed their part and
  /// write nothing.
  bool write = true;
};

/// A problem-file value that the job finds it cannot use only when it runs
/// (a mass matrix that is not positive definite, gains out of range for this
/// model). `key` is the dotted key path whose line the error names.
class JobInputError : public std::runtime_error {
 public:
  JobInputError(std::string key, const std::string& problem)
      : std::runtime_error(problem), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace antenna

#endif  // ANTENNA_KINDS_JOB_KIND_H_
