# Kind track (raildyn track): layouts and irregularities; a track's contact table is a contact setup.
raildyn_module(raildyn_kind_track
  SOURCES track_loader.cpp track_runner.cpp track_writer.cpp track_report.cpp
  DEPENDS raildyn_input raildyn_results raildyn_track raildyn_kind_contact
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json
  PUBLIC_HEADERS track_loader.hpp track_report.hpp track_writer.hpp)
