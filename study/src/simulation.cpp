#include "csef/study/simulation.hpp"

namespace csef::study {

Result<void> run_simulation(const std::string& config_path, const std::filesystem::path& dir,
                            const SimulationOptions& options, std::ostream& out) {
  // The bimanual co-carrying scenario has its own config and outputs.
  if (is_cocarrying_config(config_path)) {
    Result<CocarryingConfig> config = load_cocarrying_config(config_path);
    if (!config) return make_error(config.error());
    if (options.sensitivity)
      return make_error(config_path + ": the sensitivity sweep runs guidance and drilling configs");
    if (options.trials > 0)
      return make_error(config_path + ": --trials: co-carrying trials are deterministic (no "
                        "seeded variation to repeat); --trials sets drilling's workpieces");
    return run_cocarrying_study(*config, dir, options, out);
  }
  Result<SimConfig> config = load_sim_config(config_path);
  if (!config) return make_error(config.error());
  if (options.trials > 0) {
    if (config->scenario != "drilling")
      return make_error(config_path + ": --trials: guidance trials are deterministic (no seeded "
                        "variation to repeat); --trials sets drilling's workpieces");
    config->workpieces = options.trials;
  }
  if (options.sensitivity) return run_sensitivity_study(*config, dir, options, out);
  return run_single_arm_study(*config, dir, options, out);
}

}  // namespace csef::study
