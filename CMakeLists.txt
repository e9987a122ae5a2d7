cmake_minimum_required(VERSION 3.22)
project(bboe VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module and plug-ins are shared objects built from these libraries. Nothing of ours
# is meant to be interposed, so calls within a library stay inlinable as without -fPIC.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(BBOE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BBOE_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(BBOE_WITH_OMPL "Build the OMPL peers when OMPL is found" ON)
option(BBOE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BBOE_FUZZ "Build the libFuzzer targets (clang; with ASan and UBSan)" OFF)
option(BBOE_SANITIZE_THREAD "Build with ThreadSanitizer (clang; TBB's headers uninstrumented, docs/sanitizers.md)" OFF)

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
if(BBOE_SANITIZE_THREAD)
  # Debian's TBB library is not built with TSan; its headers are left out too, so that TSan sees
  # neither half of TBB's synchronisation (parallelFor states the ordering our code relies on).
  add_compile_options(-fsanitize=thread -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/third_party_configs/tsan_ignorelist.txt)
  add_link_options(-fsanitize=thread)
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
add_subdirectory(api)
# The command line sits above every library it drives: framework, strategies and experiments.
add_subdirectory(cli)
add_subdirectory(tests)
# Not under sanitizers: /usr/bin/python3 would have to preload their runtimes.
if(NOT BBOE_SANITIZE AND NOT BBOE_SANITIZE_THREAD AND NOT BBOE_FUZZ)
  add_subdirectory(python)
endif()
if(BBOE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(BBOE_SANITIZE_THREAD AND BBOE_BUILD_TESTS)
  add_subdirectory(tests/tsan)
endif()

# The installed library, bboe::bboe (third_party_configs/bboe_package.cmake): the facade and
# every layer below it. The executable is `bboe`, so the library target is bboe_library.
add_library(bboe_library INTERFACE)
target_link_libraries(bboe_library INTERFACE bboe_api bboe_framework bboe_systems bboe_strategies)
target_include_directories(bboe_library INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
set_target_properties(bboe_library PROPERTIES EXPORT_NAME bboe)
add_library(bboe::bboe ALIAS bboe_library)

add_executable(bboe cli/main.cc)
# A plug-in (bboe --plugin) takes every BBoE symbol from the executable: it exports them, and
# holds the whole public libraries, not only what the CLI itself calls.
set_target_properties(bboe PROPERTIES ENABLE_EXPORTS ON)
target_link_libraries(bboe PRIVATE bboe_cli)
set(bboe_whole_archives bboe_api bboe_strategies bboe_planning bboe_bundle bboe_scenario bboe_solution bboe_validation
    bboe_world bboe_systems bboe_steering bboe_smoothing bboe_drawing)
if(BBOE_HAVE_OMPL)
  list(APPEND bboe_whole_archives bboe_ompl_planners)
endif()
list(TRANSFORM bboe_whole_archives REPLACE "(.+)" "$<TARGET_FILE:\\1>" OUTPUT_VARIABLE bboe_whole_archive_files)
target_link_options(bboe PRIVATE "LINKER:--whole-archive" ${bboe_whole_archive_files} "LINKER:--no-whole-archive")

include(third_party_configs/bboe_package.cmake)
