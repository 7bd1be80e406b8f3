// csef verify FILE: options, verify::verify_file (which picks the verifier), printing.
#include <iomanip>
#include <ostream>
#include <sstream>
#include <vector>

#include "command_line.hpp"
#include "csef/baker/grid_spec.hpp"
#include "csef/formats/field_file.hpp"
#include "csef/verify/verify_file.hpp"

namespace csef::cli {
namespace po = boost::program_options;
using namespace csef::verify;
namespace {

void print(std::ostream& out, const char* label, const ErrorStats& s) {
  out << label << ": " << s.count << " points, value error max " << s.max_abs << " mean "
      << s.mean_abs << " rad; gradient angle error max " << s.max_angle_deg << " mean "
      << s.mean_angle_deg << " p99 " << s.p99_angle_deg << " deg (" << s.angle_count
      << " points with a defined gradient)\n";
}

// Each verifier's report as `csef verify` prints it; the exit code.
int print_tsef(const std::string& path, const FileVerifyReport& v, bool lossy, std::ostream& out) {
  const TsefVerifyReport* r = &v.tsef;
  const TsefVerifyOptions& to = v.tsef_options;
  out << "verify " << path
      << " against a brute-force ergonomic IK (dense joint sampling, "
         "Newton projection, nullspace descent)\n"
      << "  " << r->voxels << " random reachable voxels: baked above brute force by at most "
      << r->max_above << " rad, below by at most " << r->max_below
      << " rad; brute force found no "
      << "solution at " << r->brute_missed << "\n"
      << "  stored q*: max |FK(q*) - p| " << r->max_fk_error << " m, max joint-limit excess "
      << r->max_limit_excess << " rad, max |F_e - f_e(q*)| " << r->max_qstar_mismatch << " rad\n"
      << "  tolerance " << to.tolerance << " rad";
  if (lossy) out << ", on the values plus the lossy file's quantize_error " << to.quantize_error;
  out << "\n" << (r->passed ? "PASS" : "FAIL") << "\n";
  return r->passed ? kExitOk : kExitCheckFailed;
}

int print_assessor(const std::string& path, const formats::FieldFile& file,
                   const FileVerifyReport& v, bool lossy, std::ostream& out) {
  const RegionVerifyReport* r = &v.assessor;
  const RegionVerifyOptions& ro = v.assessor_options;
  const LipschitzReport& l = r->lipschitz;
  std::vector<double> qa(file.axes.size()), qb(file.axes.size());
  baker::GridSpec g;
  for (const auto& a : file.axes) g.axes.push_back(a.axis);
  g.node(l.worst_a, qa.data());
  g.node(l.worst_b, qb.data());
  const auto point = [](const std::vector<double>& q) {
    std::ostringstream s;
    s << std::setprecision(4) << "(";
    for (std::size_t k = 0; k < q.size(); ++k) s << (k ? ", " : "") << q[k];
    return s.str() + ")";
  };
  out << "verify " << path << " against a brute-force distance to the assessor's region\n"
      << "  the sampled region S: inside nodes and " << r->crossings
      << " edge crossings of the surrogate; " << r->nodes
      << " random nodes against the exhaustive distance to S: max error " << r->set_max_abs
      << " rad, " << r->set_mismatch << " beyond float rounding, " << r->above_inside_nodes
      << " above the distance to the inside nodes, " << r->inside_mismatch
      << " inside Omega not zero\n"
      << "  Lipschitz (weighted, node pairs within two cells): " << l.violations << " of "
      << l.pairs << " pairs violate; worst |f(x) - f(y)| - |x - y| = " << l.max_excess
      << " rad at x = " << point(qa) << ", y = " << point(qb) << " (|x - y| " << l.worst_distance
      << ")\n"
      << "  reference: the region re-sampled " << ro.refine << "x finer, " << r->boundary_points
      << " crossings, exhaustive search: above by at most " << r->max_above << " rad, below by "
      << r->max_below << " rad, mean |error| " << r->mean_abs << " rad\n";
  if (ro.tolerance >= 0)
    out << "  tolerance " << ro.tolerance << " rad (given)\n";
  else
    out << "  bounds: above " << r->bound_above << " rad (reference crossings to S), below "
        << r->bound_below << " rad (crossing shift on its edge; a priori <= " << r->a_max
        << ", cell diagonal " << r->delta << ")\n";
  if (lossy)
    out << "  every check allows the lossy file's quantize_error " << ro.quantize_error
        << " rad on each stored value\n";
  out << (r->passed ? "PASS" : "FAIL") << "\n";
  return r->passed ? kExitOk : kExitCheckFailed;
}

int print_csef(const std::string& path, const FileVerifyReport& v, bool lossy, std::ostream& out) {
  const VerifyReport& r = v.csef;
  out << "verify " << path << " against the analytic CSEF from its metadata\n";
  print(out, "  random points ", r.random_points);
  print(out, "  cell midpoints", r.cell_midpoints);
  out << "  tolerance " << r.tolerance << " rad (default bound " << r.bound;
  if (lossy) out << ", of which the lossy file's quantize_error " << v.quantize_error;
  out << ")\n";
  out << (r.passed ? "PASS" : "FAIL") << "\n";
  return r.passed ? kExitOk : kExitCheckFailed;
}

}  // namespace

int run_verify(const Args& args, std::ostream& out, std::ostream& err) {
  po::options_description desc("options");
  desc.add_options()("file", po::value<std::string>()->required(), "baked field (.h5)")(
      "samples,n", po::value<std::string>()->default_value("20000"),
      "random points (and as many random cell midpoints); a TSEF: random reachable voxels "
      "(default 60)")(
      "tolerance,t", po::value<std::string>(),
      "max |value error| (rad); default: half the weighted cell diagonal + float rounding "
      "(assessor fields: the bounds derived in docs/distance_transform.md)")(
      "seed", po::value<std::string>()->default_value("1"), "random seed");
  po::positional_options_description pos;
  pos.add("file", 1);
  ParsedCommand p = parse_command("verify", args, desc, pos, "FILE.h5 [options]", out, err);
  if (p.help) return kExitOk;
  if (!p.ok) return kExitBadInput;

  FileVerifyOptions options;
  Result<long long> n = parse_integer(p.vm["samples"].as<std::string>(), 1, 1'000'000'000);
  if (!n) return err << "csef verify: --samples: " << n.error() << "\n", kExitBadInput;
  options.samples = static_cast<std::uint64_t>(n.value());
  if (!p.vm["samples"].defaulted()) options.tsef_voxels = options.samples;
  Result<long long> seed = parse_integer(p.vm["seed"].as<std::string>(), 0, 1ll << 62);
  if (!seed) return err << "csef verify: --seed: " << seed.error() << "\n", kExitBadInput;
  options.seed = static_cast<std::uint64_t>(seed.value());
  if (p.vm.count("tolerance")) {
    Result<double> t = parse_real(p.vm["tolerance"].as<std::string>());
    if (!t || t.value() < 0.0)
      return err << "csef verify: --tolerance: "
                 << (t ? "'" + p.vm["tolerance"].as<std::string>() + "' must be >= 0" : t.error())
                 << "\n",
             kExitBadInput;
    options.tolerance = t.value();
  }

  const std::string path = p.vm["file"].as<std::string>();
  Result<formats::FieldFile> file = load_field(path);
  if (!file) return err << "csef verify: " << file.error() << "\n", kExitBadInput;
  Result<FileVerifyReport> checked = verify_file(file.value(), options);
  if (!checked)
    return err << "csef verify: " << path << ": " << checked.error() << "\n", kExitBadInput;
  const FileVerifyReport& v = checked.value();
  const bool lossy = v.quantize_error != 0.0;
  out << std::setprecision(4);
  if (v.verifier == FileVerifier::Tsef) return print_tsef(path, v, lossy, out);
  if (v.verifier == FileVerifier::Assessor) return print_assessor(path, *file, v, lossy, out);
  return print_csef(path, v, lossy, out);
}

}  // namespace csef::cli