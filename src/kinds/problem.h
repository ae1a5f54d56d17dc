#ifndef ANTENNA_KINDS_PROBLEM_H_
#define ANTENNA_KINDS_PROBLEM_H_

// Problem files: one job per YAML file (README, design/inputs.md). A Problem
// is the fields every job has plus the job's own input, a std::variant over
// the registered job kinds (JobKinds below); RunProblem (drivers/run_job.h)
// dispatches it with std::visit, so a kind without a Run does not compile.

#include <memory>
#include <type_traits>
#include <string>
#include <variant>
#include <vector>

#include "kinds/design_kind.h"
#include "kinds/fe_modes_kind.h"
#include "kinds/identify_kind.h"
#include "kinds/maneuver_kind.h"
#include "kinds/modes_kind.h"
#include "kinds/montecarlo_kind.h"
#include "kinds/response_kind.h"
#include "kinds/slew_design_kind.h"
#include "kinds/slew_kind.h"
#include "model/parameters.h"

namespace antenna {

class YamlMap;

/// The registry: every job kind, once. Adding a kind is one entry here.
template <class... Kinds>
struct KindList {
  using Input = std::variant<typename Kinds::Input...>;
};
using JobKinds =
    KindList<IdentifyKind, ModesKind, ManeuverKind, ResponseKind, DesignKind, MonteCarloKind, FeModesKind,
             SlewKind, SlewDesignKind>;
using JobInput = JobKinds::Input;

/// The kind whose Input is `Input` (void if none).
template <class Input, class List>
struct KindForInput;
template <class Input>
struct KindForInput<Input, KindList<>> {
  using type = void;
};
template <class Input, class First, class... Rest>
struct KindForInput<Input, KindList<First, Rest...>> {
  using type = std::conditional_t<std::is_same_v<Input, typename First::Input>, First,
                                  typename KindForInput<Input, KindList<Rest...>>::type>;
};

/// Runs the kind that owns `Input`.
template <class Input>
JobOutcome RunKindOf(const struct Problem& problem, const Input& input, const RunControl& control) {
  return KindForInput<Input, JobKinds>::type::Run(problem, input, control);
}

/// "identify, modes, ...": the `kind:` values, in registry order.
std::vector<std::string> JobKindNames();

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
  ModelVariant variant = ModelVariant::kConsistent;
  SystemParameters system;   ///< for kinds with kUsesModel
  /// Write PNG/SVG plots next to the tables (needs gnuplot).
  bool plots = false;
  bool uses_model = false;   ///< the kind reads variant: and model: (system is its model)
  std::vector<PublishedValue> published;
  std::vector<std::string> overrides;  ///< the --set items, as given
  JobInput input;
  std::string text;  ///< the problem file's text, as read
  /// The parsed file, for errors found when the job runs (JobInputError).
  std::shared_ptr<const YamlMap> source;

  /// The `kind:` value of `input`.
  std::string kind() const;
  /// Throws the ProblemError for `key` at its line (or override).
  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const;
};

/// Bounds of the common fields.
inline constexpr std::size_t kMaxNameLength = 200;
inline constexpr std::size_t kMaxPublishedRows = 1000;

/// Reads and validates a problem file. Throws ProblemError (one line naming
/// file, line and key) on any unknown or duplicate key, missing key, wrong
/// type, out-of-range or physically impossible value. `overrides` are
/// "path.to.key=value" items applied before reading (antenna run --set).
Problem LoadProblem(const std::string& file, const std::vector<std::string>& overrides = {});
/// The same from a text (`file` names it in errors): the fuzz target's entry.
Problem ParseProblem(const std::string& text, const std::string& file,
                     const std::vector<std::string>& overrides = {});

/// The identity of a job: a 64-bit FNV-1a hash (16 hex digits) of the
/// problem text and the overrides. Shards of one job share it (antenna merge).
std::string JobId(const Problem& problem);

/// The *.yaml files of `directory`, sorted. A missing directory, a file
/// instead of one, and a directory without problem files are ProblemErrors.
std::vector<std::string> ProblemFilesIn(const std::string& directory);

/// The unit of the last digit of a printed number ("0.4903" -> 1e-4,
/// "-0.748E-2" -> 1e-5, "1.867e6" -> 1e3). Returns false if not a number.
bool ParsePrinted(const std::string& printed, double* value, double* last_digit_unit);

}  // namespace antenna

#endif  // ANTENNA_KINDS_PROBLEM_H_
