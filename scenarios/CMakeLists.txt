# The runner, in layers (each folder one module; see raildyn_module in the top-level
# CMakeLists): the simulator, criteria and result files depend on nothing of ours;
# input on the physics; the vehicle-in-time runner on input and the simulator; one
# folder per scenario kind; the registry that lists the kinds; the command line.
# Shipped scenario files live in data/, the plot scripts in plot/.
add_subdirectory(sim)
add_subdirectory(criteria)
add_subdirectory(results)
add_subdirectory(input)
add_subdirectory(vehicle_run)
add_subdirectory(run)

# The scenario kinds are those registry/scenario_kinds.hpp includes (its one list);
# each kind's folder is its module. kinds/track is the `raildyn track` command's
# setup, which the vehicle kinds build on; it is no scenario kind.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS registry/scenario_kinds.hpp)
file(STRINGS registry/scenario_kinds.hpp kind_includes REGEX "^#include \"scenarios/kinds/[a-z_]+/[a-z_]+_kind.hpp\"")
set(RAILDYN_SCENARIO_KINDS "")
foreach(line IN LISTS kind_includes)
  string(REGEX REPLACE "^#include \"scenarios/kinds/([a-z_]+)/.*" "\\1" kind "${line}")
  list(APPEND RAILDYN_SCENARIO_KINDS ${kind})
endforeach()
# (A module may link one defined later: CMake resolves targets at generate time.)
foreach(kind IN LISTS RAILDYN_SCENARIO_KINDS ITEMS track)
  add_subdirectory(kinds/${kind})
endforeach()
list(TRANSFORM RAILDYN_SCENARIO_KINDS PREPEND raildyn_kind_ OUTPUT_VARIABLE RAILDYN_SCENARIO_KIND_TARGETS)
add_subdirectory(registry)

# Everything a scenario run links: the registry and, through it, every kind.
add_library(raildyn_scenarios INTERFACE)
target_link_libraries(raildyn_scenarios INTERFACE raildyn_registry)

add_subdirectory(cli)
