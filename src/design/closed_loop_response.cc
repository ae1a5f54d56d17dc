#include "design/closed_loop_response.h"

#include <stdexcept>
#include <string>

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace antenna {
namespace {

template <int N>
TorqueSamples LoopTorqueAtSize(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p, const Eigen::VectorXd& x0,
                               double horizon, int samples, bool with_gradient) {
  using Mat = Eigen::Matrix<double, N, N>;
  using Vec = Eigen::Matrix<double, N, 1>;
  constexpr int N2 = N == Eigen::Dynamic ? Eigen::Dynamic : 2 * N;
  using Block = Eigen::Matrix<double, N2, N2>;
  const int n = loop.num_states(), np = loop.num_parameters();
  TorqueSamples out;
  const double h = horizon / (samples - 1);
  const double s = loop.scale;
  const Eigen::PartialPivLU<Mat> e(Mat(loop.e));
  const Mat a_cl = e.solve(Mat(loop.ClosedLoopB(p)));
  const Mat phi = (a_cl * h).exp();
  const Vec d = e.solve(Vec(loop.b));
  const Eigen::Matrix<double, 1, N> pm = loop.MeasuredGains(p);  // u = -s pm x
  std::vector<Mat> dphi;
  if (with_gradient) {
    for (int l = 0; l < np; ++l) {
      Block block = Block::Zero(2 * n, 2 * n);
      block.topLeftCorner(n, n) = a_cl;
      block.bottomRightCorner(n, n) = a_cl;
      block.topRightCorner(n, n) = (-s * d) * loop.m.row(l);  // E_l = -s d M_l
      dphi.push_back((block * h).exp().topRightCorner(n, n));
    }
  }
  Vec x = x0;
  Eigen::Matrix<double, N, Eigen::Dynamic> dx = Eigen::Matrix<double, N, Eigen::Dynamic>::Zero(n, np);  // column l: dx/dp_l
  for (int i = 0; i < samples; ++i) {
    out.t.push_back(h * i);
    out.torque_Nm.push_back(-s * pm.dot(x));
    if (with_gradient) out.gradient.push_back(-s * (loop.m * x).transpose() - s * pm * dx);
    if (i + 1 == samples) break;
    if (with_gradient) {
      Eigen::Matrix<double, N, Eigen::Dynamic> next = phi * dx;
      for (int l = 0; l < np; ++l) next.col(l) += dphi[static_cast<size_t>(l)] * x;
      dx = next;
    }
    x = phi * x;
  }
  return out;
}

}  // namespace

TorqueSamples LoopTorque(const OutputFeedbackLoop& loop, const Eigen::VectorXd& p, const Eigen::VectorXd& x0,
                         double horizon, int samples, bool with_gradient) {
  std::string error;
  if (!loop.IsValid(&error)) throw std::invalid_argument(error);
  if (p.size() != loop.num_parameters() || x0.size() != loop.num_states()) {
    throw std::invalid_argument("LoopTorque: p and x0 must match the loop's parameters and states");
  }
  if (samples < 2 || !(horizon > 0.0)) throw std::invalid_argument("LoopTorque: 2 samples or more over a positive horizon");
  if (loop.num_states() == 8) return LoopTorqueAtSize<8>(loop, p, x0, horizon, samples, with_gradient);
  return LoopTorqueAtSize<Eigen::Dynamic>(loop, p, x0, horizon, samples, with_gradient);
}

TorqueSamples ClosedLoopTorque(const DesignPlant& plant, const Vector8d& g, const Vector8d& z0, double horizon,
                               int samples, bool with_gradient) {
  return LoopTorque(plant.StateFeedbackLoop(), g, z0, horizon, samples, with_gradient);
}

}  // namespace antenna
