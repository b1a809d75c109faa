#pragma once
/// \file
/// Estimator parameters from the [estimator] section of a configuration.

#include "pe_rrtstar/config/ini_file.h"
#include "pe_rrtstar/estimation/estimator_parameters.h"

namespace pe_rrtstar {

/// Sets every key of `section` (default "estimator") on `parameters` by name, then
/// validates them. \throws InputError naming file, line and key of an unknown key or a bad
/// value, or the parameter of a value out of range.
void applyEstimatorConfig(const IniFile& config, EstimatorParameters& parameters,
                          const std::string& section = "estimator");

}  // namespace pe_rrtstar
