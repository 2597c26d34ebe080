# libFuzzer harnesses of the loaders (clang, the "fuzz" preset): each runs as a CTest with the
# label "fuzz" (tests/fuzz/run_fuzz.sh). The libraries they load with are instrumented for
# coverage and built with AddressSanitizer and UndefinedBehaviorSanitizer (top-level CMake).
add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE erp_reference erp_warnings)
foreach(harness nrrd nifti raw transfer_function constraints)
  add_executable(fuzz_${harness} fuzz_${harness}.cpp)
  target_include_directories(fuzz_${harness} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${harness} PRIVATE erp_host erp_warnings)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_${harness}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${harness}>
                   $<TARGET_FILE:fuzz_seeds> ${harness} ${PROJECT_SOURCE_DIR})
  set_tests_properties(fuzz_${harness} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
