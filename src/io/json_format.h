#ifndef ANTENNA_IO_JSON_FORMAT_H_
#define ANTENNA_IO_JSON_FORMAT_H_

// Numbers into summaries and CSV tables. A non-finite number is never
// written: CsvNumber throws, and RequireFinite checks a whole summary
// before it is written (nlohmann would write NaN as null).

#include <complex>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "model/parameters.h"
#include "sim/integrator.h"

namespace antenna {

nlohmann::json ComplexJson(const std::complex<double>& z);
nlohmann::json MatrixJson(const Eigen::Matrix4d& m);
nlohmann::json VectorJson(const Eigen::Matrix<double, 8, 1>& v);
nlohmann::json StateJson(const State& x);
/// Every model parameter (after defaults and overrides) with its unit in
/// the key, as the problem file's model: section names them, and the
/// variant.
nlohmann::json SystemParametersJson(ModelVariant variant, const SystemParameters& p);
/// The integrator's settings and what it did.
nlohmann::json IntegratorJson(const IntegratorOptions& o, const IntegrationResult& r);

/// "%.12g"; throws std::logic_error for NaN or infinity.
std::string CsvNumber(double v);
/// 17 significant digits: the double itself, read back exactly (tables that
/// antenna merge reads).
std::string CsvExact(double v);

/// Throws std::logic_error naming the first non-finite number's JSON
/// pointer: results must say "absent", never write NaN.
void RequireFinite(const nlohmann::json& j, const std::string& path = "");

}  // namespace antenna

#endif  // ANTENNA_IO_JSON_FORMAT_H_
