# Verilator benches of the kernels' SystemVerilog (hls/rtl/) and of their Yosys netlists, bit
# for bit against the golden kernels. Each kernel is verilated once per variant.
find_package(verilator REQUIRED HINTS /usr/share/verilator)
find_program(YOSYS_PROGRAM yosys REQUIRED)
set(ERP_FORMATS_SV ${ERP_GENERATED_DIR}/erp/erp_formats_pkg.sv)
set(ERP_RTL_KERNELS compositor resampler)

function(erp_rtl_bench kernel variant top sources extra_args)
  set(bench ${kernel}_${variant}_tb)
  add_executable(${bench} ${kernel}_rtl_tb.cpp)
  target_compile_definitions(${bench} PRIVATE MODEL=V${top} MODEL_HEADER="V${top}.h"
                                              BENCH_NAME="${kernel}_${variant}")
  target_link_libraries(${bench} PRIVATE erp_hls)
  target_include_directories(${bench} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The Verilated C++ is generated; our warnings flags stay on our own sources only.
  verilate(${bench} SOURCES ${sources} TOP_MODULE ${top} PREFIX V${top} TRACE
           VERILATOR_ARGS --no-timing -O3 ${extra_args})
  add_test(NAME ${bench} COMMAND ${bench})
  set_tests_properties(${bench} PROPERTIES LABELS "rtl" PASS_REGULAR_EXPRESSION "PASS"
                                           FAIL_REGULAR_EXPRESSION "FAIL")
endfunction()

# The sampler's slice buffer is memory that generic synthesis would flatten into flip-flops;
# its RTL bench runs, its netlist waits for a memory-mapping flow.
erp_rtl_bench(sampler rtl sampler "${ERP_FORMATS_SV};${PROJECT_SOURCE_DIR}/hls/rtl/sampler.sv" "-Wall")
erp_rtl_bench(shader rtl shader "${ERP_FORMATS_SV};${PROJECT_SOURCE_DIR}/hls/rtl/shader.sv" "-Wall")
erp_rtl_bench(ray_stepper rtl ray_stepper
              "${ERP_FORMATS_SV};${PROJECT_SOURCE_DIR}/hls/rtl/ray_stepper.sv" "-Wall")

foreach(kernel ${ERP_RTL_KERNELS})
  set(source ${PROJECT_SOURCE_DIR}/hls/rtl/${kernel}.sv)
  erp_rtl_bench(${kernel} rtl ${kernel} "${ERP_FORMATS_SV};${source}" "-Wall")

  # verilate() reads the netlist at configure time, so Yosys runs now.
  set(netlist ${CMAKE_CURRENT_BINARY_DIR}/${kernel}_netlist.v)
  set(PACKAGE ${ERP_FORMATS_SV})
  set(SOURCE ${source})
  set(KERNEL ${kernel})
  set(NETLIST ${netlist})
  set(STAT ${CMAKE_CURRENT_BINARY_DIR}/${kernel}_cells.txt)
  configure_file(${PROJECT_SOURCE_DIR}/constraints/yosys/synth.ys.in
                 ${CMAKE_CURRENT_BINARY_DIR}/synth_${kernel}.ys @ONLY)
  execute_process(COMMAND ${YOSYS_PROGRAM} -q -l ${CMAKE_CURRENT_BINARY_DIR}/synth_${kernel}.log
                          -s ${CMAKE_CURRENT_BINARY_DIR}/synth_${kernel}.ys
                  RESULT_VARIABLE yosys_status)
  if(NOT yosys_status EQUAL 0)
    message(FATAL_ERROR "Yosys failed on ${kernel}: see ${CMAKE_CURRENT_BINARY_DIR}/synth_${kernel}.log")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source}
                                                                 ${PROJECT_SOURCE_DIR}/constraints/yosys/synth.ys.in)
  # Yosys writes plain gate-level Verilog; its generated names are not ours to lint.
  erp_rtl_bench(${kernel} netlist ${kernel}_netlist "${netlist}" "-Wno-fatal;-Wno-lint;-Wno-style")
endforeach()
