#ifndef ANTENNA_ROBUST_UNCERTAINTY_H_
#define ANTENNA_ROBUST_UNCERTAINTY_H_

// Parametric uncertainty of the 4-DOF model: which parameters are
// uncertain, how each is distributed, and how the set is expanded into
// members (corners, a grid, seeded random or Latin-hypercube samples).
//
// Every member is a pure function of (the spec, the nominal parameters, its
// index): member k is the same whether it is computed alone, in any thread,
// or in any shard or MPI rank (design/robust.md, "Reproducibility").

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "model/parameters.h"

namespace antenna {

/// One field of SystemParameters that can be uncertain, named by its
/// problem-file key under `model:`.
struct ModelParameterField {
  const char* key;   ///< e.g. "mast.base_stiffness_Nm_per_rad"
  const char* unit;  ///< e.g. "Nm/rad"
  double (*get)(const SystemParameters&);
  void (*set)(SystemParameters*, double);
};

/// Every uncertain-capable field, in the order of the model section.
const std::vector<ModelParameterField>& ModelParameterFields();
/// The field of `key`, or nullptr.
const ModelParameterField* FindModelParameter(const std::string& key);

/// How one parameter is distributed.
enum class DistributionKind {
  kUniformFactor,  ///< uniform on [lo, hi] x nominal
  kUniform,        ///< uniform on [lo, hi] (SI)
  kNormal,         ///< normal (mean, std) in SI, truncated at mean +- 4 std
  kNormalFactor,   ///< normal (mean, std) x nominal, truncated at +- 4 std
};
inline constexpr EnumNames<DistributionKind, 4> kDistributionKindNames{{{
    {DistributionKind::kUniformFactor, "factor"},
    {DistributionKind::kUniform, "range"},
    {DistributionKind::kNormal, "normal"},
    {DistributionKind::kNormalFactor, "normal_factor"},
}}};

/// The truncation of the normal distributions, in standard deviations.
inline constexpr double kNormalTruncation = 4.0;

struct UncertainParameter {
  std::string key;  ///< a ModelParameterFields() key
  DistributionKind kind = DistributionKind::kUniformFactor;
  /// [lo, hi] for the uniform kinds; (mean, std) for the normal kinds.
  double a = 1.0, b = 1.0;
};

/// How the set is expanded into members.
enum class SamplingKind {
  kCorners,         ///< every combination of the bounds: 2^p members
  kGrid,            ///< grid_points per axis, ends included: n^p members
  kRandom,          ///< `samples` independent draws
  kLatinHypercube,  ///< `samples` draws, each axis stratified into `samples` equal-probability bins
};
inline constexpr EnumNames<SamplingKind, 4> kSamplingKindNames{{{
    {SamplingKind::kCorners, "corners"},
    {SamplingKind::kGrid, "grid"},
    {SamplingKind::kRandom, "random"},
    {SamplingKind::kLatinHypercube, "latin_hypercube"},
}}};

struct UncertaintySpec {
  std::vector<UncertainParameter> parameters;
  SamplingKind sampling = SamplingKind::kLatinHypercube;
  /// Members for random and latin_hypercube (1 .. kMaxMembers).
  std::int64_t samples = 1000;
  /// Points per axis for grid (2 .. 1000; n^p <= kMaxMembers).
  int grid_points = 3;
  std::uint64_t seed = 1;

  static constexpr std::int64_t kMaxMembers = 1000000;
  static constexpr int kMaxParameters = 16;

  /// Errors start with the key under `uncertainty:` ("parameters.dish...:
  /// the lower bound must be below the upper bound"). Corners and grid need
  /// bounded (uniform) parameters.
  bool IsValid(std::string* error) const;
  /// What needs the nominal model: a factor needs a non-zero nominal value,
  /// and both ends of every parameter's support (the bounds, or the normal's
  /// truncation points) must leave the model valid (positive stiffnesses
  /// and masses). Same error form as IsValid.
  bool IsValidFor(const SystemParameters& nominal, std::string* error) const;
  /// The number of members.
  std::int64_t Members() const;
};

/// The members of a valid spec: the values of the uncertain parameters of
/// member `index` (one per spec.parameters entry, SI) from the spec alone.
/// For latin_hypercube the strata permutation of each axis is drawn once,
/// from (seed, axis), when the sampler is built (4 bytes per member and
/// axis); random draws come from MemberSeed(seed, axis, index).
class MemberSampler {
 public:
  MemberSampler(const UncertaintySpec& spec, const SystemParameters& nominal);
  std::vector<double> Values(std::int64_t index) const;
  /// The nominal parameters with member `index`'s values set.
  SystemParameters Member(std::int64_t index) const;
  SystemParameters Apply(const std::vector<double>& values) const;
  /// The values at unit coordinates u in [0, 1]^p: each axis's quantile
  /// (uniform kinds: lo + u (hi - lo); normal kinds: the truncated
  /// normal's), so that the unit cube covers the whole support; the
  /// robust design's worst-case search moves in these coordinates.
  std::vector<double> ValuesAtUnit(const std::vector<double>& u) const;
  std::int64_t size() const { return members_; }

 private:
  double Quantile(int axis, double u) const;  // u in [0, 1] -> value
  UncertaintySpec spec_;
  SystemParameters nominal_;
  std::vector<const ModelParameterField*> fields_;
  std::vector<double> nominal_values_;
  std::int64_t members_ = 0;
  std::vector<std::vector<std::uint32_t>> strata_;  // latin_hypercube: axis -> member -> stratum
};

/// A 64-bit hash of (seed, stream, index) (SplitMix64 steps): the per-member
/// seed, so that no member depends on another's draws.
std::uint64_t MemberSeed(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

}  // namespace antenna

#endif  // ANTENNA_ROBUST_UNCERTAINTY_H_
