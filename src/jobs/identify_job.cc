#include "jobs/identify_job.h"

#include <stdexcept>
#include <string>

namespace antenna {

bool IdentifyJobInput::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!data.IsValid(error)) return false;
  if (targets) {
    const MastIdentificationTargets& t = *targets;
    if (!(t.omega1_rad_s > 0.0 && t.omega1_rad_s <= 1e4)) return fail("targets.omega1_rad_s: must be in (0, 1e4] rad/s");
    if (!(t.omega2_rad_s > t.omega1_rad_s && t.omega2_rad_s <= 1e4)) {
      return fail("targets.omega2_rad_s: must be above omega1_rad_s and at most 1e4 rad/s");
    }
    if (!(t.crossover_x_over_L > 0.0 && t.crossover_x_over_L < 1.0)) {
      return fail("targets.crossover_x_over_L: must be inside the mast, in (0, 1)");
    }
  }
  if (mast) {
    const MastModelData& m = *mast;
    if (!(m.length_m >= 1e-2 && m.length_m <= 1e4)) return fail("mast.length_m: must be in [0.01, 1e4] m");
    if (!(m.mass_per_length_kg_per_m >= 1e-3 && m.mass_per_length_kg_per_m <= 1e5)) {
      return fail("mast.mass_per_length_kg_per_m: must be in [1e-3, 1e5] kg/m");
    }
    if (!(m.tip_mass_kg >= 1e-2 && m.tip_mass_kg <= 1e7)) return fail("mast.tip_mass_kg: must be in [0.01, 1e7] kg");
    if (!(m.tip_offset_m >= 1e-2 && m.tip_offset_m <= 1e4)) return fail("mast.tip_offset_m: must be in [0.01, 1e4] m");
  }
  std::string inner;
  if (!options.IsValid(&inner)) return fail("starts." + inner);
  return true;
}

IdentifyJobResult RunIdentifyJob(const IdentifyJobInput& input) {
  std::string error;
  if (!input.IsValid(&error)) throw std::invalid_argument(error);
  IdentifyJobResult r;
  const MastDataParameters& d = input.data;
  r.idealization = IdealizeMast(d);
  r.cases = TipCases(d, r.idealization);

  const CantileverBeam bare{d.length_m, d.bending_stiffness_Nm2,
                            r.idealization.mass_per_length_mode2, {}};
  const CantileverBeam loaded{
      d.length_m, d.bending_stiffness_Nm2, r.idealization.mass_per_length_mode2,
      {r.idealization.tip_mass_kg, r.idealization.tip_inertia_kgm2}};
  r.crossover_bare_x_over_L = CrossoverPoint(bare, NaturalFrequencies(bare, 2)[1]);
  r.crossover_x_over_L = CrossoverPoint(loaded, NaturalFrequencies(loaded, 2)[1]);

  if (input.mast) {
    r.mast = *input.mast;
  } else {
    r.mast.length_m = d.length_m;
    r.mast.mass_per_length_kg_per_m = r.idealization.mass_per_length_mean;
    r.mast.tip_mass_kg = r.idealization.tip_mass_kg;
    r.mast.tip_offset_m = r.idealization.tip_offset_m;
  }
  if (input.targets) {
    r.targets = *input.targets;
  } else {
    const TipCase& full = r.cases.back();  // tip mass and inertia
    r.targets = {full.omega1_rad_s, full.omega2_rad_s, r.crossover_x_over_L};
  }
  MastIdentificationOptions options = input.options;
  if (!options.reference_mode1_shape) {
    const CantileverBeam mode1{d.length_m, d.bending_stiffness_Nm2,
                               r.idealization.mass_per_length_mode1, loaded.tip};
    const double w1 = NaturalFrequencies(mode1, 1)[0];
    const double tip = ModeShape(mode1, w1, d.length_m);
    options.reference_mode1_shape = [mode1, w1, tip, L = d.length_m](double x_over_L) {
      return ModeShape(mode1, w1, x_over_L * L) / tip;
    };
  }
  r.identification = IdentifyMast(r.mast, r.targets, options);
  return r;
}

}  // namespace antenna
