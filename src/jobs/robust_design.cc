#include "jobs/robust_design.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <stdexcept>
#include <thread>

#include "core/parallel_for.h"
#include "design/multi_start.h"
#include "design/nlp_solver.h"
#include "jobs/design_job.h"
#include "linear/linearization.h"

namespace antenna {

bool RobustDesignOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (static_cast<int>(models.size()) > kMaxModels) return fail("models: at most 64 models");
  for (size_t i = 0; i < models.size(); ++i) {
    const ModelSetEntry& m = models[i];
    const std::string key = "models[" + std::to_string(i) + "].";
    if (!(m.weight > 0.0 && m.weight <= 1e3)) return fail(key + "weight: must be in (0, 1000]");
    for (const auto& [name, value] : m.values) {
      if (!FindModelParameter(name)) return fail(key + "model." + name + ": not a model parameter");
      if (!std::isfinite(value)) return fail(key + "model." + name + ": must be finite");
    }
  }
  if (!(nominal_weight > 0.0 && nominal_weight <= 1e3)) return fail("robust.nominal_weight: must be in (0, 1000]");
  if (!(min_decay_rate_per_s >= 0.0 && min_decay_rate_per_s <= 10.0)) {
    return fail("robust.min_decay_rate_per_s: must be in [0, 10] 1/s");
  }
  if (objective == RobustObjective::kNominal) {
    if (!include_nominal) return fail("robust.objective: nominal needs the nominal model in the set (include_nominal: true)");
    for (size_t i = 0; i < models.size(); ++i) {
      if (models[i].weight != 1.0) {
        return fail("models[" + std::to_string(i) + "].weight: with objective nominal every other model is a constraint");
      }
    }
  }
  std::string why;
  if (uncertainty && !uncertainty->IsValid(&why)) return fail("uncertainty." + why);
  const std::int64_t set = (include_nominal ? 1 : 0) + static_cast<std::int64_t>(models.size()) +
                           (uncertainty ? uncertainty->Members() : 0);
  if (set < 1) return fail("robust.include_nominal: the model set is empty (no models, no uncertainty, include_nominal false)");
  if (set + static_cast<std::int64_t>(refinement_iterations) * members_per_iteration > kMaxDesignMembers) {
    return fail("uncertainty: the design set (" + std::to_string(set) + " members plus up to " +
                std::to_string(refinement_iterations * members_per_iteration) +
                " from the refinement) exceeds 256 members; use corners or fewer samples or refinements");
  }
  if (refinement_iterations < 0 || refinement_iterations > kMaxRefinementIterations) {
    return fail("robust.refinement.iterations: must be between 0 and 50");
  }
  if (search_samples < 1 || search_samples > kMaxSearchSamples) {
    return fail("robust.refinement.search_samples: must be between 1 and 100000");
  }
  if (local_evaluations < 0 || local_evaluations > kMaxLocalEvaluations) {
    return fail("robust.refinement.local_evaluations: must be between 0 and 10000");
  }
  if (!(refinement_tolerance > 0.0 && refinement_tolerance <= 1.0)) {
    return fail("robust.refinement.tolerance: must be in (0, 1]");
  }
  if (refinement_starts < 1 || refinement_starts > 256) return fail("robust.refinement.starts: must be between 1 and 256");
  if (members_per_iteration < 1 || members_per_iteration > 16) {
    return fail("robust.refinement.members_per_iteration: must be between 1 and 16");
  }
  if (check_samples < 0 || check_samples > UncertaintySpec::kMaxMembers) {
    return fail("robust.check.samples: must be between 0 and 1000000");
  }
  if (!uncertainty) {
    if (refinement_iterations > 0) {
      return fail("robust.refinement.iterations: the worst-case search needs an uncertainty: box (set 0 without one)");
    }
    if (check_samples > 0) return fail("robust.check.samples: the dense check needs an uncertainty: box (set 0 without one)");
  }
  return true;
}

