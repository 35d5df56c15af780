# Evaluation criteria on time series: weighting filters, spectra, EN 14363 running
# stability, Sperling and EN 12299 ride comfort. Depends on nothing of ours.
raildyn_module(raildyn_criteria
  SOURCES filters.cpp spectrum.cpp running_stability.cpp ride_comfort.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PUBLIC_HEADERS ride_comfort.hpp running_stability.hpp spectrum.hpp)
