# Fuzzing in CTest: a separate clang build (run_fuzz.sh build), then each fuzzer for a bounded run over the corpus.
# Skipped (exit 77), not failed, where clang++/libFuzzer is missing.
set(CC_FUZZ_DIR ${CMAKE_BINARY_DIR}/fuzz-build)
set(CC_FUZZ_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.sh)
add_test(NAME fuzz_build COMMAND sh ${CC_FUZZ_SCRIPT} ${CMAKE_SOURCE_DIR} ${CC_FUZZ_DIR} build)
set_tests_properties(fuzz_build PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 FIXTURES_SETUP cc_fuzz)
foreach(reader las ascii)
  add_test(NAME fuzz_${reader} COMMAND sh ${CC_FUZZ_SCRIPT} ${CMAKE_SOURCE_DIR} ${CC_FUZZ_DIR} ${reader})
  set_tests_properties(fuzz_${reader} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 FIXTURES_REQUIRED cc_fuzz)
endforeach()
