#include "kinds/montecarlo_kind.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

#include "io/json_format.h"
#include "kinds/option_reading.h"
#include "kinds/problem.h"
#include "kinds/problem_reading.h"
#include "kinds/kind_support.h"

namespace antenna {
namespace {

using nlohmann::json;

json OutcomeJson(const MemberOutcome& m) {
  json j;
  j["evaluated"] = m.evaluated;
  if (m.evaluated) {
    j["stable"] = m.stable;
    j["slowest_decay_rate_per_s"] = m.slowest_decay_rate_per_s;
    j["least_damping_ratio"] = m.least_damping_ratio;
  }
  return j;
}

json PercentilesJson(const Percentiles& p) {
  return {{"min", p.min}, {"p1", p.p1}, {"p5", p.p5}, {"p50", p.p50}, {"p95", p.p95}, {"p99", p.p99}, {"max", p.max}};
}

// One row per member: its index, its parameter values, its closed loop
// (empty cells for a member that could not be evaluated).
std::string MembersCsv(const MonteCarloJobResult& r, const UncertaintySpec& spec, const MemberSampler& sampler) {
  std::ostringstream os;
  os << "member";
  for (const UncertainParameter& p : spec.parameters) os << "," << p.key;
  os << ",stable,slowest_decay_rate_per_s,least_damping_ratio";
  const bool simulated = r.simulation;
  if (simulated) os << ",peak_torque_Nm,saturated,settling_time_s";
  os << "\n";
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(r.members.size()); ++k) {
    os << r.first_member + k;
    for (double v : sampler.Values(r.first_member + k)) os << "," << CsvExact(v);
    const MemberOutcome& m = r.members[static_cast<size_t>(k)];
    if (m.evaluated) {
      os << "," << (m.stable ? 1 : 0) << "," << CsvExact(m.slowest_decay_rate_per_s) << ","
         << CsvExact(m.least_damping_ratio);
    } else {
      os << ",,,";
    }
    if (simulated) {
      if (m.simulated) {
        os << "," << CsvExact(m.peak_torque_Nm) << "," << (m.saturated ? 1 : 0) << ","
           << (std::isnan(m.settling_time_s) ? std::string() : CsvExact(m.settling_time_s));
      } else {
        os << ",,,";
      }
    }
    os << "\n";
  }
  return os.str();
}

// Histograms of the slowest decay rate and the least damping ratio over the
// evaluated members, 50 bins each between their min and max.
std::string HistogramCsv(const MonteCarloJobResult& r) {
  constexpr int kBins = 50;
  const auto histogram = [&](auto value, double lo, double hi) {
    std::vector<std::int64_t> count(kBins, 0);
    const double width = hi > lo ? (hi - lo) / kBins : 1.0;
    for (const MemberOutcome& m : r.members) {
      if (!m.evaluated) continue;
      const int b = std::clamp(static_cast<int>((value(m) - lo) / width), 0, kBins - 1);
      ++count[b];
    }
    return std::pair{count, width};
  };
  const auto [decay, decay_width] =
      histogram([](const MemberOutcome& m) { return m.slowest_decay_rate_per_s; }, r.decay.min, r.decay.max);
  const auto [damping, damping_width] =
      histogram([](const MemberOutcome& m) { return m.least_damping_ratio; }, r.damping.min, r.damping.max);
  std::ostringstream os;
  os << "bin,slowest_decay_rate_per_s,members_by_decay,least_damping_ratio,members_by_damping\n";
  for (int b = 0; b < kBins; ++b) {
    os << b << "," << CsvNumber(r.decay.min + (b + 0.5) * decay_width) << "," << decay[b] << ","
       << CsvNumber(r.damping.min + (b + 0.5) * damping_width) << "," << damping[b] << "\n";
  }
  return os.str();
}

}  // namespace

