#include "csef/metadata/job_files.hpp"

#include "csef/metadata/csef_file.hpp"
#include "csef/metadata/tsef_file.hpp"

namespace csef::metadata {

std::string arm_output_path(const std::string& path, fields::Side side, bool several) {
  if (!several) return path;
  const std::string suffix = "_" + std::string(fields::to_string(side));
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + suffix;
  return path.substr(0, dot) + suffix + path.substr(dot);
}

Result<std::vector<BakeProduct>> csef_job_files(const baker::ResolvedJob& job,
                                                const std::string& output,
                                                const baker::BakeOptions& options) {
  Result<std::vector<baker::CsefArmBake>> bakes = baker::bake_csef_job(job, options);
  if (!bakes) return make_error(bakes.error());
  std::vector<BakeProduct> products;
  for (baker::CsefArmBake& b : bakes.value()) {
    BakeProduct p;
    p.side = b.side;
    p.path = arm_output_path(output, b.side, job.arms.size() > 1);
    p.stats = b.field.stats;
    p.file = make_csef_file(job.definition, std::move(b));
    products.push_back(std::move(p));
  }
  return products;
}

Result<std::vector<BakeProduct>> csef_job_files(const baker::BakeJob& job,
                                                const std::string& output,
                                                const baker::BakeOptions& options) {
  Result<baker::ResolvedJob> resolved = baker::resolve_job(job);
  if (!resolved) return make_error(resolved.error());
  return csef_job_files(resolved.value(), output, options);
}

Result<std::vector<TsefProduct>> tsef_job_files(const baker::ResolvedJob& job,
                                                const std::string& output,
                                                const baker::TsefBakeOptions& options) {
  Result<std::vector<baker::TsefArmBake>> bakes = baker::bake_tsef_job(job, options);
  if (!bakes) return make_error(bakes.error());
  std::vector<TsefProduct> products;
  for (const baker::TsefArmBake& b : bakes.value()) {
    TsefProduct p;
    p.side = b.side;
    p.path = arm_output_path(output, b.side, job.arms.size() > 1);
    p.stats = b.bake.stats;
    p.file = make_tsef_file(job.definition, b);
    products.push_back(std::move(p));
  }
  return products;
}

Result<std::vector<TsefProduct>> tsef_job_files(const baker::BakeJob& job,
                                                const std::string& output,
                                                const baker::TsefBakeOptions& options) {
  Result<baker::ResolvedJob> resolved = baker::resolve_job(job);
  if (!resolved) return make_error(resolved.error());
  return tsef_job_files(resolved.value(), output, options);
}

}  // namespace csef::metadata
