#include "robust/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>

namespace antenna {

const std::vector<ModelParameterField>& ModelParameterFields() {
#define ANTENNA_FIELD(KEY, UNIT, MEMBER) \
  ModelParameterField{KEY, UNIT, [](const SystemParameters& p) { return p.MEMBER; }, \
                      [](SystemParameters* p, double v) { p->MEMBER = v; }}
  static const std::vector<ModelParameterField> fields = {
      ANTENNA_FIELD("mast.length_m", "m", mast.length_m),
      ANTENNA_FIELD("mast.mass_per_length_kg_per_m", "kg/m", mast.mass_per_length_kg_per_m),
      ANTENNA_FIELD("mast.tip_mass_kg", "kg", mast.tip_mass_kg),
      ANTENNA_FIELD("mast.tip_offset_m", "m", mast.tip_offset_m),
      ANTENNA_FIELD("mast.length_ratio", "", mast.length_ratio),
      ANTENNA_FIELD("mast.base_stiffness_Nm_per_rad", "Nm/rad", mast.base_stiffness_Nm_per_rad),
      ANTENNA_FIELD("mast.joint_stiffness_Nm_per_rad", "Nm/rad", mast.joint_stiffness_Nm_per_rad),
      ANTENNA_FIELD("antenna.boom_length_m", "m", antenna.boom_length_m),
      ANTENNA_FIELD("antenna.boom_mass_kg", "kg", antenna.boom_mass_kg),
      ANTENNA_FIELD("antenna.dish_arm_length_m", "m", antenna.dish_arm_length_m),
      ANTENNA_FIELD("antenna.dish_mass_kg", "kg", antenna.dish_mass_kg),
      ANTENNA_FIELD("antenna.dish_stiffness_Nm_per_rad", "Nm/rad", antenna.dish_stiffness_Nm_per_rad),
      ANTENNA_FIELD("gimbal.stiffness_Nm_per_rad", "Nm/rad", gimbal.stiffness_Nm_per_rad),
      ANTENNA_FIELD("gimbal.damping_Nms_per_rad", "Nm s/rad", gimbal.damping_Nms_per_rad),
  };
#undef ANTENNA_FIELD
  return fields;
}

const ModelParameterField* FindModelParameter(const std::string& key) {
  for (const ModelParameterField& f : ModelParameterFields())
    if (key == f.key) return &f;
  return nullptr;
}

std::uint64_t MemberSeed(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  const auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(mix(mix(seed) ^ stream) ^ index);
}

namespace {

// A uniform number in (0, 1) from 53 bits of a hash.
double UnitInterval(std::uint64_t h) { return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53; }

bool IsUniform(DistributionKind k) { return k == DistributionKind::kUniformFactor || k == DistributionKind::kUniform; }
bool IsFactor(DistributionKind k) {
  return k == DistributionKind::kUniformFactor || k == DistributionKind::kNormalFactor;
}

// The values a parameter can take: [lo, hi] of the uniform kinds, the
// truncation points of the normal ones (before the factor).
std::pair<double, double> Support(const UncertainParameter& p) {
  if (IsUniform(p.kind)) return {p.a, p.b};
  return {p.a - kNormalTruncation * p.b, p.a + kNormalTruncation * p.b};
}

}  // namespace

std::int64_t UncertaintySpec::Members() const {
  const auto p = static_cast<int>(parameters.size());
  switch (sampling) {
    case SamplingKind::kCorners: return p >= 62 ? kMaxMembers + 1 : std::int64_t{1} << p;
    case SamplingKind::kGrid: {
      double n = std::pow(static_cast<double>(grid_points), p);
      return n > static_cast<double>(kMaxMembers) ? kMaxMembers + 1 : static_cast<std::int64_t>(std::llround(n));
    }
    case SamplingKind::kRandom:
    case SamplingKind::kLatinHypercube: return samples;
  }
  return 0;
}

bool UncertaintySpec::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (parameters.empty()) return fail("parameters: at least one uncertain parameter");
  if (static_cast<int>(parameters.size()) > kMaxParameters) return fail("parameters: at most 16");
  for (size_t i = 0; i < parameters.size(); ++i) {
    const UncertainParameter& p = parameters[i];
    const std::string key = "parameters." + p.key;
    if (!FindModelParameter(p.key)) return fail(key + ": not a model parameter");
    for (size_t j = 0; j < i; ++j)
      if (parameters[j].key == p.key) return fail(key + ": listed twice");
    if (!std::isfinite(p.a) || !std::isfinite(p.b)) return fail(key + ": values must be finite");
    if (IsUniform(p.kind) && !(p.a < p.b)) return fail(key + ": the lower bound must be below the upper bound");
    if (!IsUniform(p.kind) && !(p.b > 0.0)) return fail(key + ": the standard deviation must be positive");
    if ((sampling == SamplingKind::kCorners || sampling == SamplingKind::kGrid) && !IsUniform(p.kind)) {
      return fail(key + ": " + kSamplingKindNames.Name(sampling) +
                  " sampling needs a bounded parameter (factor or range), not a normal distribution");
    }
  }
  if (grid_points < 2 || grid_points > 1000) return fail("grid_points: must be between 2 and 1000");
  if (samples < 1 || samples > kMaxMembers) return fail("samples: must be between 1 and 1000000");
  if (Members() > kMaxMembers) {
    return fail(std::string(sampling == SamplingKind::kCorners ? "parameters" : "grid_points") +
                ": more than 1000000 members (" + kSamplingKindNames.Name(sampling) + ")");
  }
  return true;
}