UncertaintySpec ReadUncertainty(YamlMap& top) {
  UncertaintySpec spec;
  YamlMap u = top.Map("uncertainty");
  std::vector<std::string> samplings;
  for (const auto& entry : kSamplingKindNames.entries) samplings.emplace_back(entry.second);
  spec.sampling = *kSamplingKindNames.Parse(
      u.Choice("sampling", samplings, kSamplingKindNames.Name(spec.sampling)));
  spec.samples = u.Integer("samples", static_cast<int>(spec.samples));
  spec.grid_points = u.Integer("grid_points", spec.grid_points);
  spec.seed = u.Seed("seed", static_cast<std::uint32_t>(spec.seed));
  if (spec.sampling == SamplingKind::kCorners || spec.sampling == SamplingKind::kGrid) {
    u.Reject("samples", std::string("the number of members follows from the parameters with ") +
                            kSamplingKindNames.Name(spec.sampling) + " sampling");
  }
  if (spec.sampling != SamplingKind::kGrid) u.Reject("grid_points", "belongs to grid sampling");
  YamlMap params = u.Map("parameters");
  // The sections of `model:`; parameters come in the order of the model's
  // fields (ModelParameterFields), whatever the order in the file.
  for (const char* section : {"mast", "antenna", "gimbal"}) {
    std::optional<YamlMap> sec = params.OptionalMap(section);
    if (!sec) continue;
    for (const ModelParameterField& field : ModelParameterFields()) {
      const std::string key = field.key;
      if (key.rfind(std::string(section) + ".", 0) != 0) continue;
      const std::string name = key.substr(std::string(section).size() + 1);
      std::optional<YamlMap> dist = sec->OptionalMap(name);
      if (!dist) continue;
      UncertainParameter p;
      p.key = key;
      int given = 0;
      for (const auto& [kind, kind_name] : kDistributionKindNames.entries) {
        const std::string k(kind_name);
        if (!dist->Has(k)) continue;
        ++given;
        const bool uniform = kind == DistributionKind::kUniformFactor || kind == DistributionKind::kUniform;
        const std::vector<double> v = dist->Numbers(k, 2, uniform ? "[lo, hi]" : "[mean, std]");
        p.kind = kind;
        p.a = v[0];
        p.b = v[1];
      }
      if (given != 1) {
        dist->Fail("", "give exactly one of " + kDistributionKindNames.List());
      }
      dist->RejectUnknownKeys();
      spec.parameters.push_back(p);
    }
    sec->RejectUnknownKeys();
  }
  params.RejectUnknownKeys();
  u.RejectUnknownKeys();
  return spec;
}

MonteCarloKind::Input MonteCarloKind::Read(YamlMap& top) {
  Input in;
  YamlMap m = top.Map("montecarlo");
  in.pitch_angle_rad = ReadAngleDeg(m, "pitch_angle_deg", 90.0);
  YamlMap g = m.Map("gains");  // required: the controller under test
  std::vector<std::string> units;
  for (const auto& entry : kGainUnitNames.entries) units.emplace_back(entry.second);
  in.gain_units = *kGainUnitNames.Parse(g.Choice("units", units));
  in.gains = ReadGains(g, "values");
  g.RejectUnknownKeys();
  ReadOptions(m, MonteCarloSchema(), &in);
  if (std::optional<YamlMap> req = m.OptionalMap("require")) {
    ReadOptions(*req, MonteCarloRequirementSchema(), &in.require);
    req->RejectUnknownKeys();
    if (!in.require.any()) {
      m.Fail("require", "an empty requirement; give stable_fraction, min_decay_rate_per_s or max_peak_torque_Nm");
    }
  }
  if (std::optional<YamlMap> sim = m.OptionalMap("simulation")) {
    MemberSimulationOptions o;
    o.integrator = ReadIntegrator(top);
    ReadOptions(*sim, MemberSimulationSchema(), &o);
    sim->RejectUnknownKeys();
    in.simulation = o;
  }
  m.RejectUnknownKeys();
  in.uncertainty = ReadUncertainty(top);
  Validate(in, top);
  return in;
}

namespace {

// Member outcomes as doubles for the gather: evaluated, stable, decay,
// damping (NaN where not evaluated), simulated, peak torque, saturated,
// settling time (NaN: none).
constexpr int kPacked = 8;

}  // namespace

