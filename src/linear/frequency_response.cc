#include "linear/frequency_response.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

// SLICOT 5.0 ships no C header: the Fortran 77 routine with its calling
// conventions (every argument by pointer, column-major arrays, the hidden
// lengths of the CHARACTER arguments last).
extern "C" void tb05ad_(const char* baleig, const char* inita, const int* n, const int* m, const int* p,
                        const std::complex<double>* freq, double* a, const int* lda, double* b, const int* ldb,
                        double* c, const int* ldc, double* rcond, std::complex<double>* g, const int* ldg,
                        double* evre, double* evim, std::complex<double>* hinvb, const int* ldhinv, int* iwork,
                        double* dwork, const int* ldwork, std::complex<double>* zwork, const int* lzwork,
                        int* info, std::size_t baleig_len, std::size_t inita_len);

namespace antenna {

FrequencyResponse::FrequencyResponse(const StateSpaceSystem& system) : d_(system.d) {
  std::string error;
  if (!system.IsValid(&error)) throw std::invalid_argument(error);
  if (system.num_states() == 0) {
    h_.resize(0, 0);
    b_.resize(0, system.num_inputs());
    c_.resize(system.num_outputs(), 0);
    return;
  }
  // The Hessenberg form once (Eigen's Householder reduction); TB05AD is
  // then called with INITA = 'H' at every frequency.
  const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hess(system.a);
  const Eigen::MatrixXd q = hess.matrixQ();
  h_ = hess.matrixH();
  b_ = q.transpose() * system.b;
  c_ = system.c * q;
}

Eigen::MatrixXcd FrequencyResponse::At(double omega_rad_s) const {
  const int n = static_cast<int>(h_.rows()), m = static_cast<int>(b_.cols()), p = static_cast<int>(c_.rows());
  Eigen::MatrixXcd g = d_.cast<std::complex<double>>();
  if (n == 0 || m == 0 || p == 0) return g;
  // TB05AD takes its arrays as writable; with INITA = 'H' it reads A, B, C
  // only, but copies keep this call free of shared state.
  Eigen::MatrixXd a = h_, b = b_, c = c_;
  Eigen::MatrixXcd gk(p, m), hinvb(n, m);
  std::vector<int> iwork(static_cast<size_t>(n));
  const int ldwork = 2 * n;
  std::vector<double> dwork(static_cast<size_t>(ldwork)), evre(static_cast<size_t>(n)), evim(static_cast<size_t>(n));
  const int lzwork = n * (n + 2);
  std::vector<std::complex<double>> zwork(static_cast<size_t>(lzwork));
  const std::complex<double> freq(0.0, omega_rad_s);
  double rcond = 0.0;
  int info = 0;
  const int lda = n, ldb = n, ldc = p, ldg = p, ldh = n;
  tb05ad_("N", "H", &n, &m, &p, &freq, a.data(), &lda, b.data(), &ldb, c.data(), &ldc, &rcond, gk.data(), &ldg,
          evre.data(), evim.data(), hinvb.data(), &ldh, iwork.data(), dwork.data(), &ldwork, zwork.data(), &lzwork,
          &info, 1, 1);
  if (info == 2) {
    throw std::domain_error("frequency response: j" + std::to_string(omega_rad_s) +
                            " rad/s is an eigenvalue of A to working precision");
  }
  if (info != 0) throw std::logic_error("frequency response: TB05AD INFO = " + std::to_string(info));
  return g + gk;
}

}  // namespace antenna
