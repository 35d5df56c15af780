# Result files: HDF5 written to a temporary name and committed by a rename.
# Depends on nothing of ours.
raildyn_module(raildyn_results
  SOURCES result_file.cpp
  PUBLIC_LIBS hdf5::hdf5
  PRIVATE_LIBS fmt::fmt
  PUBLIC_HEADERS result_file.hpp)
