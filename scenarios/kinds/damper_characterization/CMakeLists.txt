# Kind damper_characterization: EN 13802-style F-v and k'(f), c'(f) tests, and the Maxwell fit.
raildyn_module(raildyn_kind_damper_characterization
  SOURCES characterization_runner.cpp steady_first_harmonic.cpp maxwell_fit.cpp characterization_loader.cpp characterization_report.cpp damper_characterization_kind.cpp
  DEPENDS raildyn_damper raildyn_input raildyn_results raildyn_kind_damper_rig raildyn_run
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json
  PUBLIC_HEADERS characterization_runner.hpp damper_characterization_kind.hpp steady_first_harmonic.hpp)
