# Verilator benches of the kernels' SystemVerilog (hls/rtl/) and of their Yosys netlists, bit
# for bit against the golden kernels. Each kernel is verilated once per variant.
find_package(verilator REQUIRED HINTS /usr/share/verilator)
find_program(YOSYS_PROGRAM yosys REQUIRED)
# A Verilated model's "slow" code (construction, initial values, the trace's set-up) runs once:
# compiled at -O1 it builds in a fraction of -O3's time and runs no slower that anyone sees.
set(ERP_VERILATED_SLOW_OPT -O1)
# Co-simulation (erp cosim): every kernel as a Verilated SystemC model behind transactors. One
# library holds the models and the Verilator runtime, verilated once.
set(ERP_COSIM_SOURCES cosim/axis_transactor.cpp cosim/rtl_kernels.cpp cosim/array_pins.cpp
                      cosim/rtl_array.cpp)
add_library(erp_cosim ${ERP_COSIM_SOURCES})
target_link_libraries(erp_cosim PUBLIC erp_tlm PkgConfig::SYSTEMC)
foreach(kernel ray_stepper sampler shader compositor resampler)
  erp_rtl_sources(${kernel} sources)
  verilate(erp_cosim SYSTEMC SOURCES ${sources} OPT_SLOW ${ERP_VERILATED_SLOW_OPT}
           TOP_MODULE ${kernel} PREFIX Vsc_${kernel} VERILATOR_ARGS --no-timing -O3 -Wall)
  target_include_directories(erp_cosim SYSTEM PRIVATE
                             ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/erp_cosim.dir/Vsc_${kernel}.dir)
endforeach()
# The whole array (erp cosim --rtl array), once per P; its banks as cosim/array_pins.h says.
# Its P PEs are one module (pe.sv: the ring position is a strapped input, not a parameter). For
# P > 1 it stays a module of its own, not inlined into the array, with every input but the clock
# a variable of the PE (public), so Verilator cannot substitute the array's signal driving a pin
# into the PE's logic: P = 2 runs 5 to 8% faster, P = 4 4 to 8% (README, "Co-simulation"). One
# PE has nothing to share and stays inlined. The inputs are read from pe.sv, one port a line.
file(STRINGS ${PROJECT_SOURCE_DIR}/hls/rtl/pe.sv pe_input_lines REGEX "^    input ")
set(pe_config "`verilator_config\nno_inline -module \"pe\"\n")
foreach(line IN LISTS pe_input_lines)
  string(REGEX REPLACE "^    input +logic( +signed)?( +\\[[^]]*\\])? +([A-Za-z_][A-Za-z_0-9]*).*$"
                       "\\3" pe_input "${line}")
  if(NOT pe_input STREQUAL "ap_clk")
    string(APPEND pe_config "public_flat_rd -module \"pe\" -var \"${pe_input}\"\n")
  endif()
endforeach()
# Rewritten only when it changes, so a configure run does not verilate the arrays again.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pe_array.vlt CONTENT "${pe_config}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/hls/rtl/pe.sv)
erp_rtl_sources(pe_array array_sources)
foreach(pes 1 2 3 4)
  set(pe_shared ${CMAKE_CURRENT_BINARY_DIR}/pe_array.vlt)
  if(pes EQUAL 1)
    set(pe_shared "")
  endif()
  verilate(erp_cosim SYSTEMC SOURCES ${pe_shared} ${array_sources}
           OPT_SLOW ${ERP_VERILATED_SLOW_OPT} TOP_MODULE pe_array PREFIX Vsc_pe_array_p${pes}
           VERILATOR_ARGS --no-timing -O3 -Wall -GP=${pes} -GMAX_COLUMNS=128 -GMAX_ROWS=128
                          -GMAX_RAYS=65536)
  target_include_directories(erp_cosim SYSTEM PRIVATE
                             ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/erp_cosim.dir/Vsc_pe_array_p${pes}.dir)
endforeach()
# Warnings are errors on our sources; the Verilator runtime and generated models are included
# as system headers and compiled as their generator wrote them.
target_include_directories(erp_cosim SYSTEM PRIVATE ${VERILATOR_ROOT}/include
                                                    ${VERILATOR_ROOT}/include/vltstd)
