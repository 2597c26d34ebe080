# The golden model: Vitis-style kernels and their untimed composition. No floating point in
# their arithmetic (outside the testbenches, only the C simulation's square roots and its
# vector-wide divisions start from a double estimate, then correct it to the exact integer the
# synthesised logic computes).
add_library(erp_hls
  combine_unit/combine_unit.cpp
  compositor/compositor.cpp
  golden/engine.cpp
  golden/golden.cpp
  golden/merge_rows.cpp
  golden/ray_row_sampler.cpp
  golden/ray_row_shader.cpp
  gradient_unit/gradient_unit.cpp
  merge_unit/merge_unit.cpp
  ray_stepper/ray_stepper.cpp
  resampler/resampler.cpp
  sample_gate/sample_gate.cpp
  sampler/sampler.cpp
  shader/shader.cpp
  split_unit/split_unit.cpp
)
target_include_directories(erp_hls PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${ERP_GENERATED_DIR}
                                          ${PROJECT_SOURCE_DIR})
target_link_libraries(erp_hls PRIVATE erp_warnings PkgConfig::HWY)

# C-simulation testbenches, one per kernel (CTest label "golden"): the exit status is the
# verdict. Each runs again under a fresh seed with the label "random" (not part of the default
# run, so CI is reproducible; the seed is printed to replay a failure).
if(ERP_BUILD_TESTS)
  foreach(kernel ray_stepper sampler gradient_unit shader sample_gate compositor resampler merge_unit split_unit combine_unit)
    add_executable(${kernel}_tb ${kernel}/${kernel}_tb.cpp)
    target_link_libraries(${kernel}_tb PRIVATE erp_hls erp_warnings)
    erp_bench_test(${kernel}_tb "golden;unit" ${kernel}_tb)
    set_property(GLOBAL APPEND PROPERTY ERP_UNIT_TESTS ${kernel}_tb)
  endforeach()
endif()