JobOutcome MonteCarloKind::Run(const Problem& problem, const Input& input, const RunControl& control) {
  const AntennaModel nominal = MakeModel(problem, input.pitch_angle_rad);
  std::string error;
  Vector8d si;
  if (!GainsInSi(nominal, input.gains, input.gain_units, &si, &error)) {
    throw JobInputError("montecarlo.gains.values", error);
  }
  if (!input.uncertainty.IsValidFor(problem.system, &error)) {
    const size_t colon = error.find(": ");
    throw JobInputError("uncertainty." + error.substr(0, colon),
                        colon == std::string::npos ? error : error.substr(colon + 2));
  }
  // The slice of this process: the shard's, then this rank's part of it.
  const JobDistribution& d = control.distribution();
  const int ranks = d.ranks ? d.ranks->size() : 1, rank = d.ranks ? d.ranks->rank() : 0;
  std::int64_t shard_first, shard_end, rank_first, rank_end;
  ShardSlice(input.uncertainty.Members(), d.shard_index, d.shard_count, &shard_first, &shard_end);
  ShardSlice(shard_end - shard_first, rank, ranks, &rank_first, &rank_end);
  Input in = input;
  in.control = &control;
  // All cores by default: shared by the ranks on this machine.
  if (in.threads == 0 && d.ranks) {
    in.threads = std::max(1, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) / d.ranks->local_size());
  }
  in.first_member = shard_first + rank_first;
  in.end_member = shard_first + rank_end;
  MonteCarloJobResult r = RunMonteCarloJob(problem.system, problem.variant, in);
  if (ranks > 1) {
    // Every rank sends [time_up, wall time, its members]; rank 0 puts the
    // shard together in member order and summarizes it.
    std::vector<double> mine{r.termination == MonteCarloTermination::kTimeLimit ? 1.0 : 0.0, r.wall_time_s,
                             r.simulation_s_per_member * static_cast<double>(r.members.size())};
    for (const MemberOutcome& m : r.members) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      mine.insert(mine.end(), {m.evaluated ? 1.0 : 0.0, m.stable ? 1.0 : 0.0,
                               m.evaluated ? m.slowest_decay_rate_per_s : nan, m.evaluated ? m.least_damping_ratio : nan,
                               m.simulated ? 1.0 : 0.0, m.peak_torque_Nm, m.saturated ? 1.0 : 0.0, m.settling_time_s});
    }
    const std::vector<double> all = d.ranks->GatherAtRoot(mine);
    if (rank != 0) {
      JobOutcome out;
      out.write = false;
      return out;
    }
    r.first_member = shard_first;
    r.members.clear();
    bool time_up = false;
    double simulation_s = 0.0;
    size_t at = 0;
    for (int q = 0; q < ranks; ++q) {
      std::int64_t a, b;
      ShardSlice(shard_end - shard_first, q, ranks, &a, &b);
      time_up = time_up || all.at(at) != 0.0;
      r.wall_time_s = std::max(r.wall_time_s, all.at(at + 1));
      simulation_s += all.at(at + 2);
      at += 3;
      for (std::int64_t k = a; k < b; ++k, at += kPacked) {
        MemberOutcome m;
        m.evaluated = all.at(at) != 0.0;
        m.stable = all.at(at + 1) != 0.0;
        m.slowest_decay_rate_per_s = all.at(at + 2);
        m.least_damping_ratio = all.at(at + 3);
        m.simulated = all.at(at + 4) != 0.0;
        m.peak_torque_Nm = all.at(at + 5);
        m.saturated = all.at(at + 6) != 0.0;
        m.settling_time_s = all.at(at + 7);
        r.members.push_back(m);
      }
    }
    if (time_up) {
      r.termination = MonteCarloTermination::kTimeLimit;
      r.message = "the time limit passed before every member was evaluated";
    } else {
      SummarizeMembers(&r, input.simulation.has_value());
      if (!r.members.empty()) r.simulation_s_per_member = simulation_s / static_cast<double>(r.members.size());
    }
  }
  MonteCarloExecution execution;
  execution.ranks = ranks;
  execution.shard_index = d.shard_index;
  execution.shard_count = d.shard_count;
  execution.first_member = shard_first;
  execution.end_member = shard_end;
  return MonteCarloOutcome(problem, input, r, execution);
}

