# libFuzzer targets for the parsers, built with -DCANDELA_FUZZ=ON and Clang
# (scripts/fuzz builds and runs them; README "Sanitizers and fuzzing").
# Every project library is compiled with -fsanitize=fuzzer-no-link for coverage
# feedback (top CMakeLists.txt); the targets link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "CANDELA_FUZZ needs Clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
endif()

function(candela_fuzz_target name)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN} candela_warnings)
  target_compile_definitions(${name}_fuzz PRIVATE CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  add_dependencies(candela_fuzz_targets ${name}_fuzz)
endfunction()

add_custom_target(candela_fuzz_targets)
candela_fuzz_target(scene_loader candela::scenes)
candela_fuzz_target(gltf candela::scenes)
candela_fuzz_target(ies candela::lights)
candela_fuzz_target(eulumdat candela::lights)
candela_fuzz_target(spectrum_csv candela::spectral)
