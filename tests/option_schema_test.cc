// Options as a declarative schema (core/option_schema.h): each struct's
// IsValid, the problem-file reader, the summary's resolved options and the
// bounds table of design/inputs.md are one list, so a bound, its message
// and its documentation cannot drift apart. These tests hold the four to
// each other: every field's ends against the struct's own IsValid, the
// table against the file, the summary against the file's values.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "core/option_schema.h"
#include "design/formulation_registry.h"
#include "design/solve_gain_problem.h"
#include "jobs/design_job.h"
#include "design/slew_design.h"
#include "jobs/fe_modes_job.h"
#include "jobs/maneuver_job.h"
#include "jobs/montecarlo_job.h"
#include "jobs/response_job.h"
#include "jobs/robust_design.h"
#include "sim/integrator.h"
#include "sim/slew.h"

namespace antenna {
namespace {

const std::string kSource = ANTENNA_SOURCE_DIR;

TEST(OptionSchema, MessagesAreTheComparison) {
  EXPECT_EQ(RangeText(OpenClosed(0.0, 1e4), false, "s"), "(0, 1e4] s");
  EXPECT_EQ(RangeText(Closed(1e-15, 0.1), false, ""), "[1e-15, 0.1]");
  EXPECT_EQ(RangeText(Open(0.0, 1.0), false, ""), "(0, 1)");
  EXPECT_EQ(RangeText(Closed(2, 20001), true, ""), "between 2 and 20001");
  OptionRange threads = Closed(0, 64);
  threads.lower_meaning = "all cores";
  EXPECT_EQ(RangeText(threads, true, ""), "between 0 (all cores) and 64");
  EXPECT_EQ(RangeCell(threads, true, ""), "0 (all cores) .. 64");
  EXPECT_EQ(FormatBound(1000.0), "1000");
  EXPECT_EQ(FormatBound(1e5), "1e5");
  EXPECT_EQ(FormatBound(1e-5), "1e-5");
  EXPECT_EQ(FormatBound(2e4), "20000");
  EXPECT_EQ(FormatBound(0.001), "0.001");
  // An open end excludes itself; NaN and infinity are outside every range.
  EXPECT_FALSE(OpenClosed(0.0, 1.0).Contains(0.0));
  EXPECT_TRUE(OpenClosed(0.0, 1.0).Contains(1.0));
  EXPECT_FALSE(Closed(0.0, 1.0).Contains(std::nan("")));
  EXPECT_FALSE(Closed(0.0, 1.0).Contains(INFINITY));
}

// Every field of `schema`: the struct's own IsValid accepts each closed end
// and rejects the nearest value outside each end (the open end itself, the
// next double below or above a closed one, the next integer) with exactly
// the field's Requirement(), prefixed as the struct prefixes it.
template <class Options, class Valid>
void ExpectEndsHold(const OptionSchema<Options>& schema, const Options& defaults, Valid is_valid,
                    const std::string& prefix) {
  for (const OptionField<Options>& f : schema) {
    SCOPED_TRACE(f.key);
    const auto with = [&](double v) {
      Options o = defaults;
      if (f.integer) {
        o.*f.integer = static_cast<int>(v);
      } else if (f.optional) {
        o.*f.optional = v;
      } else {
        o.*f.number = v;
      }
      return o;
    };
    const OptionRange& r = f.range;
    std::vector<double> outside, inside;
    if (f.integer) {
      outside = {r.lower - 1, r.upper + 1};
      inside = {r.lower, r.upper};
    } else {
      outside.push_back(r.lower_open ? r.lower : std::nextafter(r.lower, -INFINITY));
      outside.push_back(r.upper_open ? r.upper : std::nextafter(r.upper, INFINITY));
      outside.push_back(std::nan(""));
      if (!r.lower_open) inside.push_back(r.lower);
      if (!r.upper_open) inside.push_back(r.upper);
    }
    for (double v : outside) {
      std::string error;
      EXPECT_FALSE(is_valid(with(v), &error)) << v;
      EXPECT_EQ(error, prefix + f.Requirement()) << v;
    }
    for (double v : inside) {
      std::string error;
      EXPECT_TRUE(is_valid(with(v), &error)) << v << ": " << error;
    }
  }
}

TEST(OptionSchema, EveryFieldsEndsHoldInItsStructsIsValid) {
  ExpectEndsHold(FormulationOptionSchema(), FormulationOptions{},
                 [](const FormulationOptions& o, std::string* e) { return o.IsValid(e); }, "");
  ExpectEndsHold(SolverOptionSchema(), SolverOptions{},
                 [](const SolverOptions& o, std::string* e) { return o.IsValid(e); }, "");
  ExpectEndsHold(KktOptionSchema(), KktOptions{}, [](const KktOptions& o, std::string* e) { return o.IsValid(e); },
                 "");
  // The job's own: through DesignJobInput::IsValid, with its section prefix.
  DesignJobInput job;
  job.method = "max_decay";
  job.formulation.objective = "max_decay";
  ExpectEndsHold(DesignStartsSchema(), job, [](const DesignJobInput& o, std::string* e) { return o.IsValid(e); },
                 "design.");
  ExpectEndsHold(
      DesignVerificationSchema(), job.verification,
      [job](const DesignVerificationInput& v, std::string* e) {
        DesignJobInput o = job;
        o.verification = v;
        return o.IsValid(e);
      },
      "verification.");
  ExpectEndsHold(IntegratorOptionSchema(), IntegratorOptions{},
                 [](const IntegratorOptions& o, std::string* e) { return o.IsValid(e); }, "");
  // The robust options need an uncertainty box for a refinement; without
  // one a refinement of 0 iterations and no check.
  RobustDesignOptions robust;
  robust.refinement_iterations = 0;
  robust.check_samples = 0;
  const auto robust_valid = [](const RobustDesignOptions& o, std::string* e) { return o.IsValid(e); };
  ExpectEndsHold(RobustOptionSchema(), robust, robust_valid, "robust.");
  OptionSchema<RobustDesignOptions> refinement = RobustRefinementSchema();
  refinement.erase(refinement.begin());  // iterations > 0 needs a box: its ends below
  ExpectEndsHold(refinement, robust, robust_valid, "robust.refinement.");
  robust.refinement_iterations = -1;
  std::string why;
  EXPECT_FALSE(robust.IsValid(&why));
  EXPECT_EQ(why, "robust.refinement.iterations: must be between 0 and 50");
  // The other kinds' schemas, each through its struct's IsValid.
  ExpectEndsHold(SlewDesignOptionSchema(), SlewDesignOptions{},
                 [](const SlewDesignOptions& o, std::string* e) { return o.IsValid(e); }, "design.");
  ExpectEndsHold(ManeuverOptionSchema(), ManeuverJobInput{},
                 [](const ManeuverJobInput& o, std::string* e) { return o.IsValid(e); }, "maneuver.");
  ExpectEndsHold(ResponseOptionSchema(), ResponseJobInput{},
                 [](const ResponseJobInput& o, std::string* e) { return o.IsValid(e); }, "response.");
  ExpectEndsHold(MemberSimulationSchema(), MemberSimulationOptions{},
                 [](const MemberSimulationOptions& o, std::string* e) { return o.IsValid(e); },
                 "montecarlo.simulation.");
  MonteCarloJobInput mc;
  mc.uncertainty.parameters.push_back(UncertainParameter{});
  mc.uncertainty.parameters.back().key = "mast.base_stiffness_Nm_per_rad";
  mc.uncertainty.parameters.back().a = 0.9;
  mc.uncertainty.parameters.back().b = 1.1;
  mc.simulation = MemberSimulationOptions{};  // the peak requirement needs it
  {
    std::string e;
    ASSERT_TRUE(mc.IsValid(&e)) << e;
  }
  ExpectEndsHold(MonteCarloSchema(), mc, [](const MonteCarloJobInput& o, std::string* e) { return o.IsValid(e); },
                 "montecarlo.");
  MonteCarloRequirement require;
  require.stable_fraction = 0.5;
  require.min_decay_rate_per_s = 0.01;
  require.max_peak_torque_Nm = 30.0;
  ExpectEndsHold(
      MonteCarloRequirementSchema(), require,
      [mc](const MonteCarloRequirement& r, std::string* e) {
        MonteCarloJobInput o = mc;
        o.require = r;
        return o.IsValid(e);
      },
      "montecarlo.require.");
  ExpectEndsHold(SlewOptionSchema(), SlewOptions{}, [](const SlewOptions& o, std::string* e) { return o.IsValid(e); },
                 "slew.");
  const auto fe_valid = [](const FeModesJobInput& o, std::string* e) { return o.IsValid(e); };
  FeModesJobInput fe;
  fe.elements = 2000;  // modes + convergence_modes below the 2n + 2 coordinates at every end
  fe.convergence_modes = 1;
  fe.modes = 4;
  ExpectEndsHold(FeModesSchema(), fe, fe_valid, "fe_modes.");
  // One element cannot hold 4 modes (the coupled check says so): the mesh's
  // ends from outside only.
  for (int elements : {0, 2001}) {
    FeModesJobInput o;
    o.elements = elements;
    std::string e;
    EXPECT_FALSE(o.IsValid(&e));
    EXPECT_EQ(e, "fe_modes.mesh." + FeMeshSchema()[0].Requirement());
  }
  // The response's bounds hold with a response (and a controller to run).
  FeModesJobInput with_response;
  with_response.response.enabled = true;
  with_response.controllers.push_back(FeController{});
  with_response.controllers.back().name = "c";
  ExpectEndsHold(
      FeResponseSchema(), with_response.response,
      [with_response](const FeModesJobInput::Response& resp, std::string* e) {
        FeModesJobInput o = with_response;
        o.response = resp;
        return o.IsValid(e);
      },
      "fe_modes.response.");
  // The solver's kkt keys, from the job: design.kkt.<key>.
  DesignJobInput bad = job;
  bad.solver.kkt.stationarity_tolerance = 1.0;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_EQ(error, "design.kkt.stationarity_tolerance: must be in (0, 1)");
}

TEST(OptionSchema, EveryFormulationKeyIsReadBySomeMethod) {
  // A schema key that no objective or block declares would be read and
  // silently ignored: RejectKeysOfOtherMethods knows only declared keys.
  for (const OptionField<FormulationOptions>& f : FormulationOptionSchema()) {
    bool declared = false;
    for (const std::string& method : ObjectiveNames()) {
      for (const std::string& key : FormulationKeys(ObjectiveNamed(method), ConstraintBlockNames())) {
        declared = declared || key == f.key;
      }
    }
    EXPECT_TRUE(declared) << f.key;
  }
}

TEST(OptionSchema, TheBoundsTableOfInputsMdIsTheSchemas) {
  std::ifstream in(kSource + "/design/inputs.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string expected = OptionTable(FormulationOptionSchema(), FormulationOptions{}, "design.") +
                               OptionTable(SolverOptionSchema(), SolverOptions{}, "design.") +
                               OptionTable(KktOptionSchema(), KktOptions{}, "design.kkt.") +
                               OptionTable(DesignStartsSchema(), DesignJobInput{}, "design.") +
                               OptionTable(DesignVerificationSchema(), DesignVerificationInput{}, "verification.") +
                               OptionTable(IntegratorOptionSchema(), IntegratorOptions{}, "integrator.") +
                               OptionTable(RobustOptionSchema(), RobustDesignOptions{}, "robust.") +
                               OptionTable(RobustRefinementSchema(), RobustDesignOptions{}, "robust.refinement.") +
                               OptionTable(ManeuverOptionSchema(), ManeuverJobInput{}, "maneuver.") +
                               OptionTable(ResponseOptionSchema(), ResponseJobInput{}, "response.") +
                               OptionTable(MonteCarloSchema(), MonteCarloJobInput{}, "montecarlo.") +
                               OptionTable(MemberSimulationSchema(), MemberSimulationOptions{}, "montecarlo.simulation.") +
                               OptionTable(MonteCarloRequirementSchema(), MonteCarloRequirement{}, "montecarlo.require.") +
                               OptionTable(SlewDesignOptionSchema(), SlewDesignOptions{}, "design.", " (slew_design)") +
                               OptionTable(SlewOptionSchema(), SlewOptions{}, "slew.") +
                               OptionTable(FeMeshSchema(), FeModesJobInput{}, "fe_modes.mesh.") +
                               OptionTable(FeModesSchema(), FeModesJobInput{}, "fe_modes.") +
                               OptionTable(FeResponseSchema(), FeModesJobInput::Response{}, "fe_modes.response.");
  EXPECT_NE(text.str().find(expected), std::string::npos)
      << "design/inputs.md, section \"The design job's keys\", must hold these rows:\n"
      << expected;
}

class OptionSchemaCli : public testing::CliTest {
 protected:
  OptionSchemaCli() : CliTest("antenna-option-schema-") {}
};

TEST_F(OptionSchemaCli, TheSummaryHoldsTheResolvedOptionsAsRead) {
  // A given value, a default and a kkt key: the summary's resolved_options
  // are the values the job ran with, only the method's own keys.
  const auto out = dir_ / "out";
  ASSERT_EQ(Antenna("run " + kSource + "/problems/consistent/max-decay-collocated-30Nm.yaml --no-plots --quiet " +
                    "--set design.samples=1201 --set design.kkt.stationarity_tolerance=2e-4 --set design.starts=2 " +
                    "--out " + out.string()),
            0)
      << Err();
  const nlohmann::json s = Summary(out);
  ASSERT_TRUE(s.contains("resolved_options")) << s.dump();
  const nlohmann::json& d = s["resolved_options"]["design"];
  EXPECT_EQ(d["samples"], 1201);
  EXPECT_EQ(d["starts"], 2);
  EXPECT_EQ(d["kkt"]["stationarity_tolerance"], 2e-4);
  EXPECT_EQ(d["kkt"]["active_tolerance"], KktOptions{}.active_tolerance);
  EXPECT_EQ(d["solver"], "LD_SLSQP");
  EXPECT_EQ(d["max_torque_Nm"], 30.0);
  EXPECT_FALSE(d.contains("min_damping_ratio")) << "max_decay does not read it";
  EXPECT_EQ(s["resolved_options"]["verification"]["horizon_s"], 120.0);
  EXPECT_EQ(s["resolved_options"]["integrator"]["rtol"], IntegratorOptions{}.relative_tolerance);
  EXPECT_EQ(s["resolved_options"]["integrator"]["method"], "dop853");
  EXPECT_FALSE(s["resolved_options"].contains("robust"));
  // A bad kkt value: the line error of its key, nothing written.
  const auto bad = dir_ / "bad";
  EXPECT_EQ(Antenna("run " + kSource + "/problems/consistent/max-decay-collocated-30Nm.yaml --no-plots --quiet " +
                    "--set design.kkt.stationarity_tolerance=1 --out " + bad.string()),
            2);
  EXPECT_NE(Err().find("--set design.kkt.stationarity_tolerance=1: design.kkt.stationarity_tolerance: must be in (0, 1)"),
            std::string::npos)
      << Err();
  EXPECT_FALSE(std::filesystem::exists(bad));
}

}  // namespace
}  // namespace antenna
