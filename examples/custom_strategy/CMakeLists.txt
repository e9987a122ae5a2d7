# A project of its own that uses the installed BBoE package:
#   cmake -S examples/custom_strategy -B build/example -DCMAKE_PREFIX_PATH=<bboe's install prefix>
cmake_minimum_required(VERSION 3.22)
project(custom_strategy LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(bboe CONFIG REQUIRED)

# Linked in: the program holds BBoE and registers best_few itself.
add_executable(best_few_planner main.cc best_few.cc)
target_link_libraries(best_few_planner PRIVATE bboe::bboe)

# A plug-in for the installed `bboe`: no BBoE library linked, its symbols come from bboe.
add_library(best_few_plugin MODULE plugin.cc best_few.cc)
target_link_libraries(best_few_plugin PRIVATE bboe::plugin_api)
