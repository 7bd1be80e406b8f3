// csef assess RECORDING [--subject CONFIG] [--field FILE] --out DIR: recorded motion (BVH,
// OpenSim .mot/.sto) graded frame by frame, the face of study::assess
// (csef/study/assessment.hpp; docs/motion.md).
#include <filesystem>
#include <ostream>

#include "command_line.hpp"
#include "csef/formats/input_file.hpp"
#include "csef/study/assessment.hpp"

namespace csef::cli {
namespace po = boost::program_options;

int run_assess(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()("recording", po::value<std::string>()->required(), "a .bvh, .mot or .sto file")(
      "subject,s", po::value<std::string>(),
      "a bake config whose subject (segments, arms, limits) and [assessor] inputs to use")(
      "field,f", po::value<std::string>(), "a baked field (.h5) of one of the subject's arms")(
      "arm", po::value<std::string>(), "right, left or both (default: the field's arm, else the subject's)")(
      "joint", po::value<std::vector<std::string>>(),
      "a BVH joint name, KEY=NAME (right_upper_arm, right_forearm, right_hand, left_...); repeatable")(
      "out", po::value<std::string>(), "output folder (default: RECORDING's name + '-assessment')")(
      "no-figures", "write no PNG (no python3 needed)");
  po::positional_options_description pos;
  pos.add("recording", 1);
  ParsedCommand p = parse_command("assess", args, desc, pos,
                                  "RECORDING [--subject CONFIG] [--field FILE.h5] [--out DIR]", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;
  auto fail = [&](const std::string& what) { return err << "csef assess: " << what << "\n", kExitBadInput; };
  study::AssessmentRequest request;
  request.recording = p.vm["recording"].as<std::string>();
  const std::string dir = p.vm.count("out") ? p.vm["out"].as<std::string>()
                                            : std::filesystem::path(request.recording).stem().string() + "-assessment";
  if (Result<void> name = formats::check_output_name("--out", dir, formats::OutputName::Folder); !name)
    return fail(name.error());
  if (p.vm.count("joint"))
    for (const std::string& j : p.vm["joint"].as<std::vector<std::string>>())
      if (Result<void> set = motion::set_joint_name(request.joints, j); !set) return fail("--joint " + set.error());
  if (p.vm.count("subject")) {
    Result<BakeConfig> c = load_bake_config(p.vm["subject"].as<std::string>());
    if (!c) return fail(c.error());
    request.subject = c.value();
  }
  if (p.vm.count("field")) request.field = p.vm["field"].as<std::string>();
  if (p.vm.count("arm")) {
    const std::string arm = p.vm["arm"].as<std::string>();
    if (arm == "both")
      request.arms = {fields::Side::Right, fields::Side::Left};
    else if (std::optional<fields::Side> side = fields::side_from_string(arm))
      request.arms = {*side};
    else
      return fail("--arm '" + arm + "': expected right, left or both");
  }
  Result<study::Assessment> a = study::assess(request);
  if (!a) return fail(a.error());
  if (Result<void> w = study::write_assessment(*a, dir, !p.vm.count("no-figures")); !w) return fail(w.error());
  out << study::assessment_summary(*a) << "\nwrote " << dir << "/: frames.csv, assessment.h5, summary.md"
      << (p.vm.count("no-figures") ? "" : ", timeline.png") << "\n";
  return kExitOk;
}

}  // namespace csef::cli