bool UncertaintySpec::IsValidFor(const SystemParameters& nominal, std::string* error) const {
  if (!IsValid(error)) return false;
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  for (const UncertainParameter& p : parameters) {
    const std::string key = "parameters." + p.key;
    const ModelParameterField* field = FindModelParameter(p.key);
    const double nominal_value = field->get(nominal);
    if (IsFactor(p.kind) && nominal_value == 0.0) {
      return fail(key + ": the nominal value is 0, so a factor cannot vary it; give a range");
    }
    const auto [lo, hi] = Support(p);
    for (double end : {lo, hi}) {
      SystemParameters q = nominal;
      field->set(&q, IsFactor(p.kind) ? end * nominal_value : end);
      std::string why;
      if (!q.IsValid(&why)) return fail(key + ": reaches an impossible model (" + why + ")");
    }
  }
  return true;
}

MemberSampler::MemberSampler(const UncertaintySpec& spec, const SystemParameters& nominal)
    : spec_(spec), nominal_(nominal) {
  std::string error;
  if (!spec_.IsValidFor(nominal_, &error)) throw std::invalid_argument(error);
  members_ = spec_.Members();
  for (const UncertainParameter& p : spec_.parameters) {
    fields_.push_back(FindModelParameter(p.key));
    nominal_values_.push_back(fields_.back()->get(nominal_));
  }
  if (spec_.sampling == SamplingKind::kLatinHypercube) {
    // Fisher-Yates with unbiased draws from the (seed, axis) stream.
    for (size_t axis = 0; axis < fields_.size(); ++axis) {
      std::vector<std::uint32_t> perm(static_cast<size_t>(members_));
      for (std::int64_t i = 0; i < members_; ++i) perm[i] = static_cast<std::uint32_t>(i);
      std::uint64_t counter = 0;
      for (std::int64_t i = members_ - 1; i > 0; --i) {
        const std::uint64_t range = static_cast<std::uint64_t>(i) + 1;
        const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % range);
        std::uint64_t h;
        do h = MemberSeed(spec_.seed, 1000 + axis, counter++);
        while (h >= limit);
        std::swap(perm[i], perm[h % range]);
      }
      strata_.push_back(std::move(perm));
    }
  }
}

double MemberSampler::Quantile(int axis, double u) const {
  const UncertainParameter& p = spec_.parameters[axis];
  double v;
  if (IsUniform(p.kind)) {
    v = p.a + u * (p.b - p.a);
  } else {
    static const boost::math::normal standard;
    const double lo = boost::math::cdf(standard, -kNormalTruncation);
    const double hi = boost::math::cdf(standard, kNormalTruncation);
    v = p.a + p.b * boost::math::quantile(standard, lo + u * (hi - lo));
  }
  return IsFactor(p.kind) ? v * nominal_values_[axis] : v;
}

std::vector<double> MemberSampler::Values(std::int64_t index) const {
  if (index < 0 || index >= members_) throw std::out_of_range("MemberSampler: member index out of range");
  const int p = static_cast<int>(fields_.size());
  std::vector<double> values(p);
  std::int64_t rest = index;
  for (int axis = 0; axis < p; ++axis) {
    double u = 0.0;
    switch (spec_.sampling) {
      case SamplingKind::kCorners:
        u = static_cast<double>((index >> axis) & 1);
        break;
      case SamplingKind::kGrid:
        u = static_cast<double>(rest % spec_.grid_points) / (spec_.grid_points - 1);
        rest /= spec_.grid_points;
        break;
      case SamplingKind::kRandom:
        u = UnitInterval(MemberSeed(spec_.seed, axis, static_cast<std::uint64_t>(index)));
        break;
      case SamplingKind::kLatinHypercube:
        u = (strata_[axis][index] + UnitInterval(MemberSeed(spec_.seed, axis, static_cast<std::uint64_t>(index)))) /
            static_cast<double>(members_);
        break;
    }
    values[axis] = Quantile(axis, u);
  }
  return values;
}

SystemParameters MemberSampler::Apply(const std::vector<double>& values) const {
  if (values.size() != fields_.size()) throw std::invalid_argument("MemberSampler: one value per uncertain parameter");
  SystemParameters q = nominal_;
  for (size_t axis = 0; axis < fields_.size(); ++axis) fields_[axis]->set(&q, values[axis]);
  return q;
}

std::vector<double> MemberSampler::ValuesAtUnit(const std::vector<double>& u) const {
  if (u.size() != fields_.size()) throw std::invalid_argument("MemberSampler: one coordinate per uncertain parameter");
  std::vector<double> values(u.size());
  for (size_t axis = 0; axis < u.size(); ++axis) {
    if (!(u[axis] >= 0.0 && u[axis] <= 1.0)) throw std::invalid_argument("MemberSampler: unit coordinates are in [0, 1]");
    values[axis] = Quantile(static_cast<int>(axis), u[axis]);
  }
  return values;
}

SystemParameters MemberSampler::Member(std::int64_t index) const { return Apply(Values(index)); }

}  // namespace antenna
