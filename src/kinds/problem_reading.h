#ifndef ANTENNA_KINDS_PROBLEM_READING_H_
#define ANTENNA_KINDS_PROBLEM_READING_H_

// Readers shared by several job kinds' Read functions. They read and check
// types only; ranges are the structs' IsValid (called by each kind).

#include <string>

#include "design/closed_loop.h"
#include "io/yaml_reader.h"
#include "sim/integrator.h"

namespace antenna {

/// The top-level `integrator:` section (optional; defaults if absent).
IntegratorOptions ReadIntegrator(YamlMap& top);
/// 8 numbers (th1..th4 [rad], th1'..th4' [rad/s]).
State ReadState(YamlMap& m, const std::string& key);
/// 8 gains (th1..th4, th1'..th4').
Vector8d ReadGains(YamlMap& m, const std::string& key);
/// An angle in degrees, returned in radians.
double ReadAngleDeg(YamlMap& m, const std::string& key, double fallback_deg);

}  // namespace antenna

#endif  // ANTENNA_KINDS_PROBLEM_READING_H_
