# Track layout and irregularities (spectra, generation, files, PSD estimates). Eigen only.
raildyn_module(raildyn_track
  SOURCES band.cpp generate.cpp irregularity.cpp irregularity_file.cpp layout.cpp psd.cpp psd_estimate.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PUBLIC_HEADERS band.hpp generate.hpp irregularity.hpp irregularity_file.hpp layout.hpp psd.hpp
    psd_estimate.hpp)
