cmake_minimum_required(VERSION 3.25)
project(raildyn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RAILDYN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RAILDYN_BUILD_BENCH "Build the benchmark programs" ON)
option(RAILDYN_WERROR "Treat warnings of our own targets as errors (CI sets it)" OFF)

# Warnings for our own targets only (not for the Debian headers).
add_library(raildyn_warnings INTERFACE)
target_compile_options(raildyn_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                  -Wno-sign-conversion)
if(RAILDYN_WERROR)
  target_compile_options(raildyn_warnings INTERFACE -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense
                                               sunmatrixsparse sunlinsolklu sunnonlinsolfixedpoint)
find_package(yaml-cpp REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)  # 0.7 names the target plain yaml-cpp
endif()
find_package(HDF5 1.10 REQUIRED COMPONENTS C CXX)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# One static library per layer folder. raildyn_module records each module's folder and
# the modules it may include (its DEPENDS); tests/layers/check_includes.py reads that
# manifest and fails on an include the module did not declare, so CMake's link list is
# the one statement of which way the dependencies run:
#   damper, wheelrail, track -> vehicle -> scenarios/input -> scenarios/kinds/* -> registry -> cli
#   scenarios/sim, scenarios/criteria, scenarios/results depend on nothing of ours.
set_property(GLOBAL PROPERTY RAILDYN_MODULES "")
function(raildyn_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS;PUBLIC_HEADERS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS} ${ARG_PUBLIC_LIBS} PRIVATE raildyn_warnings ${ARG_PRIVATE_LIBS})
  file(RELATIVE_PATH dir ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  string(REPLACE ";" " " deps "${ARG_DEPENDS}")
  string(REPLACE ";" " " headers "${ARG_PUBLIC_HEADERS}")
  set_property(GLOBAL APPEND PROPERTY RAILDYN_MODULES "${name} ${dir} : ${deps} | ${headers}")
endfunction()

add_subdirectory(damper)
add_subdirectory(wheelrail)
add_subdirectory(track)
add_subdirectory(vehicle)
add_subdirectory(scenarios)

# The module manifest: one line per module, "target folder : declared dependencies | public headers".
get_property(raildyn_modules GLOBAL PROPERTY RAILDYN_MODULES)
list(JOIN raildyn_modules "\n" raildyn_modules_text)
file(WRITE ${PROJECT_BINARY_DIR}/raildyn_modules.txt "${raildyn_modules_text}\n")

if(RAILDYN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(RAILDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
