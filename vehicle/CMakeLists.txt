# vehicle: bodies, markers, force elements (with their own states), wheelset
# contact from the wheelrail tables, the assembled equations of motion and the
# static equilibrium. Plain parameter structs (no YAML here).
add_library(raildyn_vehicle
  force_elements/spring_damper.cpp
  force_elements/bilinear_damper.cpp
  force_elements/bump_stop.cpp
  force_elements/yaw_damper.cpp
  force_elements/make_element.cpp
  contact_tables.cpp
  contact_table_cache.cpp
  spline_slopes.cpp
  wheelset_contact.cpp
  vehicle_model.cpp
  equilibrium.cpp
  damper_rest_state.cpp
)
target_include_directories(raildyn_vehicle PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(raildyn_vehicle
  PUBLIC raildyn_damper raildyn_wheelrail raildyn_track Eigen3::Eigen
  PRIVATE raildyn_warnings)
