# Kind time_domain: a vehicle on its track over time; the stability, curving and ride kinds build on it.
raildyn_module(raildyn_kind_time_domain
  SOURCES time_domain_loader.cpp time_domain_runner.cpp time_domain_writer.cpp en14363_evaluation.cpp en14363_report.cpp time_domain_summary.cpp time_domain_kind.cpp
  DEPENDS raildyn_criteria raildyn_input raildyn_results raildyn_sim raildyn_track raildyn_vehicle raildyn_vehicle_run raildyn_kind_track raildyn_run
  PUBLIC_LIBS fmt::fmt nlohmann_json::nlohmann_json
  PUBLIC_HEADERS en14363_evaluation.hpp en14363_report.hpp time_domain_kind.hpp time_domain_loader.hpp
    time_domain_runner.hpp time_domain_scenario.hpp time_domain_summary.hpp time_domain_writer.hpp)
