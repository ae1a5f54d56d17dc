#include "jobs/identify_job.h"

#include <stdexcept>
#include <string>

namespace antenna {

IdentifyJobResult RunIdentifyJob(const IdentifyJobInput& input) {
  std::string error;
  if (!input.data.IsValid(&error)) throw std::invalid_argument(error);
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
