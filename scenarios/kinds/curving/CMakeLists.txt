# Kind curving: running safety on curves (Y/Q, Delta Q/Q, Prud'homme).
raildyn_module(raildyn_kind_curving
  SOURCES curve_geometry.cpp safety_criteria.cpp curving_loader.cpp curving_runner.cpp curving_summary.cpp curving_writer.cpp curving_kind.cpp
  DEPENDS raildyn_criteria raildyn_input raildyn_results raildyn_track raildyn_vehicle raildyn_vehicle_run raildyn_kind_time_domain raildyn_kind_track raildyn_run
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json
  PUBLIC_HEADERS curving_kind.hpp)
