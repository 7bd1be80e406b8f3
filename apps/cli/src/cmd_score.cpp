// csef score --model upper_limb4 --q a,b,c,d [--subject CONFIG]: a posture checked by hand,
// the discrete RULA score with its parts, and the differentiable surrogate with its gradient.
#include <iomanip>
#include <ostream>

#include "command_line.hpp"
#include "csef/fields/model_limits.hpp"
#include "csef/fields/rula_score.hpp"
#include "csef/fields/rula_surrogate.hpp"

namespace csef::cli {
namespace po = boost::program_options;
namespace {
const char* action_level(int score) {
  if (score <= 2) return "acceptable";
  if (score <= 4) return "investigate further";
  if (score <= 6) return "investigate and change soon";
  return "investigate and change immediately";
}

// The posture, its RULA angles and parts, and the surrogate, as `csef score` prints them.
void print_score(const fields::UpperLimb4& arm, const fields::UpperLimb4::Joints& joints,
                 fields::Side side, const fields::RulaScore& s, const fields::RulaSurrogate& g,
                 std::ostream& out) {
  const auto& a = s.angles;
  out << std::setprecision(6);
  out << "posture   q = (" << joints[0] << ", " << joints[1] << ", " << joints[2] << ", "
      << joints[3] << ") rad, " << (side == fields::Side::Right ? "right" : "left") << " arm, L1 "
      << arm.segments().upper_arm << " m, L2 " << arm.segments().forearm << " m\n";
  out << "angles    upper arm elevation " << a.elevation_deg << " deg, extension "
      << a.extension_deg << " deg, abduction " << a.abduction_deg << " deg; elbow flexion "
      << a.elbow_flexion_deg << " deg; hand lateral offset " << a.hand_lateral_m << " m\n";
  out << "RULA      upper arm " << s.upper_arm << " (position " << s.upper_arm_position
      << (s.abducted ? ", +1 abducted" : "") << "), lower arm " << s.lower_arm
      << (s.across_midline ? " (+1 across the midline)" : "")
      << (s.out_to_side ? " (+1 out to the side)" : "") << ", wrist " << s.wrist << ", twist "
      << s.wrist_twist << "\n";
  out << "          score A " << s.score_a << ", wrist/arm " << s.wrist_arm << ", score B "
      << s.score_b << ", neck/trunk/leg " << s.neck_trunk_leg << ", grand score " << s.score_c
      << " (" << action_level(s.score_c) << ")\n";
  out << "surrogate S = " << g.value << " (upper arm " << g.upper_arm << ", lower arm "
      << g.lower_arm << "), dS/dq = (" << g.gradient[0] << ", " << g.gradient[1] << ", "
      << g.gradient[2] << ", " << g.gradient[3] << ") per rad\n";
}

}  // namespace

int run_score(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()(
      "model,m", po::value<std::string>()->default_value(std::string(fields::UpperLimb4::kName)),
      "kinematic model (one the RULA assessor scores)")(
      "q", po::value<std::string>()->required(), "posture q1,q2,q3,q4 in rad (pi/4 style allowed)")(
      "subject,s", po::value<std::string>(),
      "a bake config whose subject (segments, arm, limits) and [assessor] inputs to use")(
      "arm", po::value<std::string>(), "right or left (default: the subject's first arm)")(
      "allow-outside-limits", "grade a posture outside the joint limits too (with a note)");
  po::positional_options_description pos;
  ParsedCommand p =
      parse_command("score", args, desc, pos, "--q a,b,c,d [--subject CONFIG]", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;
  const std::string model = p.vm["model"].as<std::string>();
  auto rula_model = [](const fields::ModelEntry& e) { return e.rula; };
  const fields::ModelEntry* entry = fields::find_model(model);
  if (!entry || !entry->rula)
    return err << "csef score: --model '" << model << "': RULA scores the "
               << fields::model_names(rula_model) << " model only\n",
           kExitBadInput;
  Result<std::vector<double>> q = parse_real_list(p.vm["q"].as<std::string>());
  if (!q) return err << "csef score: --q: " << q.error() << "\n", kExitBadInput;
  if (static_cast<int>(q->size()) != entry->dof)
    return err << "csef score: --q '" << p.vm["q"].as<std::string>() << "': " << q->size()
               << " angles, " << entry->name << " has " << entry->dof << "\n",
           kExitBadInput;

  BakeConfig config;
  config.model = model;
  config.arms = {fields::Side::Right};
  fields::RulaOptions options;
  if (p.vm.count("subject")) {
    Result<BakeConfig> c = load_bake_config(p.vm["subject"].as<std::string>());
    if (!c) return err << "csef score: " << c.error() << "\n", kExitBadInput;
    if (c->model != model)
      return err << "csef score: " << c->path << ": field.model is " << c->model << ", not "
                 << model << "\n",
             kExitBadInput;
    config = c.value();
    if (config.assessor) options = config.assessor->rula;
  }
  fields::Side side = config.arms.front();
  if (p.vm.count("arm")) {
    const std::string arm = p.vm["arm"].as<std::string>();
    if (arm != "right" && arm != "left")
      return err << "csef score: --arm '" << arm << "': expected right or left\n", kExitBadInput;
    side = arm == "right" ? fields::Side::Right : fields::Side::Left;
  }
  Result<fields::ArmModel> built = baker::arm_model(config, side);
  if (!built) return err << "csef score: " << built.error() << "\n", kExitBadInput;
  // RULA is defined on the upper limb (rula_score.hpp): the registry's rula models are it.
  const fields::UpperLimb4* limb = fields::model_as<fields::UpperLimb4>(built.value());
  if (!limb) return err << "csef score: RULA scores the upper_limb4 model only\n", kExitBadInput;
  const fields::UpperLimb4& arm = *limb;
  const fields::UpperLimb4::Joints joints(q->data());
  // RULA's tables grade any angle; a posture the subject cannot take has no grade to report,
  // unless asked for.
  Result<void> in = fields::check_within_limits(arm.info(), joints, "--q");
  if (!in && !p.vm.count("allow-outside-limits"))
    return err << "csef score: " << in.error() << " (--allow-outside-limits grades it)\n",
           kExitBadInput;
  Result<fields::RulaScore> s = fields::rula_score(arm, joints, options);
  Result<fields::RulaSurrogate> g = fields::rula_surrogate(arm, joints, options);
  if (!s) return err << "csef score: " << s.error() << "\n", kExitBadInput;
  if (!g) return err << "csef score: " << g.error() << "\n", kExitBadInput;
  print_score(arm, joints, side, *s, *g, out);
  if (!in) out << "note      " << in.error() << ": graded anyway (--allow-outside-limits)\n";
  return kExitOk;
}

}  // namespace csef::cli
