#ifndef ANTENNA_IO_SUMMARY_JSON_H_
#define ANTENNA_IO_SUMMARY_JSON_H_

// Job results as summary.json objects and CSV tables (keys: README).

#include <string>

#include <nlohmann/json.hpp>

#include "jobs/design_job.h"
#include "jobs/identify_job.h"
#include "jobs/maneuver_job.h"
#include "jobs/modes_job.h"
#include "jobs/response_job.h"

namespace antenna {

nlohmann::json ToJson(const IdentifyJobResult& result);
nlohmann::json ToJson(const ModesJobResult& result);

nlohmann::json ToJson(const ManeuverJobResult& result, const IntegratorOptions& integrator);
nlohmann::json ToJson(const ResponseJobResult& result, const IntegratorOptions& integrator);

nlohmann::json ToJson(const DesignJobResult& result);
/// Closed-loop time histories of the verification: linear and nonlinear.
std::string DesignCsv(const DesignJobResult& result);

/// Time histories: t, states, torque, energies, rigid pitch, G_FORCES loads.
std::string ManeuverCsv(const ManeuverJobResult& result);
/// Time histories: t, state deviations, torque, energy, dish angle.
std::string ResponseCsv(const ResponseJobResult& result);

/// One row per eigenvalue: index, re, im, mode, omega, damping ratio.
std::string EigenvaluesCsv(const ModesJobResult& result);
/// One row per identification root.
std::string RootsCsv(const IdentifyJobResult& result);
/// The table of section 2.2.
std::string TipCasesCsv(const IdentifyJobResult& result);

}  // namespace antenna

#endif  // ANTENNA_IO_SUMMARY_JSON_H_
