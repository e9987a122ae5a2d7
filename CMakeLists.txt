cmake_minimum_required(VERSION 3.22)
project(bboe VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(BBOE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BBOE_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(BBOE_WITH_OMPL "Build the OMPL peers when OMPL is found" ON)
option(BBOE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BBOE_FUZZ "Build the libFuzzer targets (clang; with ASan and UBSan)" OFF)

include(third_party_configs/dependencies.cmake)
include(third_party_configs/bboe_helpers.cmake)

# Includes are spelled from the repository root: "framework/world/world.h".
include_directories(${PROJECT_SOURCE_DIR})

if(BBOE_SANITIZE)
  # vptr is off: CGAL's arrangement (obstacle union area) downcasts its DCEL records from base
  # to derived types by design, which the vptr check reports inside CGAL's own headers.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
if(BBOE_FUZZ)
  # Coverage for libFuzzer in every library; the targets link the fuzzer's main (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
add_compile_options(-Wall -Wextra)
# CGAL asks for this with GCC to keep its exact predicates correct.
add_compile_options(-frounding-math)

if(BBOE_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(framework)
add_subdirectory(systems)
add_subdirectory(strategies)
add_subdirectory(experiments)
# The command line sits above every library it drives: framework, strategies and experiments.
add_subdirectory(cli)
add_subdirectory(tests)
if(BBOE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The one library every executable, test and benchmark links.
add_library(bboe_all INTERFACE)
target_link_libraries(bboe_all INTERFACE bboe_framework bboe_systems bboe_strategies bboe_experiments)
add_library(bboe::bboe ALIAS bboe_all)

add_executable(bboe cli/main.cc)
target_link_libraries(bboe PRIVATE bboe_cli)
