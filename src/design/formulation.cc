#include "design/formulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "design/controller_registry.h"
#include "design/formulation_registry.h"
#include "sim/simulation.h"

namespace antenna {

const OptionSchema<FormulationOptions>& FormulationOptionSchema() {
  using O = FormulationOptions;
  static const OptionSchema<O> schema = {
      NumberOption("min_damping_ratio", &O::min_damping_ratio, Open(0.0, 1.0), "",
                   "beta_min (min_norm, min_peak_torque): every mode's damping ratio at least this"),
      NumberOption("min_decay_rate_per_s", &O::min_decay_rate_per_s, Closed(0.0, 10.0), "1/s",
                   "sigma_min (min_norm, min_peak_torque, max_damping): every eigenvalue's Re lambda <= -sigma_min"),
      NumberOption("max_torque_Nm", &O::max_torque_Nm, Closed(kMinTorqueNm, kMaxTorqueNm), "Nm",
                   "u_max: the limit on the torque's magnitude over the horizon (min_peak_torque: the scale of s)"),
      NumberOption("horizon_s", &O::horizon_s, OpenClosed(0.0, O::kMaxHorizonS), "s",
                   "T: the torque is constrained on [0, T]"),
      // At least 3: the peak search (torque_peaks.h) brackets a peak between
      // a sample's two neighbours; 2 samples were in range but failed there.
      IntegerOption("samples", &O::samples, 3, O::kMaxSamples,
                    "torque samples on [0, T] (the coarse grid; the re-check looks 10 times finer)"),
      NumberOption("gain_bound", &O::gain_bound, OpenClosed(0.0, 1e3), "",
                   "the search box: each parameter within this times the start's largest gain"),
      IntegerOption("max_peaks", &O::max_peaks, 1, 1000, "torque_constraint local_reduction and aggregated: at most this many peak rows"),
      NumberOption("aggregation_rho", &O::aggregation_rho, Closed(1.0, 1e6), "",
                   "torque_constraint aggregated: rho of its one row (two equal peaks held 100 log(2) / rho % below the limit)"),
      NumberOption("smoothing_epsilon_per_s", &O::smoothing_epsilon_per_s, OpenClosed(0.0, 1.0), "1/s",
                   "epsilon of the smoothed abscissa (max_smoothed_decay): smaller is nearer the abscissa"),
  };
  return schema;
}

bool FormulationOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!FindObjective(objective)) {
    std::string list;
    for (const std::string& n : ObjectiveNames()) list += (list.empty() ? "" : ", ") + n;
    return fail("method: '" + objective + "' is not an optimization method (" + list + ")");
  }
  if (!controller.IsValid(error)) return false;
  if (!CheckOptions(FormulationOptionSchema(), *this, error)) return false;
  if (!(weights.array() > 0.0).all() || !(weights.array() <= 1e12).all()) return fail("weights: each must be in (0, 1e12]");
  if (!reference_gains.allFinite() || reference_gains.cwiseAbs().maxCoeff() > kMaxGainReportUnits) {
    return fail("reference_gains: each must be finite with |g| <= 10 (report units)");
  }
  for (int k = 0; k < 4; ++k) {
    if (!(omega_min_rad_s[k] >= 0.0) || !(omega_max_rad_s[k] > omega_min_rad_s[k])) {
      return fail("omega_windows_rad_s: each window needs 0 <= lo < hi");
    }
  }
  if (!(torque_limit_factor > 0.0 && torque_limit_factor <= 1.0)) return fail("torque_limit_factor: must be in (0, 1]");
  const std::vector<std::string> own = ObjectiveNamed(objective).blocks();
  const std::vector<std::string> known = ConstraintBlockNames();
  for (size_t i = 0; i < constraints.size(); ++i) {
    const std::string& b = constraints[i];
    if (std::find(known.begin(), known.end(), b) == known.end()) {
      std::string list;
      for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
      return fail("constraints: '" + b + "' is not a constraint block (" + list + ")");
    }
    if (std::find(own.begin(), own.end(), b) != own.end()) {
      return fail("constraints: " + b + " is already a block of " + objective);
    }
    if (std::find(constraints.begin(), constraints.begin() + static_cast<std::ptrdiff_t>(i), b) !=
        constraints.begin() + static_cast<std::ptrdiff_t>(i)) {
      return fail("constraints: " + b + " is listed twice");
    }
  }
  const bool bandwidth = std::find(constraints.begin(), constraints.end(), "bandwidth") != constraints.end();
  if (bandwidth && !(max_natural_frequency_rad_s > 0.0 && max_natural_frequency_rad_s <= 1e4)) {
    return fail("max_natural_frequency_rad_s: must be in (0, 1e4] rad/s with the bandwidth block");
  }
  return true;
}

