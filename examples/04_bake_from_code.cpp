// 04 bake_from_code: define a CSEF in C++, bake it on a grid and write the file, without
// the `csef` tool: fields (the definition), baker (the sampling), formats (the file).
//
//   04_bake_from_code OUT.h5
//
// The field is the paper's 2-DoF example (section V-A): Omega is the ball of radius
// epsilon = 0.5 rad around q_opt = (pi/4, -pi/3), weights w = (1, 1), joint limits
// [-pi, pi]. The program reads its file back and checks that it holds what was baked.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "csef/baker/bake_csef.hpp"
#include "csef/baker/grid_spec.hpp"
#include "csef/fields/csef.hpp"
#include "csef/formats/hdf5_io.hpp"

using namespace csef;

int main(int argc, char** argv) {
  if (argc != 2) return std::fprintf(stderr, "usage: 04_bake_from_code OUT.h5\n"), 2;
  const char* path = argv[1];
  constexpr double pi = std::numbers::pi;

  // 1. The definition: a region Omega and the joint weights (paper eq. (4)).
  fields::JointVector q_opt(2), w(2);
  q_opt << pi / 4, -pi / 3;  // rad
  w << 1.0, 1.0;             // dimensionless
  fields::CsefDefinition field;
  field.region = fields::Region::ball(q_opt, 0.5);  // epsilon in weighted rad
  field.weights = w;
  if (Result<void> valid = fields::validate(field); !valid)
    return std::fprintf(stderr, "definition: %s\n", valid.error().c_str()), 1;

  // 2. The grid: 61 x 61 nodes over the joint limits (6 degrees apart).
  fields::JointVector lower(2), upper(2);
  lower << -pi, -pi;
  upper << pi, pi;
  auto grid = baker::make_grid(lower, upper, {61, 61});
  if (!grid) return std::fprintf(stderr, "grid: %s\n", grid.error().c_str()), 1;

  // 3. The bake: f_e and its gradient at every node, on all cores (the result does not
  //    depend on the thread count).
  baker::BakeOptions options;
  options.quiet = true;
  auto baked = baker::bake_csef(field, grid.value(), options);
  if (!baked) return std::fprintf(stderr, "bake: %s\n", baked.error().c_str()), 1;
  std::printf("baked %llu nodes, %llu inside Omega\n",
              static_cast<unsigned long long>(baked->stats.nodes),
              static_cast<unsigned long long>(baked->stats.inside_nodes));

  // 4. The file: axes (CF names and units), the value layer, the gradient layer, and the
  //    metadata a reader needs to know what the field is (docs/formats.md).
  formats::FieldFile file;
  file.kind = "csef";
  file.axes = {{"q1", "rad", "shoulder", grid->axes[0]}, {"q2", "rad", "elbow", grid->axes[1]}};
  file.value = {"value", "rad", "ergonomic field f_e", 1, baked->values};
  file.gradient = formats::Layer{"gradient", "1", "gradient of f_e", 2, baked->gradients};
  file.attributes = {{"model", std::string("planar2")},
                     {"region", std::string("ball")},
                     {"q_opt", std::vector<double>{q_opt[0], q_opt[1]}},
                     {"epsilon", 0.5},
                     {"weights", std::vector<double>{w[0], w[1]}}};
  if (auto written = formats::write_field(path, file); !written)
    return std::fprintf(stderr, "%s\n", written.error().c_str()), 1;

  // 5. Read it back: same node values, and the analytic field at a node agrees.
  auto back = formats::read_field(path);
  if (!back) return std::fprintf(stderr, "%s\n", back.error().c_str()), 1;
  if (back->value.data != baked->values) return std::fprintf(stderr, "values differ\n"), 1;
  const std::size_t node = 40 * 61 + 7;  // any node; row-major, axis 0 slowest
  fields::JointVector q(2);
  q << grid->axes[0].node(40), grid->axes[1].node(7);
  const double exact = fields::evaluate(field, q).value;
  const double stored = back->value.data[node];
  std::printf("wrote %s: node (%d, %d) stores %.6f, analytic f_e %.6f\n", path, 40, 7, stored,
              exact);
  // float32 storage: agreement to float precision of a value of a few rad.
  if (std::abs(stored - exact) > 1e-6 * (1.0 + exact)) return 1;
  std::printf("read back OK\n");
  return 0;
}
