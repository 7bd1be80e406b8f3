# libFuzzer targets (docs/hardening.md, "Fuzzing"): the HDF5 loader, the OctoMap reader, the
# recording readers, the bake-config parser, the query line parser, and the experiment and simulation config readers. Build in a separate clang build directory:
#   cmake -S . -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
#         -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCSEF_BUILD_FUZZ=ON -DCSEF_BUILD_TESTS=OFF \
#         -DCSEF_BUILD_BENCH=OFF -DCSEF_BUILD_EXAMPLES=OFF
# and run e.g. build/fuzz/fuzz/fuzz_hdf5 -max_total_time=60 fuzz/corpus/hdf5 (.ci/fuzz).
function(csef_add_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # The config readers' inputs sit beside copies of the shipped configs (fuzz_input_file.hpp).
  target_compile_definitions(${name} PRIVATE CSEF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

if(CSEF_BUILD_FORMATS)
  csef_add_fuzzer(fuzz_hdf5 fuzz_hdf5.cpp csef::formats)
  csef_add_fuzzer(fuzz_octomap fuzz_octomap.cpp csef::formats)
endif()
# The recording readers (BVH, OpenSim .mot/.sto) and the mapping to the model's joints.
if(TARGET csef_motion)
  csef_add_fuzzer(fuzz_motion fuzz_motion.cpp csef::motion)
endif()
# The tool's config and argument parsing live in csef::config: no planner, no tool to build.
if(TARGET csef_config)
  csef_add_fuzzer(fuzz_config fuzz_config.cpp csef_config)
  csef_add_fuzzer(fuzz_query fuzz_query.cpp csef_config)
endif()
# The experiment and simulation configs live in csef::study (with the planner and the
# simulation's option types it fills).
if(TARGET csef_study)
  csef_add_fuzzer(fuzz_experiment_config fuzz_experiment_config.cpp csef_study)
endif()
if(TARGET csef_study AND TARGET csef_sim)
  csef_add_fuzzer(fuzz_sim_config fuzz_sim_config.cpp csef_study)
endif()
