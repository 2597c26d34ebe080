# The golden model: Vitis-style kernels and their untimed composition. No floating point here
# outside the testbenches.
add_library(erp_hls
  compositor/compositor.cpp
  golden/engine.cpp
  golden/golden.cpp
  ray_stepper/ray_stepper.cpp
  resampler/resampler.cpp
  sampler/sampler.cpp
  shader/shader.cpp
)
target_include_directories(erp_hls PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${ERP_GENERATED_DIR}
                                          ${PROJECT_SOURCE_DIR})
# The HLS pragmas mean nothing to g++; Vitis reads them.
# Loop labels name loops for Vitis directives and reports; g++ sees them as unused labels.
target_compile_options(erp_hls PUBLIC -Wno-unknown-pragmas -Wno-unused-label)
target_link_libraries(erp_hls PRIVATE erp_warnings)

# C-simulation testbenches, one per kernel (CTest label "golden").
if(ERP_BUILD_TESTS)
  foreach(kernel ray_stepper sampler shader compositor resampler)
    add_executable(${kernel}_tb ${kernel}/${kernel}_tb.cpp)
    target_link_libraries(${kernel}_tb PRIVATE erp_hls erp_warnings)
    add_test(NAME ${kernel}_tb COMMAND ${kernel}_tb)
    set_tests_properties(${kernel}_tb PROPERTIES LABELS "golden;unit" PASS_REGULAR_EXPRESSION "PASS"
                                                   FAIL_REGULAR_EXPRESSION "FAIL")
  endforeach()
endif()
