// metadata::write_job: a job baked and written in one call writes exactly the images
// csef_job_files / tsef_job_files assemble (read back layer for layer), names the files per
// arm, writes a 3-D TSEF's two OctoMap trees beside it, and writes nothing when it fails.
#include <catch2/catch.hpp>

#include <unistd.h>
#include <filesystem>
#include <string>

#include "csef/fields/presets.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/metadata/job_files.hpp"
#include "csef/metadata/write_job.hpp"

using namespace csef;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const char* name) {
  const fs::path dir =
      fs::temp_directory_path() / ("csef_write_job_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

baker::BakeJob job(const char* kind) {
  baker::BakeJob j;
  j.path = "in-code";
  j.kind = kind;
  j.model = "upper_limb4";
  j.subject.name = "S";
  j.subject.height = 1.75;
  j.arms = {fields::Side::Right, fields::Side::Left};
  j.csef = fields::paper_upper_limb4_csef();
  j.points = {5, 5, 5, 5};
  j.spacing = 0.2;
  j.p0 = {0.0, 0.0, 0.0};
  return j;
}

}  // namespace

TEST_CASE("metadata: write_job writes the images the job bakes, one file per arm") {
  const fs::path dir = scratch("csef");
  baker::BakeOptions o;
  o.quiet = true;
  o.threads = 1;
  const baker::BakeJob j = job("csef");
  auto written = metadata::write_job(j, (dir / "f.h5").string(), o);
  REQUIRE(written.ok());
  auto images = metadata::csef_job_files(j, (dir / "f.h5").string(), o);
  REQUIRE(images.ok());
  REQUIRE(written->size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const metadata::WrittenField& w = (*written)[i];
    CHECK(w.path == (*images)[i].path);
    CHECK(w.path == (dir / (i == 0 ? "f_right.h5" : "f_left.h5")).string());
    CHECK(w.kind == "csef");
    CHECK(w.csef.has_value());
    CHECK_FALSE(w.tsef.has_value());
    CHECK(w.trees.empty());
    auto back = formats::read_field(w.path);
    REQUIRE(back.ok());
    CHECK(back->value.data == (*images)[i].file.value.data);
    REQUIRE(back->gradient.has_value());
    CHECK(back->gradient->data == (*images)[i].file.gradient->data);
  }
  // The job's store_gradient decides, whatever the options say.
  baker::BakeJob no_gradient = j;
  no_gradient.store_gradient = false;
  no_gradient.arms = {fields::Side::Right};
  auto one = metadata::write_job(no_gradient, (dir / "g.h5").string(), o);
  REQUIRE(one.ok());
  CHECK_FALSE(formats::read_field(one->front().path)->gradient.has_value());
  fs::remove_all(dir);
}

TEST_CASE("metadata: write_job writes a 3-D TSEF's OctoMap trees beside it") {
  const fs::path dir = scratch("tsef");
  baker::BakeOptions o;
  o.quiet = true;
  baker::BakeJob j = job("tsef");
  j.arms = {fields::Side::Right};
  auto written = metadata::write_job(j, (dir / "t.h5").string(), o);
  REQUIRE(written.ok());
  const metadata::WrittenField& w = written->front();
  CHECK(w.tsef.has_value());
  CHECK(w.trees ==
        std::vector<std::string>{(dir / "t.ot").string(), (dir / "t.color.ot").string()});
  for (const std::string& t : w.trees) CHECK(fs::file_size(t) > 0);
  j.octomap = false;
  auto bare = metadata::write_job(j, (dir / "u.h5").string(), o);
  REQUIRE(bare.ok());
  CHECK(bare->front().trees.empty());
  CHECK_FALSE(fs::exists(dir / "u.ot"));
  fs::remove_all(dir);
}

TEST_CASE("metadata: write_job fails in one line and writes nothing") {
  const fs::path dir = scratch("bad");
  baker::BakeOptions o;
  o.quiet = true;
  baker::BakeJob j = job("csef");
  auto missing_dir = metadata::write_job(j, (dir / "no" / "f.h5").string(), o);
  REQUIRE_FALSE(missing_dir.ok());
  CHECK(missing_dir.error().find("does not exist") != std::string::npos);
  o.max_memory = 16;  // refused before anything is baked or written
  auto too_big = metadata::write_job(j, (dir / "f.h5").string(), o);
  REQUIRE_FALSE(too_big.ok());
  CHECK(too_big.error().find('\n') == std::string::npos);
  CHECK(fs::is_empty(dir));
  CHECK(metadata::with_suffix("out/x.h5", ".ot") == "out/x.ot");
  CHECK(metadata::with_suffix("out.d/x", ".ot") == "out.d/x.ot");
  fs::remove_all(dir);
}
