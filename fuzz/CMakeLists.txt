# libFuzzer targets (LEGIK_FUZZ=ON, clang): the loaders on arbitrary text. Each target aborts
# when a model that loads has non-finite kinematics or a loader fails other than by the
# documented one-line error; ASan and UBSan abort on memory errors and undefined behaviour.
# Run by scripts/fuzz.sh (seed corpus: the repo's robots plus fuzz/seeds/).
add_library(legik_fuzz_checks STATIC finite_kinematics.cpp)
target_link_libraries(legik_fuzz_checks PUBLIC legik::core)

foreach(target urdf_fuzzer robot_description_fuzzer terrain_file_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE legik_fuzz_checks legik::urdf)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_compile_definitions(robot_description_fuzzer PRIVATE LEGIK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
