# csef::metadata: the file-metadata schema between the bake and the file (attribute names next
# to the HDF5 schema of csef::formats): a baker::BakeJob's bakes to file images, and the
# definitions (CSEF, TSEF, model, RULA options) rebuilt from a file's attributes.
csef_add_library(metadata
  SOURCES src/attributes.cpp src/csef_file.cpp src/tsef_file.cpp src/job_files.cpp
          src/write_job.cpp src/file_check.cpp src/value_bounds.cpp src/product_files.cpp
          src/peak_memory.cpp src/field_summary.cpp src/field_slice.cpp
  PUBLIC csef_formats csef_baker csef_fields csef_runtime)
