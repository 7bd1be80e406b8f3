// baker::resolve_job: a job resolved once carries what every stage needs (kind and region as
// enums, one built model, definition and grid per arm), its failures are the bake's
// one-line errors, and a baked field reaches the runtime grid without a file image, value
// for value the grid of its image.
#include <catch2/catch.hpp>

#include <string>

#include "csef/baker/baked_grid.hpp"
#include "csef/baker/resolved_job.hpp"
#include "csef/fields/presets.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/metadata/job_files.hpp"

using namespace csef;

namespace {

baker::BakeJob resolved_test_job(const char* kind) {
  baker::BakeJob j;
  j.path = "in-code";
  j.kind = kind;
  j.model = "upper_limb4";
  j.subject.height = 1.75;
  j.arms = {fields::Side::Right, fields::Side::Left};
  j.csef = fields::paper_upper_limb4_csef();
  j.points = {4, 5, 4, 3};
  j.spacing = 0.25;
  j.p0 = {0.0, 0.0, 0.0};
  return j;
}

}  // namespace

TEST_CASE("resolve_job: kinds by name, and every arm resolved in order") {
  CHECK(baker::field_kind_from_string("csef") == baker::FieldKind::Csef);
  CHECK(baker::field_kind_from_string("tsef") == baker::FieldKind::Tsef);
  CHECK_FALSE(baker::field_kind_from_string("Csef").has_value());
  CHECK(baker::to_string(baker::FieldKind::Tsef) == "tsef");

  auto c = baker::resolve_job(resolved_test_job("csef"));
  REQUIRE(c.ok());
  CHECK(c->kind == baker::FieldKind::Csef);
  CHECK(c->region == fields::RegionKind::Point);
  REQUIRE(c->arms.size() == 2);
  CHECK(c->arms[0].side == fields::Side::Right);
  CHECK(c->arms[1].side == fields::Side::Left);
  CHECK(c->arms[1].grid.node_count() == 4u * 5u * 4u * 3u);
  CHECK_FALSE(c->arms[0].tsef.has_value());
  // The grid spans the arm's own limits.
  const fields::ModelInfo& info = fields::info(c->arms[1].model);
  CHECK(c->arms[1].grid.axes[0].min == info.lower[0]);
  CHECK(c->arms[1].grid.axes[3].max == info.upper[3]);

  auto t = baker::resolve_job(resolved_test_job("tsef"));
  REQUIRE(t.ok());
  CHECK(t->kind == baker::FieldKind::Tsef);
  REQUIRE(t->arms.size() == 2);
  REQUIRE(t->arms[0].tsef.has_value());
  CHECK(t->arms[0].grid.dim() == 3);
}

TEST_CASE("resolve_job: failures are one line with the job's path") {
  baker::BakeJob bad = resolved_test_job("field");
  auto k = baker::resolve_job(bad);
  REQUIRE_FALSE(k.ok());
  CHECK(k.error() == "in-code: unknown field kind 'field' (expected csef or tsef)");
  bad = resolved_test_job("csef");
  bad.model = "nope";
  auto m = baker::resolve_job(bad);
  REQUIRE_FALSE(m.ok());
  CHECK(m.error().rfind("in-code: unknown model 'nope'", 0) == 0);
  bad = resolved_test_job("csef");
  bad.points = {4, 1, 4, 4};
  auto g = baker::resolve_job(bad);
  REQUIRE_FALSE(g.ok());
  CHECK(g.error().rfind("in-code: ", 0) == 0);
  // A resolved job of one kind is not baked as the other.
  auto c = baker::resolve_job(resolved_test_job("csef"));
  REQUIRE(c.ok());
  baker::TsefBakeOptions to;
  to.quiet = true;
  CHECK_FALSE(baker::bake_tsef_job(c.value(), to).ok());
}

TEST_CASE("to_runtime_grid: a baked field's grid equals its file image's") {
  baker::BakeJob j = resolved_test_job("csef");
  j.arms = {fields::Side::Right};
  auto resolved = baker::resolve_job(j);
  REQUIRE(resolved.ok());
  baker::BakeOptions o;
  o.quiet = true;
  o.threads = 1;
  auto bakes = baker::bake_csef_job(resolved.value(), o);
  REQUIRE(bakes.ok());
  auto direct = baker::to_runtime_grid(bakes->front().field);
  REQUIRE(direct.ok());
  auto images = metadata::csef_job_files(resolved.value(), "x.h5", o);
  REQUIRE(images.ok());
  auto via_file = formats::to_runtime_grid(images->front().file);
  REQUIRE(via_file.ok());
  REQUIRE(direct->dim() == 4);
  const double qs[3][4] = {{0.1, 0.2, 0.3, 0.4}, {-0.1, 1.0, -0.5, -1.2}, {1.5, 2.0, 1.0, 0.9}};
  for (const auto& q : qs) {
    double va = -1.0, vb = -2.0, ga[4], gb[4];
    const runtime::Status a = direct->sample(q, &va, ga);
    const runtime::Status b = via_file->sample(q, &vb, gb);
    CHECK(va == vb);
    CHECK(a == b);
    for (int i = 0; i < 4; ++i) CHECK(ga[i] == gb[i]);
  }
}
