#include "pe_rrtstar/config/estimator_config.h"

#include "pe_rrtstar/common/error.h"

namespace pe_rrtstar {

void applyEstimatorConfig(const IniFile& config, EstimatorParameters& parameters, const std::string& section) {
  for (const IniEntry* e : config.section(section)) {
    try {
      parameters.set(e->key, e->value);
    } catch (const InputError& error) {
      throwEntryError(*e, error.what());
    }
  }
  parameters.validate();
}

}  // namespace pe_rrtstar
