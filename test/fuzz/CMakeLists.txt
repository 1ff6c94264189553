# Fuzz harnesses of the simulator's input edges (docs/fuzzing.md). <harness>_fuzzer.cpp defines
# LLVMFuzzerTestOneInput. Every build links each harness with replay_main.cpp and lets ctest (label fuzz)
# replay test/fuzz/regression/<harness>/ and the project's own files through it; with
# MOBMANIP_BUILD_FUZZERS (clang, see scripts/fuzz.sh) each harness is also linked with libFuzzer as
# fuzz_<harness>.
set(MOBMANIP_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# the seed folders of each harness besides its regression corpus: the project's own files
set(MOBMANIP_FUZZ_SEEDS_world ${PROJECT_SOURCE_DIR}/worlds)
set(MOBMANIP_FUZZ_SEEDS_urdf ${PROJECT_SOURCE_DIR}/urdf)
set(MOBMANIP_FUZZ_SEEDS_mesh ${PROJECT_SOURCE_DIR}/meshes)
set(MOBMANIP_FUZZ_SEEDS_urdf_values "")
set(MOBMANIP_FUZZ_SEEDS_set "")

function(mobmanip_fuzz_target target harness)
  add_executable(${target} ${harness}_fuzzer.cpp fuzz_common.cpp ${ARGN})
  target_link_libraries(${target} PRIVATE mobmanip::sim)
  target_compile_definitions(${target} PRIVATE MOBMANIP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mobmanip_set_warnings(${target})
endfunction()

if(MOBMANIP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOBMANIP_BUILD_FUZZERS needs clang (libFuzzer); scripts/fuzz.sh configures it")
  endif()
  if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
    message(WARNING "MOBMANIP_BUILD_FUZZERS: CMAKE_CXX_FLAGS has no -fsanitize=fuzzer-no-link, so the library "
                    "gives the fuzzers no coverage; scripts/fuzz.sh sets the flags")
  endif()
endif()

foreach(harness world urdf urdf_values mesh set)
  mobmanip_fuzz_target(fuzz_replay_${harness} ${harness} replay_main.cpp)
  add_test(NAME fuzz_regression_${harness}
    COMMAND fuzz_replay_${harness} ${MOBMANIP_FUZZ_SEEDS_${harness}} ${MOBMANIP_FUZZ_DIR}/regression/${harness})
  set_tests_properties(fuzz_regression_${harness} PROPERTIES LABELS fuzz TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${MOBMANIP_FUZZ_DIR}/lsan.supp:print_suppressions=0")
  if(MOBMANIP_BUILD_FUZZERS)
    mobmanip_fuzz_target(fuzz_${harness} ${harness})
    target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
