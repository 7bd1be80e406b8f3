# csef::config: bake configs (INI files, docs/configs.md) read into a baker::BakeJob, and the
# strict text-to-number parsing they share with the tool's arguments. Boost.Program_options
# (its config-file parser) stays private, as does csef::formats (its regular-file check).
csef_add_library(config
  SOURCES src/parse.cpp src/key_spec.cpp src/bake_config.cpp src/text_file.cpp src/program_options_error.cpp
          src/point_columns.cpp
  PUBLIC csef_baker csef_fields csef_runtime
  PRIVATE csef::formats Boost::program_options)
