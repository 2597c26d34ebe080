# Two executables, one command line: erp (render, bench, phantom) starts erp-sim in its place for
# sim, cosim, estimate and precision (main.cpp says why).
add_library(erp_app_common STATIC cli_main.cpp frame_progress.cpp html_parts.cpp
                                  model_options.cpp plot_script.cpp scene_options.cpp)
target_include_directories(erp_app_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(erp_app_common PUBLIC erp_host erp_reference CLI11::CLI11 PRIVATE erp_warnings)
# The plots (erp report, precision and estimate) are matplotlib scripts in the source tree.
target_compile_definitions(erp_app_common PRIVATE ERP_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

add_executable(erp main.cpp bench_command.cpp phantom_command.cpp render_command.cpp
                   report_command.cpp report_filter.cpp report_page.cpp)
target_link_libraries(erp PRIVATE erp_app_common erp_warnings)

set(ERP_SIM_SOURCES sim_main.cpp cosim_command.cpp estimate_command.cpp estimate_output.cpp
                    estimate_page.cpp estimate_sweep.cpp precision_command.cpp sim_command.cpp
                    slurm.cpp subprocess.cpp)
add_executable(erp-sim ${ERP_SIM_SOURCES})
target_link_libraries(erp-sim PRIVATE erp_app_common erp_tlm erp_estimate erp_warnings)
if(ERP_BUILD_RTL)
  target_link_libraries(erp-sim PRIVATE erp_cosim)
  target_compile_definitions(erp-sim PRIVATE ERP_HAVE_RTL=1)
endif()
if(ERP_COSIM_PGO)
  # erp-sim over the instrumented copy of the co-simulation library: the frames it runs at build
  # time are the profile the array models in erp-sim are compiled with (testbench/).
  add_executable(erp-sim-training ${ERP_SIM_SOURCES})
  target_link_libraries(erp-sim-training PRIVATE erp_app_common erp_tlm erp_estimate erp_warnings
                                                 erp_cosim_training)
  target_compile_definitions(erp-sim-training PRIVATE ERP_HAVE_RTL=1)
  target_link_options(erp-sim-training PRIVATE -fprofile-generate)
endif()
# `erp sim` needs erp-sim beside it.
add_dependencies(erp erp-sim)