int WriteSortedRows(std::vector<BlockRow> rows, double* c, double* jac, int n) {
  std::stable_sort(rows.begin(), rows.end(), [](const BlockRow& p, const BlockRow& q) { return p.value > q.value; });
  int row = 0;
  for (const BlockRow& r : rows) {
    c[row] = r.value;
    if (jac) {
      for (int j = 0; j < n; ++j) jac[static_cast<size_t>(row) * n + j] = r.gradient(j);
    }
    ++row;
  }
  return row;
}

GainFormulation::GainFormulation(const DesignPlant& plant, const FormulationOptions& options,
                                 const Vector8d& start_gains)
    : GainFormulation(std::vector<FormulationMember>{{plant, options.initial_deviation, 1.0}}, options, start_gains) {}

GainFormulation::GainFormulation(std::vector<FormulationMember> members, const FormulationOptions& options,
                                 const Vector8d& start_gains)
    : members_(std::move(members)),
      options_(options),
      structure_(MakeControllerStructure(options.controller,
                                         members_.empty() ? 1.0 : members_.front().plant.normalization_kgm2)) {
  // Each member's loop with the structure, from (z0, 0).
  for (const FormulationMember& m : members_) {
    MemberLoop l{structure_.Loop(m.plant), Eigen::VectorXd(), true};
    l.initial_state = Eigen::VectorXd::Zero(l.loop.num_states());
    l.initial_state.head(8) = m.initial_deviation;
    loops_.push_back(std::move(l));
  }
  Init(start_gains);
}

GainFormulation::GainFormulation(std::vector<SystemMember> members, double normalization_kgm2,
                                 const FormulationOptions& options, const Vector8d& start_gains)
    : options_(options), structure_(MakeControllerStructure(options.controller, normalization_kgm2)) {
  for (const SystemMember& s : members) {
    // The member's 4-DOF plant is not used (its loop is the system's): only
    // its m L^3 is read; the matrices are zero, not left uninitialised.
    FormulationMember m;
    m.plant.system.mass.setZero();
    m.plant.system.damping.setZero();
    m.plant.system.stiffness.setZero();
    m.plant.system.input.setZero();
    m.plant.normalization_kgm2 = normalization_kgm2;
    m.weight = s.weight;
    m.constraint_decay_rate_per_s = s.constraint_decay_rate_per_s;
    members_.push_back(m);
    if (s.initial_state.size() != s.plant.num_states() || !s.initial_state.allFinite()) {
      throw std::invalid_argument("members: each initial state must be finite and of the plant's size");
    }
    MemberLoop l{structure_.Loop(s.plant), Eigen::VectorXd(), false};
    l.initial_state = Eigen::VectorXd::Zero(l.loop.num_states());
    l.initial_state.head(s.plant.num_states()) = s.initial_state;
    loops_.push_back(std::move(l));
  }
  Init(start_gains);
}

