// What the simulation configs (sim_config.cpp, cocarrying_config.cpp) read alike: the
// config's entries by key (each key once and known, named sections [kind.NAME] checked
// against their keys), typed reads whose errors are one line naming the file, key and value,
// and the keys every scenario shares with one meaning (docs/configs.md, "Simulation configs").
#pragma once

#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "csef/config/key_spec.hpp"
#include "csef/config/parse.hpp"
#include "csef/sim/human_population.hpp"
#include "csef/sim/trial.hpp"
#include "csef/sim/trial_design.hpp"

namespace csef::study {

/// Per section kind of named sections ("subject" for [subject.NAME]): its keys, and the
/// message listing them ("a subject has field, body_mass, ...").
using SectionKeys = std::map<std::string, std::pair<std::set<std::string>, std::string>>;

class SimConfigValues {
 public:
  /// Reads the config at `path` (csef/config/text_file.hpp: a regular file of bounded size).
  /// Every key once; `kind.NAME.key` for a kind of `sections` one of that kind's keys; every
  /// other key one of `keys` or of shared_sim_keys(). Errors name the file and the key.
  /// `specs`: the ranges of the numeric keys (outlives the values), which real(), integer()
  /// and vec() check.
  static Result<SimConfigValues> read(const std::string& path, const std::set<std::string>& keys,
                                      const SectionKeys& sections,
                                      std::span<const config::KeySpec> specs);

  const std::string& path() const noexcept { return path_; }
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// The value of a key that has() (as written).
  const std::string& value(const std::string& key) const { return values_.at(key); }
  /// The NAMEs of the [kind.NAME] sections, in the order they first appear.
  std::vector<std::string> names(const std::string& kind) const;

  /// "<path>: <key> = '<value>': <why>" for a key that has().
  Error bad(const std::string& key, const std::string& why) const;
  /// The range of a numeric key (a spec that refuses every value for a key not in the table).
  const config::KeySpec& spec(const std::string& key) const;
  /// The key, when given, as a number in its range, into `out`.
  std::optional<Error> real(const std::string& key, double& out) const;
  /// The key, when given, as an integer in its range, into `out`.
  template <class Int>
  std::optional<Error> integer(const std::string& key, Int& out) const {
    if (!has(key)) return std::nullopt;
    Result<long long> v = config::check_integer(spec(key), value(key));
    if (!v) return bad(key, v.error());
    out = static_cast<Int>(*v);
    return std::nullopt;
  }
  /// The key, when given, as exactly out.size() comma-separated numbers in its range, into
  /// the Eigen vector `out`.
  template <class Vector>
  std::optional<Error> vec(const std::string& key, Vector& out) const {
    if (!has(key)) return std::nullopt;
    Result<std::vector<double>> v = config::check_real_list(spec(key), value(key));
    if (!v) return bad(key, v.error());
    if (static_cast<long>(v->size()) != out.size())
      return bad(key, "needs " + std::to_string(out.size()) + " comma-separated numbers");
    for (long i = 0; i < out.size(); ++i) out(i) = (*v)[static_cast<std::size_t>(i)];
    return std::nullopt;
  }
  /// The key, when given, as true/false (parse_bool), into `out`.
  std::optional<Error> boolean(const std::string& key, bool& out) const;

 private:
  std::span<const config::KeySpec> specs_;
  std::string path_;
  std::map<std::string, std::string> values_;
  std::vector<std::pair<std::string, std::string>> named_;  // (kind, NAME) in order
};

/// The keys every scenario reads with one meaning: simulation.scenario, grid_points,
/// start_delay, hold_time; [human] the population's keys (stiffness, adaptation_time,
/// reaction_delay, their spreads, swivel, swivel_offset_sd, seed) and damping; [grasp];
/// [robot] translational_stiffness, rotational_stiffness, filter, seed; [plant];
/// ptp.max_hand_speed; csef.step, max_joint_speed.
const std::set<std::string>& shared_sim_keys();

/// The ranges of the shared keys (docs/configs.md, "Simulation configs"), the first rows of
/// sim_config_key_specs() and cocarrying_config_key_specs().
std::vector<config::KeySpec> shared_sim_key_specs();

/// Where the shared keys go: each scenario's options hold the same option structs.
struct SharedSimOptions {
  int& grid_points;                    ///< 0: the bake config's
  double& start_delay;                 ///< s
  double& hold_time;                   ///< s
  sim::HumanArmOptions& human;         ///< damping (Nm s/rad)
  sim::HumanPopulation& population;    ///< the subjects' behaviour distributions, seed
  sim::PlantOptions& plant;            ///< swivel criterion, grasp, substeps, friction
  robot::ImpedanceOptions& impedance;  ///< stiffness (N/m, Nm/rad), filter
  sim::Vector7& robot_seed;            ///< rad
  planner::PtpOptions& ptp;            ///< max hand speed (m/s)
  double& csef_step;                   ///< rad
  double& csef_max_joint_speed;        ///< rad/s
  sim::TrialDesign& design;            ///< timing (motion time s, peak hand speed m/s)
};

/// Reads the shared keys that are given into `to` (the others keep their values).
/// [robot] urdf, urdf_base_link, urdf_tip_link: the arm from a URDF (a path relative to the
/// config), read and checked here, once, into `robot` (make_robot_model builds it in every
/// trial); its joints' effort limits become `impedance`'s torque clamp (docs/robot.md). Absent:
/// both keep their values (the Panda). Errors name the key.
std::optional<Error> read_robot_keys(const SimConfigValues& v, sim::RobotDescription& robot,
                                     robot::ImpedanceOptions& impedance);

std::optional<Error> read_shared_sim_keys(const SimConfigValues& values,
                                          const SharedSimOptions& to);

}  // namespace csef::study