JobOutcome MonteCarloOutcome(const Problem& problem, const MonteCarloJobInput& input, const MonteCarloJobResult& r,
                             const MonteCarloExecution& execution) {
  JobOutcome out;
  json& j = out.summary;
  j["resolved_options"]["montecarlo"] = OptionsJson(MonteCarloSchema(), input);
  j["resolved_options"]["montecarlo"]["require"] = OptionsJson(MonteCarloRequirementSchema(), input.require);
  if (input.simulation) {
    j["resolved_options"]["montecarlo"]["simulation"] = OptionsJson(MemberSimulationSchema(), *input.simulation);
    j["resolved_options"]["integrator"] = OptionsJson(IntegratorOptionSchema(), input.simulation->integrator);
  }
  j["variant"] = ToString(r.variant);
  j["pitch_angle_rad"] = input.pitch_angle_rad;
  j["gains"]["units_given"] = kGainUnitNames.Name(input.gain_units);
  j["gains"]["report_units"] = VectorJson(r.gains_report);
  j["gains"]["si"] = VectorJson(r.gains_si);
  j["controller"] = StateFeedbackJson(r.gains_si);
  json params = json::array();
  for (const UncertainParameter& p : input.uncertainty.parameters) {
    const ModelParameterField* f = FindModelParameter(p.key);
    params.push_back({{"key", p.key},
                      {"unit", f->unit},
                      {"nominal", f->get(problem.system)},
                      {"distribution", kDistributionKindNames.Name(p.kind)},
                      {"values", {p.a, p.b}}});
  }
  j["uncertainty"] = {{"sampling", kSamplingKindNames.Name(input.uncertainty.sampling)},
                      {"members", input.uncertainty.Members()},
                      {"seed", input.uncertainty.seed},
                      {"parameters", params}};
  j["nominal"] = OutcomeJson(r.nominal);
  j["execution"] = {{"threads", r.threads}, {"ranks", execution.ranks}};
  if (execution.merged_shards > 0) j["execution"]["merged_shards"] = execution.merged_shards;
  j["job_id"] = JobId(problem);
  if (execution.shard_count > 1) {
    j["shard"] = {{"index", execution.shard_index},
                  {"count", execution.shard_count},
                  {"first_member", execution.first_member},
                  {"end_member", execution.end_member}};
    // What antenna merge needs to rebuild the job: the problem as given.
    out.tables.emplace_back("problem.yaml", problem.text);
  }
  j["job_wall_time_s"] = r.wall_time_s;
  j["message"] = r.message;
  out.termination = kMonteCarloTerminationNames.Name(r.termination);
  if (r.termination == MonteCarloTermination::kTimeLimit) {
    out.success = false;
    out.failure = "the Monte Carlo ended with time_limit: " + r.message;
    return out;
  }
  j["members"] = static_cast<std::int64_t>(r.members.size());
  j["evaluated"] = r.evaluated;
  j["stable"] = r.stable;
  j["stable_fraction"] = r.stable_fraction;
  j["stable_fraction_ci95"] = {r.stable_fraction_lo, r.stable_fraction_hi};
  if (r.evaluated > 0) {
    j["slowest_decay_rate_per_s"] = PercentilesJson(r.decay);
    j["least_damping_ratio"] = PercentilesJson(r.damping);
    if (input.simulation) {
      json sim = {{"horizon_s", input.simulation->horizon_s},
                  {"saturation_Nm", input.simulation->saturation_Nm},
                  {"simulated", r.simulated},
                  {"saturated", r.saturated},
                  {"not_settled", r.not_settled},
                  {"seconds_per_member_one_thread", r.simulation_s_per_member}};
      if (r.simulated > 0) sim["peak_torque_Nm"] = PercentilesJson(r.peak_torque);
      if (r.simulated > r.not_settled) sim["settling_time_s"] = PercentilesJson(r.settling_time);
      j["simulation"] = sim;
    }
    const MemberSampler sampler(input.uncertainty, problem.system);
    json worst = OutcomeJson(r.members[static_cast<size_t>(r.worst_member - r.first_member)]);
    worst["member"] = r.worst_member;
    const std::vector<double> v = sampler.Values(r.worst_member);
    for (size_t i = 0; i < v.size(); ++i) worst["parameters"][input.uncertainty.parameters[i].key] = v[i];
    j["worst_member"] = worst;
    out.tables.emplace_back("members.csv", MembersCsv(r, input.uncertainty, sampler));
    out.tables.emplace_back("histogram.csv", HistogramCsv(r));
    out.plot_csv = "histogram.csv";
    out.plots = {
        {"decay_histogram", "members by slowest decay rate -max Re lambda", "members",
         {{3, 1.0, "members", false, true}}, 2, "slowest decay rate [1/s]"},
        {"damping_histogram", "members by least damping ratio", "members",
         {{5, 1.0, "members", false, true}}, 4, "least damping ratio"},
    };
  }
  j["stability_floor_per_s"] = input.stability_floor_per_s;
  if (r.termination != MonteCarloTermination::kCompleted) {
    out.success = false;
    out.failure = "the Monte Carlo ended with " + out.termination + ": " + r.message;
    return out;
  }
  // The requirement, on a whole run (a shard is judged once merged).
  if (input.require.any() && execution.shard_count <= 1) {
    std::vector<std::string> missed;
    json req;
    char line[200];
    if (input.require.stable_fraction) {
      const bool met = r.evaluated == static_cast<std::int64_t>(r.members.size()) &&
                       r.stable_fraction >= *input.require.stable_fraction;
      req["stable_fraction"] = {{"required", *input.require.stable_fraction}, {"achieved", r.stable_fraction}, {"met", met}};
      std::snprintf(line, sizeof line, "stable fraction %.6g < %.6g (%lld of %lld members stable)", r.stable_fraction,
                    *input.require.stable_fraction, static_cast<long long>(r.stable),
                    static_cast<long long>(r.members.size()));
      if (!met) missed.emplace_back(line);
    }
    if (input.require.min_decay_rate_per_s) {
      const double worst = r.evaluated > 0 ? r.decay.min : -std::numeric_limits<double>::infinity();
      const bool met = r.evaluated > 0 && worst >= *input.require.min_decay_rate_per_s;
      req["min_decay_rate_per_s"] = {{"required", *input.require.min_decay_rate_per_s}, {"met", met}};
      if (r.evaluated > 0) req["min_decay_rate_per_s"]["achieved"] = worst;
      std::snprintf(line, sizeof line, "slowest decay %.6g 1/s < %.6g 1/s (member %lld)", worst,
                    *input.require.min_decay_rate_per_s, static_cast<long long>(r.worst_member));
      if (!met) missed.emplace_back(line);
    }
    if (input.require.max_peak_torque_Nm) {
      const bool all = r.simulated == static_cast<std::int64_t>(r.members.size());
      const double peak = r.simulated > 0 ? r.peak_torque.max : std::numeric_limits<double>::infinity();
      const bool met = all && peak <= *input.require.max_peak_torque_Nm;
      req["max_peak_torque_Nm"] = {{"required", *input.require.max_peak_torque_Nm}, {"met", met}};
      if (r.simulated > 0) req["max_peak_torque_Nm"]["achieved"] = peak;
      std::snprintf(line, sizeof line, "peak torque %.6g Nm > %.6g Nm (%lld of %lld members simulated)", peak,
                    *input.require.max_peak_torque_Nm, static_cast<long long>(r.simulated),
                    static_cast<long long>(r.members.size()));
      if (!met) missed.emplace_back(line);
    }
    req["met"] = missed.empty();
    j["require"] = req;
    if (!missed.empty()) {
      out.success = false;
      out.termination = kMonteCarloTerminationNames.Name(MonteCarloTermination::kRequirementNotMet);
      out.failure = "the requirement is not met: " + missed.front() +
                    (missed.size() > 1 ? " (and " + std::to_string(missed.size() - 1) + " more)" : "");
    }
  }
  return out;
}

}  // namespace antenna
