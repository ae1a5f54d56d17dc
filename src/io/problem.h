#ifndef ANTENNA_IO_PROBLEM_H_
#define ANTENNA_IO_PROBLEM_H_

// Problem files: one job per YAML file (README, design/architecture.md).

#include <string>
#include <vector>

#include "jobs/identify_job.h"
#include "jobs/design_job.h"
#include "jobs/maneuver_job.h"
#include "jobs/response_job.h"
#include "linear/eigen_analysis.h"
#include "model/parameters.h"

namespace antenna {

enum class JobKind { kIdentify, kModes, kManeuver, kResponse, kDesign };

const char* ToString(JobKind kind);

/// A number the report prints, and where the job's summary has it.
struct PublishedValue {
  std::string quantity;      ///< what it is, e.g. "case 1, mode 2: omega [rad/s]"
  std::string path;          ///< JSON pointer into summary.json
  std::string printed;       ///< the report's digits, verbatim
  double value = 0.0;        ///< printed, as a number
  /// Allowed |computed - value|. Default: one unit of the last printed digit
  /// (the report rounds there, and its single-precision runs move that digit
  /// by up to one; design/errata.md).
  double tolerance_abs = 0.0;
  bool checked = true;       ///< false: an information row, no tolerance
  std::string why;           ///< the reason for a non-default tolerance or no check
  int line = 0;
};

struct Problem {
  std::string file;
  std::string name;          ///< results go to results/<name>/
  std::string description;
  JobKind kind = JobKind::kModes;
  ModelVariant variant = ModelVariant::kConsistent;
  SystemParameters system;
  int model_line = 1;        ///< where model errors are reported
  double pitch_angle_rad = 0.0;
  EigenAnalysisOptions eigen;
  IdentifyJobInput identify;
  ManeuverJobInput maneuver;
  ResponseJobInput response;
  DesignJobInput design;
  /// response: the gains as given (units "report" or "si"), for the summary.
  std::string gain_units;
  Vector8d gains_as_given = Vector8d::Zero();
  /// Write PNG/SVG plots next to the tables (needs gnuplot).
  bool plots = false;
  std::vector<PublishedValue> published;
};

/// Reads and validates a problem file. Throws ProblemError (one line naming
/// file, line and key) on any unknown key, missing key, wrong type or
/// physically impossible value.
Problem LoadProblem(const std::string& file);

/// The unit of the last digit of a printed number ("0.4903" -> 1e-4,
/// "-0.748E-2" -> 1e-5, "1.867e6" -> 1e3). Returns false if not a number.
bool ParsePrinted(const std::string& printed, double* value, double* last_digit_unit);

}  // namespace antenna

#endif  // ANTENNA_IO_PROBLEM_H_
