# Kind ride: Sperling and EN 12299 comfort of the carbody floor.
raildyn_module(raildyn_kind_ride
  SOURCES ride_loader.cpp ride_runner.cpp ride_summary.cpp ride_writer.cpp ride_kind.cpp
  DEPENDS raildyn_criteria raildyn_input raildyn_results raildyn_track raildyn_vehicle raildyn_vehicle_run raildyn_kind_time_domain raildyn_kind_track raildyn_run
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json
  PUBLIC_HEADERS ride_kind.hpp)
