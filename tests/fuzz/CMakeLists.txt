# libFuzzer targets for every parser of user files (fuzz preset: clang-14, ASan, UBSan).
# scripts/fuzz SECONDS builds and runs them over corpora seeded from the shipped files.
foreach(target scenario model manifest solution bundle)
  add_executable(fuzz_${target} fuzz_${target}.cc)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE BBOE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(fuzz_scenario PRIVATE bboe_scenario bboe_systems)
target_link_libraries(fuzz_model PRIVATE bboe_systems)
target_link_libraries(fuzz_manifest PRIVATE bboe_experiments)
target_link_libraries(fuzz_solution PRIVATE bboe_solution nlohmann_json::nlohmann_json)
target_link_libraries(fuzz_bundle PRIVATE bboe_bundle)