set_source_files_properties(${ERP_COSIM_SOURCES} PROPERTIES COMPILE_OPTIONS
                            "$<TARGET_PROPERTY:erp_warnings,INTERFACE_COMPILE_OPTIONS>")

# Profile feedback for the array models (ERP_COSIM_PGO: release builds with GCC). Their hot code
# is larger than the level-1 instruction cache, so where GCC lays it out matters: compiled with
# the branch counts of real frames, the hot paths sit together and the cold ones apart (README,
# "Co-simulation"). erp_cosim_training is this library again, every source compiled with
# -fprofile-generate; erp-sim-training (app/) over it runs a few small frames at build time, and
# the array models here are then compiled with the counts it wrote. -fprofile-prefix-path drops
# each library's object directory from the names of the count files, so the two builds of a
# source meet at one file; check_profile.cmake fails the build if a model's file is missing.
if(ERP_COSIM_PGO)
  set(profile_dir ${CMAKE_CURRENT_BINARY_DIR}/array_profile)
  get_target_property(cosim_sources erp_cosim SOURCES)
  add_library(erp_cosim_training STATIC ${cosim_sources})
  foreach(property COMPILE_DEFINITIONS COMPILE_FEATURES LINK_LIBRARIES VERILATOR_SYSTEMC)
    get_target_property(value erp_cosim ${property})
    set_property(TARGET erp_cosim_training PROPERTY ${property} "${value}")
  endforeach()
  # As system directories, as erp_cosim has the Verilator runtime's and the models'.
  get_target_property(value erp_cosim INCLUDE_DIRECTORIES)
  target_include_directories(erp_cosim_training SYSTEM PRIVATE ${value})
  target_compile_options(erp_cosim_training PRIVATE
      -fprofile-generate=${profile_dir}
      -fprofile-prefix-path=${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/erp_cosim_training.dir)
  set(training_frames "")
  foreach(order b2f f2b)
    foreach(pes 1 2 3 4)
      list(APPEND training_frames COMMAND $<TARGET_FILE:erp-sim-training> cosim --rtl array
           --phantom checker:32 --size 64x64 --order ${order} --pes ${pes}
           --out ${profile_dir}/frame.png)
    endforeach()
  endforeach()
  list(FILTER cosim_sources INCLUDE REGEX "/Vsc_pe_array_p[0-9]+\\.dir/.*\\.cpp$")
  # A count file is named after its object, the object directory dropped and / as #. The
  # models' __Dpi.cpp would hold DPI exports; with none there is no code, and no count file.
  set(profile_names "")
  set(counted_sources ${cosim_sources})
  list(FILTER counted_sources EXCLUDE REGEX "__Dpi\\.cpp$")
  foreach(source IN LISTS counted_sources)
    file(RELATIVE_PATH name ${CMAKE_CURRENT_BINARY_DIR} ${source})
    string(REPLACE "/" "#" name "${name}")
    string(APPEND profile_names "${name}.gcda\n")
  endforeach()
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/array_profile_names.txt
       CONTENT "${profile_names}" @ONLY)
  add_custom_command(OUTPUT ${profile_dir}/trained
                     COMMAND ${CMAKE_COMMAND} -E rm -rf ${profile_dir}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${profile_dir}
                     ${training_frames}
                     COMMAND ${CMAKE_COMMAND} -DPROFILE_DIR=${profile_dir}
                             -DNAMES_FILE=${CMAKE_CURRENT_BINARY_DIR}/array_profile_names.txt
                             -P ${CMAKE_CURRENT_SOURCE_DIR}/check_profile.cmake
                     COMMAND ${CMAKE_COMMAND} -E touch ${profile_dir}/trained
                     DEPENDS erp-sim-training ${CMAKE_CURRENT_SOURCE_DIR}/check_profile.cmake
                     COMMENT "Profiling the RTL array models on eight small frames"
                     VERBATIM)
  add_custom_target(erp_cosim_profile DEPENDS ${profile_dir}/trained)
  add_dependencies(erp_cosim erp_cosim_profile)
  set_property(TARGET erp_cosim PROPERTY ERP_PROFILE_USE ON)
  set(profile_use -fprofile-use=${profile_dir} -fprofile-partial-training
                  -fprofile-prefix-path=${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/erp_cosim.dir
                  -Wno-missing-profile)
  set_property(SOURCE ${cosim_sources} APPEND PROPERTY COMPILE_OPTIONS
               "$<$<BOOL:$<TARGET_PROPERTY:ERP_PROFILE_USE>>:${profile_use}>")
endif()

if(NOT ERP_BUILD_TESTS)
  return()
endif()
# Every kernel is synthesised by Yosys; the netlists of all but the shader (173k cells, slow to
# verilate) run the RTL's bench again. The sampler and shader keep their memories as $mem cells.
set(ERP_RTL_KERNELS compositor resampler ray_stepper gradient_unit sample_gate)

# OPT_FAST: the compiler's level for the model's per-clock code (the netlists' is -O1: a
# gate-level model compiles in a quarter of -O3's time and its bench still runs in seconds).
function(erp_rtl_bench kernel variant top sources extra_args)
  set(bench ${kernel}_${variant}_tb)
  set(fast_opt "")
  if(variant MATCHES "netlist")
    set(fast_opt OPT_FAST -O1)
  endif()
  add_executable(${bench} ${kernel}_rtl_tb.cpp)
  target_compile_definitions(${bench} PRIVATE MODEL=V${top} MODEL_HEADER="V${top}.h"
                                              BENCH_NAME="${kernel}_${variant}")
  target_link_libraries(${bench} PRIVATE erp_host)
  target_include_directories(${bench} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The Verilated C++ is generated; our warnings flags stay on our own sources only.
  # Unreset state starts random at run time (axis_bench.h), so no bench can lean on zeros.
  verilate(${bench} SOURCES ${sources} TOP_MODULE ${top} PREFIX V${top} TRACE
           OPT_SLOW ${ERP_VERILATED_SLOW_OPT} ${fast_opt}
           VERILATOR_ARGS --no-timing -O3 --x-assign unique --x-initial unique ${extra_args})
  # The waves' per-clock code runs only under +trace.
  get_target_property(bench_sources ${bench} SOURCES)
  list(FILTER bench_sources INCLUDE REGEX "__Trace__[0-9]+\\.cpp$")
  set_property(SOURCE ${bench_sources} APPEND PROPERTY COMPILE_OPTIONS -O1)
  erp_bench_test(${bench} rtl ${bench})
  # Two more fixed seeds: other stimulus, other random initial state, still reproducible.
  foreach(seed 2 3)
    add_test(NAME ${bench}_seed${seed} COMMAND ${bench})
    set_tests_properties(${bench}_seed${seed} PROPERTIES LABELS rtl ENVIRONMENT ERP_SEED=${seed})
  endforeach()
endfunction()

# Runs a Yosys script template for one kernel at configure time (verilate() reads netlists
# then); the cell counts land in <kernel>_cells.txt.
function(erp_yosys kernel template)
  set(PACKAGE ${ERP_FORMATS_SV})
  set(sources ${ERP_SUBMODULES_${kernel}} ${ERP_RTL_DIR}/${kernel}.sv)
  string(JOIN " " SOURCE ${sources})
  set(KERNEL ${kernel})
  set(NETLIST ${CMAKE_CURRENT_BINARY_DIR}/${kernel}_netlist.v)
  set(STAT ${CMAKE_CURRENT_BINARY_DIR}/${kernel}_cells.txt)
  configure_file(${PROJECT_SOURCE_DIR}/constraints/yosys/${template}.ys.in
                 ${CMAKE_CURRENT_BINARY_DIR}/${template}_${kernel}.ys @ONLY)
  execute_process(COMMAND ${YOSYS_PROGRAM} -q -l ${CMAKE_CURRENT_BINARY_DIR}/${template}_${kernel}.log
                          -s ${CMAKE_CURRENT_BINARY_DIR}/${template}_${kernel}.ys
                  RESULT_VARIABLE status OUTPUT_QUIET ERROR_QUIET)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "Yosys failed on ${kernel}: see ${CMAKE_CURRENT_BINARY_DIR}/${template}_${kernel}.log")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${sources}
                                                                 ${PROJECT_SOURCE_DIR}/constraints/yosys/${template}.ys.in)
