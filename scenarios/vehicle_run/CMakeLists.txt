# A vehicle in time: the vehicle model as a first-order system for the simulator,
# and the vehicle part of a scenario's input.
raildyn_module(raildyn_vehicle_run
  SOURCES vehicle_system.cpp vehicle_input.cpp
  DEPENDS raildyn_input raildyn_sim raildyn_vehicle
  PUBLIC_HEADERS vehicle_input.hpp vehicle_system.hpp)