void GainFormulation::Init(const Vector8d& start_gains) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
  objective_ = &ObjectiveNamed(options_.objective);
  const std::string epigraph = objective_->epigraph_block() ? objective_->epigraph_block() : "";
  for (const std::string& name : FormulationBlockNames(options_)) {
    const ConstraintBlock& block = ConstraintBlockNamed(name);
    if (name == epigraph) {
      if (!block.can_be_epigraph()) throw std::logic_error(name + ": this block's bound cannot be an epigraph variable");
      epigraph_ = static_cast<int>(blocks_.size());
    }
    blocks_.push_back(&block);
  }
  if (!epigraph.empty() && epigraph_ < 0) throw std::logic_error(epigraph + ": the epigraph block is not in the objective's blocks");
  has_slack_ = epigraph_ >= 0;
  if (!start_gains.allFinite()) throw std::invalid_argument("start gains: must be finite");
  if (members_.empty()) throw std::invalid_argument("members: at least one model is needed");
  bool performance = false;
  for (const FormulationMember& m : members_) {
    if (!(m.weight >= 0.0 && m.weight <= 1e3)) throw std::invalid_argument("members: each weight must be in [0, 1000]");
    if (!(m.constraint_decay_rate_per_s >= 0.0 && m.constraint_decay_rate_per_s <= 10.0)) {
      throw std::invalid_argument("members: constraint_decay_rate_per_s must be in [0, 10] 1/s");
    }
    if (!m.initial_deviation.allFinite()) throw std::invalid_argument("members: initial states must be finite");
    // The structure's gains are in one m L^3 (the nominal model's): the
    // fixed 8-state sensitivities use the member's own.
    if (m.plant.normalization_kgm2 != members_.front().plant.normalization_kgm2) {
      throw std::invalid_argument("members: every member's plant must use the nominal model's m L^3");
    }
    performance = performance || m.weight > 0.0;
  }
  if (!performance && has_slack_) {
    throw std::invalid_argument(std::string("members: ") + objective_->name() +
                                " needs a member with a weight above 0");
  }
  // Every member's rows are the same blocks on a loop of the same size
  // (rows_per_member_ of each): a set of plants of one size.
  for (const MemberLoop& l : loops_) {
    if (l.loop.num_states() != loops_.front().loop.num_states()) {
      throw std::invalid_argument("members: every plant must have the same number of states (" +
                                  std::to_string(loops_.front().loop.num_states() ) + " and " +
                                  std::to_string(l.loop.num_states()) + " with the controller)");
    }
  }
  for (const ConstraintBlock* b : blocks_) rows_per_member_ += b->Rows(options_, loops_.front().loop.num_states());
  num_constraints_ = rows_per_member_ * static_cast<int>(members_.size());

  // The start on the structure: its parameters, and the gains they give.
  const Eigen::VectorXd p0 = structure_.Parameters(start_gains);
  start_gains_ = structure_.Gains(p0);
  const int np = num_parameters();
  const double largest = std::max(p0.cwiseAbs().maxCoeff(), 1e-12);
  variable_scale_.resize(np);
  for (int i = 0; i < np; ++i) variable_scale_(i) = std::max(std::abs(p0(i)), 1e-2 * largest);
  const Eigen::VectorXd xs = p0.cwiseQuotient(variable_scale_);
  start_.assign(xs.data(), xs.data() + np);
  const double h = options_.horizon_s / (options_.samples - 1);
  for (const MemberLoop& l : loops_) {
    // Throws where the start's closed loop has no eigendecomposition.
    const ModalAnalysis a = AnalyzeModes(l.loop.e, l.loop.ClosedLoopB(p0));
    const double w_max = a.eigenvalues.imag().cwiseAbs().maxCoeff();
    const double margin = options_.torque_constraint != TorqueConstraint::kSampled
                              ? options_.torque_limit_factor
                              : (w_max * h < 2.0 ? std::cos(0.5 * w_max * h) : 0.5) * options_.torque_limit_factor;
    torque_margin_.push_back(margin);
  }
  objective_scale_ = objective_->ScaleAt(options_, start_gains_);
  if (has_slack_) start_.push_back(TightSlack(p0));
}

double GainFormulation::TightSlack(const Eigen::VectorXd& p) const {
  return objective_->TightSlack(members_, loops_, torque_margin_, options_, p);
}

std::vector<double> GainFormulation::WithTightSlack(const double* x) const {
  std::vector<double> out(x, x + num_variables());
  if (has_slack_) out[num_parameters()] = TightSlack(Parameters(x));
  return out;
}

std::vector<double> GainFormulation::LowerBounds() const {
  std::vector<double> lb(num_variables());
  const double bound = options_.gain_bound * variable_scale_.maxCoeff();
  for (int i = 0; i < num_parameters(); ++i) lb[i] = -bound / variable_scale_(i);
  if (has_slack_) lb[num_parameters()] = objective_->slack_lower();
  return lb;
}

std::vector<double> GainFormulation::UpperBounds() const {
  std::vector<double> ub(num_variables());
  const double bound = options_.gain_bound * variable_scale_.maxCoeff();
  for (int i = 0; i < num_parameters(); ++i) ub[i] = bound / variable_scale_(i);
  if (has_slack_) ub[num_parameters()] = objective_->slack_upper();
  return ub;
}

Eigen::VectorXd GainFormulation::Parameters(const double* x) const {
  return variable_scale_.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, num_parameters()));
}

Vector8d GainFormulation::Gains(const double* x) const { return structure_.Gains(Parameters(x)); }

void GainFormulation::Chain(const double* natural, double* out) const {
  const int np = num_parameters();
  for (int i = 0; i < np; ++i) out[i] = natural[i] * variable_scale_(i);
  if (has_slack_) out[np] = natural[np];
}

