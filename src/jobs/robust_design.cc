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
#include "design/formulation_registry.h"
#include "design/multi_start.h"
#include "design/nlp_solver.h"
#include "jobs/design_job.h"
#include "linear/linearization.h"

namespace antenna {

const OptionSchema<RobustDesignOptions>& RobustOptionSchema() {
  using O = RobustDesignOptions;
  static const OptionSchema<O> schema = {
      NumberOption("min_decay_rate_per_s", &O::min_decay_rate_per_s, Closed(0.0, 10.0), "1/s",
                   "objective nominal: the decay every constraint member keeps"),
      NumberOption("nominal_weight", &O::nominal_weight, OpenClosed(0.0, 1e3), "", "w of the nominal member"),
  };
  return schema;
}

const OptionSchema<RobustDesignOptions>& RobustRefinementSchema() {
  using O = RobustDesignOptions;
  static const OptionSchema<O> schema = {
      IntegerOption("iterations", &O::refinement_iterations, 0, O::kMaxRefinementIterations,
                    "worst-case searches of the uncertainty box (needs uncertainty:), each adding members"),
      IntegerOption("search_samples", &O::search_samples, 1, O::kMaxSearchSamples,
                    "the search pool: Latin-hypercube members of the box, searched at every iteration"),
      IntegerOption("local_evaluations", &O::local_evaluations, 0, O::kMaxLocalEvaluations,
                    "BOBYQA evaluations from the worst candidate"),
      NumberOption("tolerance", &O::refinement_tolerance, OpenClosed(0.0, 1.0), "",
                   "a member short of the set's promise by more than this (relative) is added"),
      IntegerOption("starts", &O::refinement_starts, 1, 256, "starts of each redesign: the current gains, then the multi-start points"),
      IntegerOption("members_per_iteration", &O::members_per_iteration, 1, 16,
                    "members added per iteration: the worst found, then the next worst short by more than the tolerance"),
  };
  return schema;
}

bool RobustDesignOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  std::string why;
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
  if (!CheckOptions(RobustOptionSchema(), *this, &why)) return fail("robust." + why);
  if (objective == RobustObjective::kNominal) {
    if (!include_nominal) return fail("robust.objective: nominal needs the nominal model in the set (include_nominal: true)");
    for (size_t i = 0; i < models.size(); ++i) {
      if (models[i].weight != 1.0) {
        return fail("models[" + std::to_string(i) + "].weight: with objective nominal every other model is a constraint");
      }
    }
  }
  if (uncertainty && !uncertainty->IsValid(&why)) return fail("uncertainty." + why);
  const std::int64_t set = (include_nominal ? 1 : 0) + static_cast<std::int64_t>(models.size()) +
                           (uncertainty ? uncertainty->Members() : 0);
  if (set < 1) return fail("robust.include_nominal: the model set is empty (no models, no uncertainty, include_nominal false)");
  if (set + static_cast<std::int64_t>(refinement_iterations) * members_per_iteration > kMaxDesignMembers) {
    return fail("uncertainty: the design set (" + std::to_string(set) + " members plus up to " +
                std::to_string(refinement_iterations * members_per_iteration) +
                " from the refinement) exceeds 256 members; use corners or fewer samples or refinements");
  }
  if (!CheckOptions(RobustRefinementSchema(), *this, &why)) return fail("robust.refinement." + why);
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
  e.least_damping_ratio = LeastDampingRatio(e.closed_loop.eigenvalues);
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
  // The objective's shortfall against J, then each block the formulation
  // holds as a constraint, relative to its bound.
  const MemberMeasures measures{e.closed_loop, e.peak_torque_Nm};
  const DesignObjective& objective = ObjectiveNamed(f.objective);
  s = std::max(s, objective.RelativeShortfall(J, measures, weight));
  for (const std::string& name : FormulationBlockNames(f)) {
    if (!objective.epigraph_block() || name != objective.epigraph_block()) s = std::max(s, ConstraintBlockNamed(name).RelativeShortfall(measures, f));
  }
  if (!std::isfinite(e.peak_torque_Nm)) s = kUnbounded;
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
  const bool maximize = ObjectiveNamed(f.objective).sense() == ObjectiveSense::kMaximize;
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

// The robust design in its three parts, each a method on the state they
// share: the design set (nominal, models, the uncertainty's members) and
// the designs on its starts; the worst-case refinement; the dense check of
// the box. Each part that can end the job says so by returning false, with
// the termination in the result.
class RobustDesigner {
 public:
  RobustDesigner(const AntennaModel& nominal, const DesignJobInput& in, DesignJobResult* result)
      : nominal_(nominal),
        in_(in),
        o_(*in.robust),
        r_(*result),
        normalization_(nominal.normalization_kgm2()),
        p0_(nominal.parameters()),
        nominal_plant_{Linearize(nominal, in.pitch_angle_rad), normalization_},
        threads_(in.threads > 0 ? in.threads : ParallelThreads(0, 1 << 30)),
        member_weight_(o_.objective == RobustObjective::kNominal ? 0.0 : o_.nominal_weight) {
    r_.variant = nominal.variant();
    r_.method = in.method;
    r_.robust.emplace();
    r_.robust->member_state = o_.member_state;
    r_.robust->objective = o_.objective;
  }

