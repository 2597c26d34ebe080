find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per area; gtest_discover_tests makes each TEST its own CTest entry.
function(erp_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE erp_reference erp_warnings GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 60)
  if(label MATCHES "unit")
    set_property(GLOBAL APPEND PROPERTY ERP_UNIT_TESTS ${name})
  endif()
endfunction()

erp_test(test_plan unit test_plan.cpp)
erp_test(test_filter unit test_filter.cpp)
erp_test(test_volume_io unit test_volume_io.cpp)
target_link_libraries(test_volume_io PRIVATE ZLIB::ZLIB)
erp_test(test_anatomy unit test_anatomy.cpp)
erp_test(test_transfer_function unit test_transfer_function.cpp)
erp_test(test_thread_pool unit test_thread_pool.cpp)
erp_test(test_large_pages unit test_large_pages.cpp)
erp_test(test_render render test_render.cpp)
erp_test(test_quality render test_quality.cpp)
erp_test(test_float_baseline render test_float_baseline.cpp)
target_link_libraries(test_float_baseline PRIVATE OpenImageIO::OpenImageIO)
target_compile_definitions(test_float_baseline PRIVATE ERP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh $<TARGET_FILE:erp>)
add_test(NAME cli_render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_render.sh $<TARGET_FILE:erp>)
add_test(NAME cli_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_report.sh $<TARGET_FILE:erp>)
set_tests_properties(cli_bad_input cli_render PROPERTIES LABELS "cli")
# The README's and docs/' links resolve, and the README's table commands run.
add_test(NAME docs COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR}
                           $<TARGET_FILE:erp>)
set_tests_properties(docs PROPERTIES LABELS "cli;docs")
set_tests_properties(cli_report PROPERTIES LABELS "cli;report")

add_executable(test_golden test_golden.cpp)
target_link_libraries(test_golden PRIVATE erp_host erp_warnings GTest::gtest_main)
gtest_discover_tests(test_golden PROPERTIES LABELS "golden" DISCOVERY_TIMEOUT 60)

add_executable(test_precision test_precision.cpp)
target_link_libraries(test_precision PRIVATE erp_host erp_warnings GTest::gtest_main)
gtest_discover_tests(test_precision PROPERTIES LABELS "golden" DISCOVERY_TIMEOUT 60)

add_test(NAME hls_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_hls_files.sh)
set_tests_properties(hls_files PROPERTIES LABELS "golden")
# One interface convention: each Vitis top's INTERFACE pragmas name exactly its RTL's ports.
add_test(NAME hls_interfaces COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_interfaces.py
                                     ${PROJECT_SOURCE_DIR})
set_tests_properties(hls_interfaces PROPERTIES LABELS "golden;rtl")

add_test(NAME cli_sim COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_sim.sh $<TARGET_FILE:erp>)
set_tests_properties(cli_sim PROPERTIES LABELS "tlm")
add_test(NAME cli_sections COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_sections.sh $<TARGET_FILE:erp>)
set_tests_properties(cli_sections PROPERTIES LABELS "tlm")
add_test(NAME cli_headline COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_headline.sh $<TARGET_FILE:erp>)
set_tests_properties(cli_headline PROPERTIES LABELS "tlm")
add_test(NAME cli_estimate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_estimate.sh $<TARGET_FILE:erp>)
set_tests_properties(cli_estimate PROPERTIES LABELS "estimate")
# A one-node Slurm cluster of its own (scripts/slurm_local.sh, as root): its tasks take both CPUs.
add_test(NAME cli_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_slurm.sh $<TARGET_FILE:erp>)
set_tests_properties(cli_slurm PROPERTIES LABELS "slurm;estimate" PROCESSORS 2 TIMEOUT 900)
if(ERP_BUILD_RTL)
  add_test(NAME cli_cosim COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_cosim.sh $<TARGET_FILE:erp>)
  set_tests_properties(cli_cosim PROPERTIES LABELS "cosim")
  add_test(NAME cli_cosim_array COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_cosim_array.sh
                                        $<TARGET_FILE:erp>)
  set_tests_properties(cli_cosim_array PROPERTIES LABELS "cosim")
  add_test(NAME cli_cosim_headline COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_cosim_headline.sh
                                           $<TARGET_FILE:erp>)
  set_tests_properties(cli_cosim_headline PROPERTIES LABELS "cosim")
endif()

# A unit test over one library: label "unit", and built by the sanitizer tree.
function(erp_unit_test name library)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library} erp_warnings GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)
  set_property(GLOBAL APPEND PROPERTY ERP_UNIT_TESTS ${name})
endfunction()

foreach(test test_register_map test_link_schedule test_ownership test_mailbox test_distributor)
  erp_unit_test(${test} erp_tlm)
endforeach()
# The AXI4-Stream TDATA layouts against beats packed by hand.
erp_unit_test(test_axis_words erp_hls)
erp_unit_test(test_constraints erp_host)
erp_unit_test(test_sections erp_host)
erp_unit_test(test_sram_macros erp_estimate)
target_compile_definitions(test_constraints PRIVATE ERP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The estimate's Yosys flow with a strapped input (pe.sv's ring position), in osu018.
add_executable(test_synthesis test_synthesis.cpp)
target_link_libraries(test_synthesis PRIVATE erp_estimate erp_warnings GTest::gtest_main)
target_compile_definitions(test_synthesis PRIVATE ERP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_synthesis PROPERTIES LABELS "estimate" DISCOVERY_TIMEOUT 60)

# Everything the "unit" label runs, and nothing else: what the sanitizer tree builds.
get_property(unit_tests GLOBAL PROPERTY ERP_UNIT_TESTS)
add_custom_target(unit_tests)
add_dependencies(unit_tests ${unit_tests})