endfunction()

foreach(kernel ${ERP_RTL_KERNELS} sampler shader merge_unit split_unit combine_unit)
  erp_rtl_sources(${kernel} sources)
  erp_rtl_bench(${kernel} rtl ${kernel} "${sources}" "-Wall")
endforeach()
# The array at P = 1 to 4, its banks sized for the benches' volumes. Its sources, in order, for
# scripts/synth_array.sh.
erp_rtl_sources(pe_array sources)
string(JOIN "\n" source_lines ${sources})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/pe_array_sources.txt "${source_lines}\n")
foreach(pes 1 2 3 4)
  erp_rtl_bench(pe_array p${pes} pe_array "${sources}"
                "-Wall;-GP=${pes};-GMAX_COLUMNS=64;-GMAX_ROWS=64;-GMAX_RAYS=16384")
  target_compile_definitions(pe_array_p${pes}_tb PRIVATE ARRAY_P=${pes} ARRAY_MAX_SIDE=64
                                                        ARRAY_MAX_RAYS=16384)
endforeach()
foreach(kernel ${ERP_RTL_KERNELS})
  erp_yosys(${kernel} synth)
endforeach()
foreach(kernel sampler shader)
  erp_yosys(${kernel} synth_memories)
endforeach()
foreach(kernel merge_unit split_unit combine_unit)
  erp_yosys(${kernel} synth_memories)