namespace {

// A member ready to be evaluated: its plant (nominal m L^3) and its state.
struct PreparedMember {
  bool ok = false;
  std::string message;
  DesignPlant plant;
  State z0{};
};

PreparedMember Prepare(const SystemParameters& p, ModelVariant variant, double normalization, const State& nominal_z0,
                       const DesignJobInput& in) {
  PreparedMember m;
  std::string why;
  if (!p.IsValid(&why)) {
    m.message = "invalid model: " + why;
    return m;
  }
  try {
    const AntennaModel model(p, variant);
    m.plant = DesignPlant{Linearize(model, in.pitch_angle_rad), normalization};
    if (in.robust->member_state == MemberStateSource::kOwnManeuver) {
      const std::optional<State> z0 = DesignPostManeuverState(model, in, &why);
      if (!z0) {
        m.message = why;
        return m;
      }
      m.z0 = *z0;
    } else {
      m.z0 = nominal_z0;
    }
  } catch (const std::exception& e) {
    m.message = e.what();
    return m;
  }
  m.ok = true;
  return m;
}

FormulationOptions WithState(FormulationOptions f, const State& z0) {
  for (int i = 0; i < 8; ++i) f.initial_deviation(i) = z0[i];
  return f;
}

constexpr double kUnbounded = 1e3;  // the shortfall of an unstable or unevaluated member

// The member's closed loop at g and its shortfall against the design's
// worst case J (MemberEvaluation::shortfall).
MemberEvaluation Evaluate(const PreparedMember& pm, const Vector8d& g, const FormulationOptions& f, double J,
                          double weight, double floor) {
  MemberEvaluation e;
  e.initial_deviation = pm.z0;
  if (!pm.ok) {
    e.message = pm.message;
    e.shortfall = kUnbounded;
    return e;
  }
  try {
    e.closed_loop = AnalyzeClosedLoop(pm.plant, g);
  } catch (const std::exception& ex) {
    e.message = ex.what();
    e.shortfall = kUnbounded;
    return e;
  }
  e.evaluated = true;
  e.least_damping_ratio = 1.0;
  for (double b : e.closed_loop.damping_ratios) e.least_damping_ratio = std::min(e.least_damping_ratio, b);
  e.peak_torque_Nm = FinePeakTorque(pm.plant, g, WithState(f, pm.z0));
  const double decay = e.closed_loop.slowest_decay_rate_per_s;
  double s = -std::numeric_limits<double>::infinity();
  if (weight == 0.0) {  // a constraint member: its decay floor and u_max
    s = (floor - decay) / 1e-3;
    s = std::max(s, std::isfinite(e.peak_torque_Nm) ? (e.peak_torque_Nm - f.max_torque_Nm) / f.max_torque_Nm
                                                     : kUnbounded);
    e.shortfall = std::min(s, kUnbounded);
    return e;
  }
  if (f.kind == FormulationKind::kMaxDecay) {
    s = std::max(s, (J - decay / weight) / std::max(std::abs(J), 1e-3));
  } else {
    s = std::max(s, (f.min_decay_rate_per_s - decay) / std::max(f.min_decay_rate_per_s, 1e-3));
    s = std::max(s, (f.min_damping_ratio - e.least_damping_ratio) / f.min_damping_ratio);
  }
  if (!std::isfinite(e.peak_torque_Nm)) {
    s = kUnbounded;
  } else if (f.kind == FormulationKind::kMinPeakTorque) {
    s = std::max(s, (weight * e.peak_torque_Nm - J) / std::max(J, 1e-9));
  } else {
    s = std::max(s, (e.peak_torque_Nm - f.max_torque_Nm) / f.max_torque_Nm);
  }
  e.shortfall = std::min(s, kUnbounded);
  return e;
}

// The members of one phase (`what`) on the pool, its progress counted in
// members; each k writes only its own slot. At the time limit no new member
// starts (the caller checks the limit after the phase).
void ForEachMember(std::int64_t n, int threads, const RunControl* control, const char* what,
                   const std::function<void(std::int64_t)>& body) {
  RunControl::Progress progress(control, what, static_cast<double>(n), "members");
  ParallelForOptions options;
  options.threads = threads;
  options.control = control;
  options.progress = &progress;
  ParallelFor(n, options, body);
}

// Latin-hypercube points in the unit cube: n points, p axes, from (seed,
// stream); point k's coordinates depend only on (seed, stream, k) and the
// strata permutations.
std::vector<std::vector<double>> UnitLatinHypercube(std::int64_t n, int p, std::uint64_t seed, std::uint64_t stream) {
  std::vector<std::vector<double>> u(static_cast<size_t>(n), std::vector<double>(p));
  for (int axis = 0; axis < p; ++axis) {
    std::vector<std::int64_t> perm(static_cast<size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) perm[i] = i;
    std::uint64_t counter = 0;
    for (std::int64_t i = n - 1; i > 0; --i) {
      const std::uint64_t range = static_cast<std::uint64_t>(i) + 1;
      const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % range);
      std::uint64_t h;
      do h = MemberSeed(seed, stream * 64 + axis, counter++);
      while (h >= limit);
      std::swap(perm[i], perm[h % range]);
    }
    for (std::int64_t k = 0; k < n; ++k) {
      const std::uint64_t h = MemberSeed(seed, stream * 64 + 32 + axis, static_cast<std::uint64_t>(k));
      const double within = (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
      u[k][axis] = (static_cast<double>(perm[k]) + within) / static_cast<double>(n);
    }
  }
  return u;
}

struct SetDesign {
  DesignStartsResult starts;
  bool has_gains = false;
  Vector8d gains = Vector8d::Zero();
  double objective = 0.0, violation = 0.0;
  DesignTermination termination = DesignTermination::kSolverFailed;
};

// The sampler of the box (values at unit coordinates); random sampling with
// one sample keeps it free of the strata tables.
MemberSampler BoxSampler(UncertaintySpec spec, const SystemParameters& nominal) {
  spec.sampling = SamplingKind::kRandom;
  spec.samples = 1;
  return MemberSampler(spec, nominal);
}

// The collocated PD start: u = -m L^3 (kp b.q + kd b.q'), a spring and a
// damper across the gimbal, which no stiffness or mass change can
// destabilize (b of the nominal). kp and kd on a logarithmic grid around
// the scale of `reference` (the EIGOP gains); the best on the whole set by
// RecheckMembers (feasible first, then the objective), or none if no grid
// point can be evaluated.
std::optional<StartPoint> CollocatedStart(const std::vector<FormulationMember>& members, const Vector8d& b,
                                          const Vector8d& reference, const FormulationOptions& f, int threads,
                                          const RunControl* control) {
  constexpr int kGrid = 9;
  const double scale = std::max(reference.cwiseAbs().maxCoeff(), 1e-9);
  std::vector<Vector8d> grid;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double kp = scale * std::pow(10.0, -4.0 + 4.0 * i / (kGrid - 1));
      const double kd = scale * std::pow(10.0, -3.0 + 4.0 * j / (kGrid - 1));
      Vector8d g;
      g.head<4>() = kp * b.tail<4>();
      g.tail<4>() = kd * b.tail<4>();
      if (g.cwiseAbs().maxCoeff() <= kMaxGainReportUnits) grid.push_back(g);
    }
  }
  std::vector<MembersRecheck> checks(grid.size());
  std::vector<char> ok(grid.size(), 0);
  ForEachMember(static_cast<std::int64_t>(grid.size()), threads, control, "robust start grid", [&](std::int64_t k) {
    try {
      checks[k] = RecheckMembers(members, grid[k], f);
      ok[k] = std::isfinite(checks[k].objective) && std::isfinite(checks[k].constraint_violation);
    } catch (const std::exception&) {
    }
  });
  const bool maximize = f.kind == FormulationKind::kMaxDecay;
  int best = -1;
  for (int k = 0; k < static_cast<int>(grid.size()); ++k) {
    if (!ok[k]) continue;
    if (best < 0) {
      best = k;
      continue;
    }
    const MembersRecheck& a = checks[k];
    const MembersRecheck& c = checks[best];
    const bool a_feasible = a.constraint_violation <= 1e-9, c_feasible = c.constraint_violation <= 1e-9;
    if (a_feasible != c_feasible) {
      if (a_feasible) best = k;
      continue;
    }
    if (!a_feasible) {
      if (a.constraint_violation < c.constraint_violation) best = k;
    } else if (maximize ? a.objective > c.objective : a.objective < c.objective) {
      best = k;
    }
  }
  if (best < 0) return std::nullopt;
  return StartPoint{grid[best], "collocated pd"};
}

}  // namespace

