// The file-metadata schema round trip without the CLI: a BakeJob filled in code is baked
// into file images (metadata::csef_job_files / tsef_job_files), and the definitions rebuilt
// from those images (csef_from_file, arm_from_file, tsef_definition_from_file) equal the
// ones the bake used; the brute-force TSEF agrees with the baked values.
#include <catch2/catch.hpp>

#include <cmath>

#include "csef/fields/presets.hpp"
#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/attributes.hpp"
#include "csef/metadata/csef_file.hpp"
#include "csef/metadata/job_files.hpp"
#include "csef/metadata/tsef_file.hpp"
#include "csef/verify/tsef_brute_force.hpp"

using namespace csef;

namespace {

baker::BakeJob upper_limb_job(const char* kind) {
  baker::BakeJob job;
  job.path = "in-code";
  job.kind = kind;
  job.model = "upper_limb4";
  job.subject.name = "S";
  job.subject.height = 1.62;
  job.subject.side = fields::Side::Left;
  job.arms = {fields::Side::Right, fields::Side::Left};
  job.csef = fields::paper_upper_limb4_csef();
  job.points = {5, 5, 5, 5};
  job.spacing = 0.15;
  job.p0 = {0.1, -0.2, 0.3};
  return job;
}

}  // namespace

TEST_CASE("metadata: a csef job baked in code records what rebuilds its field and arm") {
  baker::BakeJob job = upper_limb_job("csef");
  baker::BakeOptions o;
  o.quiet = true;
  o.threads = 1;
  auto products = metadata::csef_job_files(job, "x.h5", o);
  REQUIRE(products.ok());
  REQUIRE(products->size() == 2);
  CHECK(products->at(0).path == "x_right.h5");
  CHECK(products->at(1).path == "x_left.h5");
  for (const metadata::BakeProduct& p : products.value()) {
    const formats::FieldFile& f = p.file;
    CHECK(metadata::string_attribute(f, metadata::kModel).value() == "upper_limb4");
    CHECK(metadata::string_attribute(f, "arm").value() == fields::to_string(p.side));
    auto field = metadata::csef_from_file(f);
    REQUIRE(field.ok());
    CHECK(field->region.kind == job.csef.region.kind);
    CHECK(field->region.center == job.csef.region.center);
    CHECK(field->weights == job.csef.weights);
    auto arm = metadata::arm_from_file(f);
    REQUIRE(arm.ok());
    fields::Subject s = job.subject;
    s.side = p.side;
    const fields::UpperLimb4 expected = fields::UpperLimb4::from_subject(s).value();
    const auto& got = std::get<fields::UpperLimb4>(arm.value());
    const fields::UpperLimb4::Joints q(0.3, 0.2, -0.1, 0.4);
    CHECK(got.fk(q) == expected.fk(q));
    CHECK(got.info().lower == expected.info().lower);
  }
  // A model that is not sized by the subject records no subject kinematics in a csef file.
  baker::BakeJob planar;
  planar.model = "planar2";
  planar.arms = {fields::Side::Right};
  planar.csef = fields::paper_planar2_csef();
  planar.points = {5, 5};
  auto pp = metadata::csef_job_files(planar, "p.h5", o);
  REQUIRE(pp.ok());
  CHECK(pp->front().file.find_attribute(metadata::kSubjectHeight) == nullptr);
  CHECK(pp->front().file.find_attribute("link_lengths_m") == nullptr);
  // ... and arm_from_file rebuilds it all the same: the registry's fixed model with the
  // file's joint limits.
  auto planar_arm = metadata::arm_from_file(pp->front().file);
  REQUIRE(planar_arm.ok());
  const auto* got = fields::model_as<fields::PlanarArm2>(planar_arm.value());
  REQUIRE(got);
  const fields::PlanarArm2 expected = fields::PlanarArm2::from_subject(planar.subject).value();
  const fields::PlanarArm2::Joints q(0.3, -0.7);
  CHECK(got->fk(q) == expected.fk(q));
  CHECK(got->info().lower == expected.info().lower);
  CHECK(got->info().upper == expected.info().upper);
}

TEST_CASE("metadata: a tsef job baked in code rebuilds its definition, brute force agrees") {
  baker::BakeJob job = upper_limb_job("tsef");
  job.arms = {fields::Side::Left};
  baker::TsefBakeOptions o;
  o.quiet = true;
  o.threads = 1;
  auto products = metadata::tsef_job_files(job, "t.h5", o);
  REQUIRE(products.ok());
  REQUIRE(products->size() == 1);
  const formats::FieldFile& f = products->front().file;
  auto def = metadata::tsef_definition_from_file(f);
  REQUIRE(def.ok());
  auto used = baker::tsef_definition(job, fields::Side::Left);
  REQUIRE(used.ok());
  CHECK(def->p0 == used->p0);
  CHECK(def->penalty == used->penalty);
  CHECK(def->field.region.center == used->field.region.center);
  CHECK(fields::side(def->model) == fields::Side::Left);
  // The grid is the one convention: voxel centres at (k + 1/2) h.
  for (const formats::AxisInfo& a : f.axes)
    CHECK(std::abs(a.axis.min / 0.15 - 0.5 - std::round(a.axis.min / 0.15 - 0.5)) < 1e-9);
  // Reachable voxels: the baked global minimum is no worse than the brute force.
  const formats::Layer* reach = f.find_layer(metadata::kLayerReachable);
  REQUIRE(reach != nullptr);
  int checked = 0;
  for (std::size_t i = 0; i < reach->data.size() && checked < 5; i += 97) {
    if (reach->data[i] == 0.0f) continue;
    fields::TaskVector p(3);
    std::size_t rest = i;
    for (int a = 2; a >= 0; --a) {
      const auto n = static_cast<std::size_t>(f.axes[a].axis.count);
      p[a] = f.axes[a].axis.node(static_cast<int>(rest % n));
      rest /= n;
    }
    const double brute = verify::brute_force_tsef(def.value(), p);
    if (!std::isfinite(brute)) continue;
    CHECK(f.value.data[i] <= brute + 1e-6);  // float32 value, converged brute force
    ++checked;
  }
  CHECK(checked > 0);
}