endforeach()
# Yosys writes plain gate-level Verilog; its generated names are not ours to lint, and a
# flattened netlist's wide signals read back into themselves bit-wise (UNOPTFLAT), which costs
# Verilator speed, not correctness. Verilator 5.006's bit-op-tree rewrite of gate expressions
# (V3Const) mis-evaluated the array's netlist: bit 27 of the gradient filter's first blend came
# out 1 where the netlist's own gates, evaluated from the traced inputs, give 0. Without that
# rewrite the netlist matches the RTL.
set(ERP_NETLIST_VERILATOR_ARGS -Wno-fatal -Wno-lint -Wno-style -Wno-UNOPTFLAT
                               -fno-const-bit-op-tree)
# The same flags for the netlist lock step outside CMake (scripts/lockstep_slice_store.sh).
string(JOIN " " netlist_args ${ERP_NETLIST_VERILATOR_ARGS})
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/netlist_verilator_args.txt "${netlist_args}\n")
foreach(kernel ${ERP_RTL_KERNELS} sampler merge_unit split_unit combine_unit)
  erp_rtl_bench(${kernel} netlist ${kernel}_netlist "${CMAKE_CURRENT_BINARY_DIR}/${kernel}_netlist.v"
                "${ERP_NETLIST_VERILATOR_ARGS}")
endforeach()
# The array's netlist at P = 2, once scripts/netlist_array_bench.sh has synthesised it (minutes,
# so not at configure time), runs the array's bench again, its shader as RTL beside it.
set(ERP_ARRAY_NETLIST "" CACHE FILEPATH "Yosys netlist of pe_array at P = 2, shader a blackbox")
if(ERP_ARRAY_NETLIST)
  erp_rtl_sources(shader shader_rtl)
  erp_rtl_bench(pe_array p2_netlist pe_array_netlist "${shader_rtl};${ERP_ARRAY_NETLIST}"
                "${ERP_NETLIST_VERILATOR_ARGS}")
  target_compile_definitions(pe_array_p2_netlist_tb PRIVATE ARRAY_P=2 ARRAY_MAX_SIDE=64
                                                            ARRAY_MAX_RAYS=16384)
endif()
# Yosys can read a design it does not understand into an empty one: every synthesised kernel
# must have real logic, and the memory kernels their memories.
add_test(NAME yosys_cells COMMAND bash ${PROJECT_SOURCE_DIR}/tests/check_cells.sh
                                  ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(yosys_cells PROPERTIES LABELS "rtl")