DesignJobResult RunRobustDesignJob(const AntennaModel& nominal, const DesignJobInput& in) {
  const RobustDesignOptions& o = *in.robust;
  DesignJobResult r;
  r.variant = nominal.variant();
  r.method = in.method;
  r.robust.emplace();
  RobustDesignResult& rr = *r.robust;
  rr.member_state = o.member_state;
  const auto start = std::chrono::steady_clock::now();
  const double normalization = nominal.normalization_kgm2();
  const SystemParameters& p0 = nominal.parameters();
  const DesignPlant nominal_plant{Linearize(nominal, in.pitch_angle_rad), normalization};
  std::string why;
  const std::optional<State> z0 = DesignPostManeuverState(nominal, in, &why);
  if (!z0) {
    r.termination = DesignTermination::kStartFailed;
    r.message = why;
    return r;
  }
  r.initial_deviation = *z0;
  FormulationOptions formulation = WithState(in.formulation, *z0);
  formulation.kind = FormulationKindOf(in.method);
  const int hardware = std::max(1u, std::thread::hardware_concurrency());
  const int threads = in.threads > 0 ? in.threads : hardware;
  rr.objective = o.objective;
  // The weight of every member but the nominal (and the models' own).
  const double member_weight = o.objective == RobustObjective::kNominal ? 0.0 : o.nominal_weight;

  // The design set.
  std::optional<MemberSampler> box;
  if (o.uncertainty) {
    for (const UncertainParameter& p : o.uncertainty->parameters) rr.uncertain_keys.push_back(p.key);
    box.emplace(BoxSampler(*o.uncertainty, p0));
  }
  std::vector<PreparedMember> prepared;
  const auto add_member = [&](RobustMember m, const PreparedMember* ready = nullptr) {
    prepared.push_back(ready ? *ready : Prepare(m.parameters, m.variant, normalization, *z0, in));
    if (!prepared.back().ok) {
      throw std::runtime_error("member " + m.origin + ": " + prepared.back().message);
    }
    rr.members.push_back(std::move(m));
  };
  try {
    if (o.include_nominal) add_member({"nominal", nominal.variant(), p0, {}, o.nominal_weight, {}, {}});
    for (const ModelSetEntry& e : o.models) {
      SystemParameters p = p0;
      for (const auto& [key, value] : e.values) FindModelParameter(key)->set(&p, value);
      add_member({"model " + e.name, e.variant.value_or(nominal.variant()), p, {},
                  o.objective == RobustObjective::kNominal ? 0.0 : e.weight, {}, {}});
    }
    if (o.uncertainty) {
      const MemberSampler set(*o.uncertainty, p0);
      for (std::int64_t k = 0; k < set.size(); ++k) {
        add_member({"uncertainty " + std::to_string(k), nominal.variant(), set.Member(k), set.Values(k),
                    member_weight, {}, {}});
      }
    }
  } catch (const std::exception& e) {
    r.termination = DesignTermination::kStartFailed;
    r.message = e.what();
    return r;
  }
  const auto formulation_members = [&] {
    std::vector<FormulationMember> fm;
    for (size_t k = 0; k < prepared.size(); ++k) {
      Vector8d zz;
      for (int i = 0; i < 8; ++i) zz(i) = prepared[k].z0[i];
      fm.push_back({prepared[k].plant, zz, rr.members[k].weight, o.min_decay_rate_per_s});
    }
    return fm;
  };

  // Starts: the given gains or the nominal EIGOP design, its family, random.
  Vector8d start_gains;
  if (in.initial_gains) {
    start_gains = *in.initial_gains;
  } else {
    r.eigop = DesignEigop(nominal_plant, in.eigop);
    if (r.eigop.termination != EigopTermination::kConverged) {
      r.termination = DesignTermination::kStartFailed;
      r.solver_termination = ToString(r.eigop.termination);
      r.message = "the EIGOP start of the optimization failed: " + r.eigop.message;
      return r;
    }
    start_gains = r.eigop.gains;
  }
  SolverOptions solver = in.solver;
  solver.control = in.control;
  if (in.control) solver.max_time_s = std::min(solver.max_time_s, std::max(1e-3, in.control->RemainingS()));
  std::vector<StartPoint> points = MultiStartPoints(nominal_plant, start_gains, in.eigop, in.starts, in.seed);
  // A robust design also starts from the best collocated PD (in place of
  // the last random start, or added to a single start).
  if (std::optional<StartPoint> pd = CollocatedStart(formulation_members(), nominal_plant.InputColumn(), start_gains,
                                                     formulation, threads, in.control)) {
    if (points.size() > 1) points.pop_back();
    points.insert(points.begin() + 1, *pd);
  }
  const auto design_on_set = [&](const std::vector<StartPoint>& pts) {
    SetDesign d;
    d.starts = SolveDesignStarts(formulation_members(), formulation, solver, pts, in.threads, in.control);
    if (d.starts.best_start < 0) return d;
    const DesignStart& best = d.starts.starts[d.starts.best_start];
    d.has_gains = true;
    d.gains = best.gains;
    d.objective = best.objective;
    d.violation = best.constraint_violation;
    d.termination = best.termination;
    return d;
  };
  SetDesign design = design_on_set(points);

  // Worst-case refinement. The search pool (Latin-hypercube members of the
  // box) is prepared once: a member's post-maneuver state does not depend on
  // the gains, so each search costs eigenvalues and torques only.
  std::vector<std::vector<double>> pool_u;
  std::vector<PreparedMember> pool;
  if (o.uncertainty && o.refinement_iterations > 0) {
    const int p = static_cast<int>(o.uncertainty->parameters.size());
    pool_u = UnitLatinHypercube(o.search_samples, p, in.seed, 1);
    pool.resize(pool_u.size());
    ForEachMember(static_cast<std::int64_t>(pool_u.size()), threads, in.control, "preparing the search pool", [&](std::int64_t k) {
      pool[k] = Prepare(box->Apply(box->ValuesAtUnit(pool_u[k])), nominal.variant(), normalization, *z0, in);
    });
  }
  for (int it = 0; o.uncertainty && it < o.refinement_iterations; ++it) {
    if (!design.has_gains || !design.starts.found) break;
    if (in.control && in.control->TimeUp()) break;
    const auto t0 = std::chrono::steady_clock::now();
    RefinementStep step;
    step.iteration = it;
    step.members = static_cast<int>(rr.members.size());
    step.objective = design.objective;
    step.termination = ToString(design.termination);
    const int p = static_cast<int>(o.uncertainty->parameters.size());
    std::vector<double> shortfall(pool.size(), kUnbounded);
    ForEachMember(static_cast<std::int64_t>(pool.size()), threads, in.control, "refinement: searching the pool", [&](std::int64_t k) {
      shortfall[k] =
          Evaluate(pool[k], design.gains, formulation, design.objective, member_weight, o.min_decay_rate_per_s).shortfall;
    });
    step.candidates = static_cast<int>(pool.size());
    std::vector<size_t> order(pool.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](size_t i, size_t j) { return shortfall[i] > shortfall[j]; });
    const size_t worst = order.front();
    std::vector<double> worst_u = pool_u[worst];
    double worst_value = shortfall[worst];
    std::optional<PreparedMember> local_best;
    // Local search from the worst candidate (BOBYQA; COBYLA for one axis,
    // which BOBYQA does not take), maximizing the shortfall in the unit cube.
    if (o.local_evaluations > 0 && worst_value < kUnbounded) {
      const std::function<double(const std::vector<double>&)> objective = [&](const std::vector<double>& x) {
        ++step.candidates;
        const std::vector<double> v = box->ValuesAtUnit(x);
        PreparedMember pm = Prepare(box->Apply(v), nominal.variant(), normalization, *z0, in);
        const double s =
            Evaluate(pm, design.gains, formulation, design.objective, member_weight, o.min_decay_rate_per_s).shortfall;
        if (s > worst_value) {
          worst_value = s;
          worst_u = x;
          local_best = std::move(pm);
        }
        return s;
      };
      NlpProblem search;
      search.variables = p;
      search.lower.assign(p, 0.0);
      search.upper.assign(p, 1.0);
      search.maximize = true;
      search.objective = [&](const double* xx, double*) {
        // The iterates stay inside the bounds, rounding aside.
        std::vector<double> inside(xx, xx + p);
        for (double& q : inside) q = std::clamp(q, 0.0, 1.0);
        return objective(inside);
      };
      NlpOptions local;
      local.initial_step.assign(p, 0.02);
      local.max_evaluations = o.local_evaluations;
      local.xtol_rel = 1e-4;
      // The best point seen is kept by `objective`; the ending does not matter.
      MakeNlpSolver(p >= 2 ? "LN_BOBYQA" : "LN_COBYLA")->Solve(search, worst_u, local);
    }
    step.worst_shortfall = worst_value;
    step.worst_values = box->ValuesAtUnit(worst_u);
    step.added = worst_value > o.refinement_tolerance;
    if (!step.added) {
      rr.refinement_converged = true;
      step.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rr.refinement.push_back(step);
      break;
    }
    // The worst member found, then the next worst of the pool (each short by
    // more than the tolerance), at most members_per_iteration.
    std::vector<std::pair<std::vector<double>, const PreparedMember*>> adds;
    adds.emplace_back(step.worst_values, local_best ? &*local_best : &pool[worst]);
    for (size_t r = local_best ? 0 : 1; r < order.size() && static_cast<int>(adds.size()) < o.members_per_iteration;
         ++r) {
      if (!(shortfall[order[r]] > o.refinement_tolerance)) break;
      adds.emplace_back(box->ValuesAtUnit(pool_u[order[r]]), &pool[order[r]]);
    }
    for (size_t a = 0; a < adds.size(); ++a) {
      if (!adds[a].second->ok) continue;  // no maneuver there: the check reports it
      add_member({"refinement " + std::to_string(it + 1) + (a ? "." + std::to_string(a) : ""), nominal.variant(),
                  box->Apply(adds[a].first), adds[a].first, member_weight, {}, {}},
                 adds[a].second);
      ++step.added_members;
    }
    if (step.added_members == 0) {
      step.added = false;
      step.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rr.refinement.push_back(step);
      break;
    }
    std::vector<StartPoint> pts{{design.gains, "previous design"}};
    if (std::optional<StartPoint> pd = CollocatedStart(formulation_members(), nominal_plant.InputColumn(), start_gains,
                                                       formulation, threads, in.control)) {
      pts.push_back(*pd);
    }
    for (int k = 0; k + 1 < o.refinement_starts && k < static_cast<int>(points.size()); ++k) pts.push_back(points[k]);
    design = design_on_set(pts);
    step.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rr.refinement.push_back(step);
  }

  // The design job's result from the final set design.
  r.starts = design.starts.starts;
  r.best_start = design.starts.best_start;
  for (const DesignStart& st : r.starts) {
    r.iterations += st.iterations;
    r.evaluations += st.evaluations;
  }
  r.solver = SolverDisplayName(solver.algorithm);
  if (!design.has_gains) {
    r.best_start = 0;
    r.termination = r.starts.empty() || r.starts[0].termination == DesignTermination::kStartFailed
                        ? DesignTermination::kStartFailed
                        : DesignTermination::kSolverFailed;
    r.message = "no start could be evaluated on the model set" + (r.starts.empty() ? "" : ": " + r.starts[0].message);
    r.design_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
  const DesignStart& best = r.starts[r.best_start];
  r.objective = best.objective;
  r.objective_at_start = best.objective_at_start;
  r.constraint_violation = best.constraint_violation;
  r.solver_termination = best.solver_termination;
  r.gains_report = best.gains;
  r.has_gains = true;
  r.termination = best.termination;
  r.message = "robust " + std::string(ToString(formulation.kind)) + " on " + std::to_string(rr.members.size()) +
              " models by " + r.solver + ": " + best.solver_termination;
  if (!best.message.empty()) r.message += "; " + best.message;
  if (r.termination == DesignTermination::kConverged && r.constraint_violation > 1e-6) {
    r.termination = DesignTermination::kRecheckFailed;
  }
  if (o.uncertainty && o.refinement_iterations > 0 && !rr.refinement_converged) {
    r.message += "; the worst-case search still finds members short of the design after " +
                 std::to_string(rr.refinement.size()) + " refinements";
  }
  for (size_t k = 0; k < rr.members.size(); ++k) {
    RobustMember& m = rr.members[k];
    m.at_design = Evaluate(prepared[k], r.gains_report, formulation, r.objective, m.weight, o.min_decay_rate_per_s);
    if (m.at_design.evaluated && m.at_design.closed_loop.stable) {
      try {
        m.margins = ComputeLoopMargins(prepared[k].plant, r.gains_report);
      } catch (const std::exception&) {
        m.margins = LoopMargins{};  // closed_loop_stable false: no margins reported
      }
    }
  }
  r.design_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // The dense check of the box.
  if (o.uncertainty && o.check_samples > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    UncertaintySpec spec = *o.uncertainty;
    spec.sampling = SamplingKind::kLatinHypercube;
    spec.samples = o.check_samples;
    spec.seed = o.check_seed;
    const MemberSampler sampler(spec, p0);
    DenseCheck c;
    c.samples = o.check_samples;
    c.members.resize(static_cast<size_t>(c.samples));
    ForEachMember(c.samples, threads, in.control, "dense check", [&](std::int64_t k) {
      DenseCheckMember& m = c.members[static_cast<size_t>(k)];
      m.values = sampler.Values(k);
      const PreparedMember pm = Prepare(sampler.Apply(m.values), nominal.variant(), normalization, *z0, in);
      const MemberEvaluation e = Evaluate(pm, r.gains_report, formulation, r.objective, member_weight, o.min_decay_rate_per_s);
      m.evaluated = e.evaluated && std::isfinite(e.peak_torque_Nm);
      m.stable = e.evaluated && e.closed_loop.stable;
      m.slowest_decay_rate_per_s = e.closed_loop.slowest_decay_rate_per_s;
      m.least_damping_ratio = e.least_damping_ratio;
      m.peak_torque_Nm = e.peak_torque_Nm;
      m.shortfall = e.shortfall;
    });
    c.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (in.control && in.control->TimeUp()) {
      r.termination = DesignTermination::kTimeLimit;
      r.message += "; the time limit passed during the dense check";
      return r;
    }
    std::vector<double> decay, damping, peak;
    const double limit = formulation.max_torque_Nm * (1.0 + 1e-6);
    for (std::int64_t k = 0; k < c.samples; ++k) {
      const DenseCheckMember& m = c.members[static_cast<size_t>(k)];
      c.max_shortfall = std::max(c.max_shortfall, m.shortfall);
      if (!m.evaluated) continue;
      ++c.evaluated;
      c.stable += m.stable;
      c.within_torque += m.peak_torque_Nm <= limit;
      decay.push_back(m.slowest_decay_rate_per_s);
      damping.push_back(m.least_damping_ratio);
      peak.push_back(m.peak_torque_Nm);
      if (c.worst_decay_member < 0 ||
          m.slowest_decay_rate_per_s < c.members[static_cast<size_t>(c.worst_decay_member)].slowest_decay_rate_per_s) {
        c.worst_decay_member = k;
      }
      if (c.worst_peak_member < 0 ||
          m.peak_torque_Nm > c.members[static_cast<size_t>(c.worst_peak_member)].peak_torque_Nm) {
        c.worst_peak_member = k;
      }
    }
    c.stable_fraction = c.evaluated > 0 ? static_cast<double>(c.stable) / static_cast<double>(c.evaluated) : 0.0;
    c.within_torque_fraction =
        c.evaluated > 0 ? static_cast<double>(c.within_torque) / static_cast<double>(c.evaluated) : 0.0;
    WilsonInterval(c.stable, c.evaluated, &c.stable_fraction_lo, &c.stable_fraction_hi);
    c.decay = PercentilesOf(&decay);
    c.damping = PercentilesOf(&damping);
    c.peak_torque = PercentilesOf(&peak);
    // Stability and the motor limit are hard on every member of the box:
    // a check member that breaks either fails the design (loudly).
    const std::int64_t broken = c.samples - std::min(c.stable, c.within_torque);
    if (r.termination == DesignTermination::kConverged && broken > 0) {
      r.termination = DesignTermination::kVerificationFailed;
      r.message += "; the dense check finds " + std::to_string(c.samples - c.stable) + " of " +
                   std::to_string(c.samples) + " members unstable or not evaluated and " +
                   std::to_string(c.evaluated - c.within_torque) + " above max_torque_Nm";
    }
    rr.check = std::move(c);
  }
  return r;
}

}  // namespace antenna
