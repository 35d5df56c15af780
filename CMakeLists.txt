cmake_minimum_required(VERSION 3.25)
project(raildyn VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RAILDYN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RAILDYN_BUILD_BENCH "Build the benchmark programs" ON)

# Warnings for our own targets only (not for the Debian headers).
add_library(raildyn_warnings INTERFACE)
target_compile_options(raildyn_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                  -Wno-sign-conversion)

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

# Modules; dependencies run one way: damper, wheelrail, track -> vehicle -> scenarios.
add_subdirectory(damper)
add_subdirectory(wheelrail)
add_subdirectory(track)
add_subdirectory(vehicle)
add_subdirectory(scenarios)

if(RAILDYN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(RAILDYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