double GainFormulation::Objective(const double* x, double* grad) const {
  const Eigen::VectorXd p = Parameters(x);
  const Vector8d g = structure_.Gains(p);
  const ObjectiveInput in{options_, p, g, structure_.gain_map(), has_slack_ ? x[num_parameters()] : 0.0,
                          objective_scale_};
  if (!grad) return objective_->Value(in, nullptr);
  double natural[kMaxBlockColumns];
  const double f = objective_->Value(in, natural);
  Chain(natural, grad);
  return f;
}

void GainFormulation::Evaluate(const double* x, bool gradient, FormulationWorkspace* w) const {
  const int n = num_variables();
  if (static_cast<int>(w->x.size()) == n && std::equal(x, x + n, w->x.begin()) && (w->has_gradient || !gradient)) {
    return;
  }
  ++w->evaluations;
  const int m = num_constraints();
  w->c.assign(m, 0.0);
  w->jac.assign(static_cast<size_t>(m) * n, 0.0);
  w->x.assign(x, x + n);
  w->has_gradient = gradient;
  w->failed = false;
  std::vector<double>& c = w->c;
  std::vector<double>& jac = w->jac;
  const Eigen::VectorXd p = Parameters(x);
  const Vector8d g = structure_.Gains(p);
  const int columns = num_parameters() + 1;  // a block's (p, s)
  // Where the closed loop cannot be evaluated (no eigendecomposition: a
  // defective closed loop; or a torque that overflows: growth beyond
  // exp(709) over the horizon) every row is +1, of the rows' natural size,
  // without gradient, so that the solvers' merit functions see an
  // infeasible point and shorten the step; Ipopt is told directly.
  const auto fail = [&] {
    std::fill(c.begin(), c.end(), 1.0);
    std::fill(jac.begin(), jac.end(), 0.0);
    w->failed = true;
  };
  std::vector<double> block_jac;  // one block's rows in (p, s)
  int row = 0;
  for (size_t mi = 0; mi < members_.size(); ++mi) {
    const FormulationMember& member = members_[mi];
    const MemberLoop& loop = loops_[mi];
    LoopEigen ce;
    try {
      if (loop.design_plant && loop.loop.num_states() == 8) {
        // A structure without states: the 8-state sensitivities (fixed
        // size), d lambda / dp = (d lambda / dg) C_y^T.
        ClosedLoopEigen fixed = ClosedLoopEigenSensitivities(member.plant, g);
        ce.gradients = fixed.gradients * structure_.gain_map().cast<std::complex<double>>();
        ce.analysis = std::move(fixed.analysis);
      } else {
        ce = LoopEigenSensitivities(loop.loop, p);
      }
    } catch (const std::exception&) {
      return fail();
    }
    if (!ce.analysis.eigenvalues.allFinite() || !ce.gradients.allFinite()) return fail();
    const std::vector<int> oscillatory = OscillatoryByFrequency(ce.analysis);
    // A constraint member (w = 0) carries only the blocks that hold on
    // constraint members, to its own bounds; it is in no epigraph.
    const bool constraint_member = member.weight == 0.0;
    for (size_t b = 0; b < blocks_.size(); ++b) {
      const ConstraintBlock& block = *blocks_[b];
      const int rows = block.Rows(options_, loop.loop.num_states());
      if (constraint_member && !block.on_constraint_members()) {
        for (int k = 0; k < rows; ++k) c[row++] = -1.0;
        continue;
      }
      const bool epigraph = static_cast<int>(b) == epigraph_ && !constraint_member;
      const BlockInput in{options_, member, loop, ce, oscillatory, p, epigraph ? &x[num_parameters()] : nullptr,
                          torque_margin_[mi], gradient};
      block_jac.assign(static_cast<size_t>(rows) * columns, 0.0);
      if (!block.Evaluate(in, c.data() + row, gradient ? block_jac.data() : nullptr)) return fail();
      if (gradient) {
        for (int k = 0; k < rows; ++k) {
          Chain(block_jac.data() + static_cast<size_t>(k) * columns, jac.data() + static_cast<size_t>(row + k) * n);
        }
      }
      row += rows;
    }
  }
}

void GainFormulation::Constraints(const double* x, double* c, double* jac, FormulationWorkspace* w) const {
  Evaluate(x, jac != nullptr, w);
  std::copy(w->c.begin(), w->c.end(), c);
  if (jac) std::copy(w->jac.begin(), w->jac.end(), jac);
}

}  // namespace antenna
