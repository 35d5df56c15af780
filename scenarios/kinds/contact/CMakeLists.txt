# Kind contact (raildyn contact): contact tables and equivalent conicity of a wheelset on a track.
raildyn_module(raildyn_kind_contact
  SOURCES contact_loader.cpp contact_runner.cpp contact_writer.cpp contact_report.cpp contact_summary.cpp contact_kind.cpp
  DEPENDS raildyn_input raildyn_results raildyn_wheelrail raildyn_run
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json
  PUBLIC_HEADERS contact_kind.hpp contact_loader.hpp contact_report.hpp contact_summary.hpp contact_writer.hpp)