  /// The post-maneuver state, the formulation and the design set.
  bool BuildSet();
  /// The starts and the design on the set from them.
  bool DesignFromStarts();
  /// The worst-case refinement: members of the box short of the design are
  /// added and the design is solved again, until none is.
  void Refine();
  /// The job's result from the final set design, every member at it.
  bool TakeDesign();
  /// The dense Latin-hypercube check of the box.
  void CheckBox();

 private:
  void AddMember(RobustMember m, const PreparedMember* ready = nullptr);
  std::vector<FormulationMember> FormulationMembers() const;
  SetDesign DesignOnSet(const std::vector<StartPoint>& points) const;

  const AntennaModel& nominal_;
  const DesignJobInput& in_;
  const RobustDesignOptions& o_;
  DesignJobResult& r_;
  const double normalization_;
  const SystemParameters& p0_;
  const DesignPlant nominal_plant_;
  const int threads_;
  const double member_weight_;  ///< of every member but the nominal (and the models' own)
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::optional<State> z0_;
  FormulationOptions formulation_;
  std::optional<MemberSampler> box_;
  std::vector<PreparedMember> prepared_;
  Vector8d start_gains_ = Vector8d::Zero();
  std::vector<StartPoint> points_;
  SolverOptions solver_;
  SetDesign design_;
};

void RobustDesigner::AddMember(RobustMember m, const PreparedMember* ready) {
  prepared_.push_back(ready ? *ready : Prepare(m.parameters, m.variant, normalization_, *z0_, in_));
  if (!prepared_.back().ok) {
    throw std::runtime_error("member " + m.origin + ": " + prepared_.back().message);
  }
  r_.robust->members.push_back(std::move(m));
}

std::vector<FormulationMember> RobustDesigner::FormulationMembers() const {
  std::vector<FormulationMember> fm;
  for (size_t k = 0; k < prepared_.size(); ++k) {
    Vector8d zz;
    for (int i = 0; i < 8; ++i) zz(i) = prepared_[k].z0[i];
    fm.push_back({prepared_[k].plant, zz, r_.robust->members[k].weight, o_.min_decay_rate_per_s});
  }
  return fm;
}

SetDesign RobustDesigner::DesignOnSet(const std::vector<StartPoint>& points) const {
  SetDesign d;
  d.starts = SolveDesignStarts(FormulationMembers(), formulation_, solver_, points, in_.threads, in_.control);
  if (d.starts.best_start < 0) return d;
  const DesignStart& best = d.starts.starts[d.starts.best_start];
  d.has_gains = true;
  d.gains = best.gains;
  d.objective = best.objective;
  d.violation = best.constraint_violation;
  d.termination = best.termination;
  return d;
}

bool RobustDesigner::BuildSet() {
  std::string why;
  z0_ = DesignPostManeuverState(nominal_, in_, &why);
  if (!z0_) {
    r_.termination = DesignTermination::kStartFailed;
    r_.message = why;
    return false;
  }
  r_.initial_deviation = *z0_;
  formulation_ = WithState(in_.formulation, *z0_);
  formulation_.objective = ObjectiveNamed(in_.method).name();
  RobustDesignResult& rr = *r_.robust;
  if (o_.uncertainty) {
    for (const UncertainParameter& p : o_.uncertainty->parameters) rr.uncertain_keys.push_back(p.key);
    box_.emplace(BoxSampler(*o_.uncertainty, p0_));
  }
  try {
    if (o_.include_nominal) AddMember({"nominal", nominal_.variant(), p0_, {}, o_.nominal_weight, {}, {}});
    for (const ModelSetEntry& e : o_.models) {
      SystemParameters p = p0_;
      for (const auto& [key, value] : e.values) FindModelParameter(key)->set(&p, value);
      AddMember({"model " + e.name, e.variant.value_or(nominal_.variant()), p, {},
                  o_.objective == RobustObjective::kNominal ? 0.0 : e.weight, {}, {}});
    }
    if (o_.uncertainty) {
      const MemberSampler set(*o_.uncertainty, p0_);
      for (std::int64_t k = 0; k < set.size(); ++k) {
        AddMember({"uncertainty " + std::to_string(k), nominal_.variant(), set.Member(k), set.Values(k),
                    member_weight_, {}, {}});
      }
    }
  } catch (const std::exception& e) {
    r_.termination = DesignTermination::kStartFailed;
    r_.message = e.what();
    return false;
  }
  return true;
}

bool RobustDesigner::DesignFromStarts() {
  // Starts: the given gains or the nominal EIGOP design, its family, random.
  if (in_.initial_gains) {
    start_gains_ = *in_.initial_gains;
  } else {
    r_.eigop = DesignEigop(nominal_plant_, in_.eigop);
    if (r_.eigop.termination != EigopTermination::kConverged) {
      r_.termination = DesignTermination::kStartFailed;
      r_.solver_termination = ToString(r_.eigop.termination);
      r_.message = "the EIGOP start of the optimization failed: " + r_.eigop.message;
      return false;
    }
    start_gains_ = r_.eigop.gains;
  }
  solver_ = SolverOptionsFor(in_);
  points_ = MultiStartPoints(nominal_plant_, start_gains_, in_.eigop, in_.starts, in_.seed);
  // A robust design also starts from the best collocated PD (in place of
  // the last random start, or added to a single start).
  if (std::optional<StartPoint> pd = CollocatedStart(FormulationMembers(), nominal_plant_.InputColumn(), start_gains_,
                                                     formulation_, threads_, in_.control)) {
    if (points_.size() > 1) points_.pop_back();
    points_.insert(points_.begin() + 1, *pd);
  }
  design_ = DesignOnSet(points_);
  return true;
}

void RobustDesigner::Refine() {
  RobustDesignResult& rr = *r_.robust;
  // Worst-case refinement. The search pool (Latin-hypercube members of the
  // box) is prepared once: a member's post-maneuver state does not depend on
  // the gains, so each search costs eigenvalues and torques only.
  std::vector<std::vector<double>> pool_u;
  std::vector<PreparedMember> pool;
  if (o_.uncertainty && o_.refinement_iterations > 0) {
    const int p = static_cast<int>(o_.uncertainty->parameters.size());
    pool_u = UnitLatinHypercube(o_.search_samples, p, in_.seed, 1);
    pool.resize(pool_u.size());
    ForEachMember(static_cast<std::int64_t>(pool_u.size()), threads_, in_.control, "preparing the search pool", [&](std::int64_t k) {
      pool[k] = Prepare(box_->Apply(box_->ValuesAtUnit(pool_u[k])), nominal_.variant(), normalization_, *z0_, in_);
    });
  }
  for (int it = 0; o_.uncertainty && it < o_.refinement_iterations; ++it) {
    if (!design_.has_gains || !design_.starts.found) break;
    if (in_.control && in_.control->TimeUp()) break;
    const auto t0 = std::chrono::steady_clock::now();
    RefinementStep step;
    step.iteration = it;
    step.members = static_cast<int>(rr.members.size());
    step.objective = design_.objective;
    step.termination = ToString(design_.termination);
    const int p = static_cast<int>(o_.uncertainty->parameters.size());
    std::vector<double> shortfall(pool.size(), kUnbounded);
    ForEachMember(static_cast<std::int64_t>(pool.size()), threads_, in_.control, "refinement: searching the pool", [&](std::int64_t k) {
      shortfall[k] =
          Evaluate(pool[k], design_.gains, formulation_, design_.objective, member_weight_, o_.min_decay_rate_per_s).shortfall;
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
    if (o_.local_evaluations > 0 && worst_value < kUnbounded) {
      const std::function<double(const std::vector<double>&)> objective = [&](const std::vector<double>& x) {
        ++step.candidates;
        const std::vector<double> v = box_->ValuesAtUnit(x);
        PreparedMember pm = Prepare(box_->Apply(v), nominal_.variant(), normalization_, *z0_, in_);
        const double s =
            Evaluate(pm, design_.gains, formulation_, design_.objective, member_weight_, o_.min_decay_rate_per_s).shortfall;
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
      local.max_evaluations = o_.local_evaluations;
      local.xtol_rel = 1e-4;
      // The best point seen is kept by `objective`; the ending does not matter.
      MakeNlpSolver(p >= 2 ? "LN_BOBYQA" : "LN_COBYLA")->Solve(search, worst_u, local);
    }
    step.worst_shortfall = worst_value;
    step.worst_values = box_->ValuesAtUnit(worst_u);
    step.added = worst_value > o_.refinement_tolerance;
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
    for (size_t r = local_best ? 0 : 1; r < order.size() && static_cast<int>(adds.size()) < o_.members_per_iteration;
         ++r) {
      if (!(shortfall[order[r]] > o_.refinement_tolerance)) break;
      adds.emplace_back(box_->ValuesAtUnit(pool_u[order[r]]), &pool[order[r]]);
    }
    for (size_t a = 0; a < adds.size(); ++a) {
      if (!adds[a].second->ok) continue;  // no maneuver there: the check reports it
      AddMember({"refinement " + std::to_string(it + 1) + (a ? "." + std::to_string(a) : ""), nominal_.variant(),
                  box_->Apply(adds[a].first), adds[a].first, member_weight_, {}, {}},
                 adds[a].second);
      ++step.added_members;
    }
    if (step.added_members == 0) {
      step.added = false;
      step.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rr.refinement.push_back(step);
      break;
    }
    std::vector<StartPoint> pts{{design_.gains, "previous design"}};
    if (std::optional<StartPoint> pd = CollocatedStart(FormulationMembers(), nominal_plant_.InputColumn(), start_gains_,
                                                       formulation_, threads_, in_.control)) {
      pts.push_back(*pd);
    }
    for (int k = 0; k + 1 < o_.refinement_starts && k < static_cast<int>(points_.size()); ++k) pts.push_back(points_[k]);
    design_ = DesignOnSet(pts);
    step.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rr.refinement.push_back(step);
  }
}

bool RobustDesigner::TakeDesign() {
  RobustDesignResult& rr = *r_.robust;
  r_.starts = design_.starts.starts;
  r_.best_start = design_.starts.best_start;
  for (const DesignStart& st : r_.starts) {
    r_.iterations += st.iterations;
    r_.evaluations += st.evaluations;
  }
  r_.solver = SolverDisplayName(solver_.algorithm);
  if (!design_.has_gains) {
    r_.best_start = 0;
    r_.termination = NoStartTermination(r_.starts);
    r_.message = "no start could be evaluated on the model set" + (r_.starts.empty() ? "" : ": " + r_.starts[0].message);
    r_.design_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return false;
  }
  const DesignStart& best = r_.starts[r_.best_start];
  r_.objective = best.objective;
  r_.objective_at_start = best.objective_at_start;
  r_.constraint_violation = best.constraint_violation;
  r_.solver_termination = best.solver_termination;
  r_.gains_report = best.gains;
  r_.has_gains = true;
  r_.termination = best.termination;
  r_.message = "robust " + formulation_.objective + " on " + std::to_string(rr.members.size()) +
               " models by " + r_.solver + ": " + best.solver_termination;
  if (!best.message.empty()) r_.message += "; " + best.message;
  if (r_.termination == DesignTermination::kConverged && r_.constraint_violation > 1e-6) {
    r_.termination = DesignTermination::kRecheckFailed;
  }
  if (o_.uncertainty && o_.refinement_iterations > 0 && !rr.refinement_converged) {
    r_.message += "; the worst-case search still finds members short of the design after " +
                 std::to_string(rr.refinement.size()) + " refinements";
  }
  for (size_t k = 0; k < rr.members.size(); ++k) {
    RobustMember& m = rr.members[k];
    m.at_design = Evaluate(prepared_[k], r_.gains_report, formulation_, r_.objective, m.weight, o_.min_decay_rate_per_s);
    if (m.at_design.evaluated && m.at_design.closed_loop.stable) {
      try {
        m.margins = ComputeLoopMargins(prepared_[k].plant, r_.gains_report);
      } catch (const std::exception&) {
        m.margins = LoopMargins{};  // closed_loop_stable false: no margins reported
      }
    }
  }
  r_.design_wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return true;
}

void RobustDesigner::CheckBox() {
  if (o_.uncertainty && o_.check_samples > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    UncertaintySpec spec = *o_.uncertainty;
    spec.sampling = SamplingKind::kLatinHypercube;
    spec.samples = o_.check_samples;
    spec.seed = o_.check_seed;
    const MemberSampler sampler(spec, p0_);
    DenseCheck c;
    c.samples = o_.check_samples;
    c.members.resize(static_cast<size_t>(c.samples));
    ForEachMember(c.samples, threads_, in_.control, "dense check", [&](std::int64_t k) {
      DenseCheckMember& m = c.members[static_cast<size_t>(k)];
      m.values = sampler.Values(k);
      const PreparedMember pm = Prepare(sampler.Apply(m.values), nominal_.variant(), normalization_, *z0_, in_);
      const MemberEvaluation e = Evaluate(pm, r_.gains_report, formulation_, r_.objective, member_weight_, o_.min_decay_rate_per_s);
      m.evaluated = e.evaluated && std::isfinite(e.peak_torque_Nm);
      m.stable = e.evaluated && e.closed_loop.stable;
      m.slowest_decay_rate_per_s = e.closed_loop.slowest_decay_rate_per_s;
      m.least_damping_ratio = e.least_damping_ratio;
      m.peak_torque_Nm = e.peak_torque_Nm;
      m.shortfall = e.shortfall;
    });
    c.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (in_.control && in_.control->TimeUp()) {
      r_.termination = DesignTermination::kTimeLimit;
      r_.message += "; the time limit passed during the dense check";
      return;
    }
    std::vector<double> decay, damping, peak;
    const double limit = formulation_.max_torque_Nm * (1.0 + 1e-6);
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
    if (r_.termination == DesignTermination::kConverged && broken > 0) {
      r_.termination = DesignTermination::kVerificationFailed;
      r_.message += "; the dense check finds " + std::to_string(c.samples - c.stable) + " of " +
                   std::to_string(c.samples) + " members unstable or not evaluated and " +
                   std::to_string(c.evaluated - c.within_torque) + " above max_torque_Nm";
    }
    r_.robust->check = std::move(c);
  }
}

}  // namespace

DesignJobResult RunRobustDesignJob(const AntennaModel& nominal, const DesignJobInput& in) {
  DesignJobResult r;
  RobustDesigner designer(nominal, in, &r);
  if (!designer.BuildSet() || !designer.DesignFromStarts()) return r;
  designer.Refine();
  if (!designer.TakeDesign()) return r;
  designer.CheckBox();
  return r;
}

}  // namespace antenna
