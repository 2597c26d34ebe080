add_executable(erp
  bench_command.cpp
  cosim_command.cpp
  main.cpp
  model_options.cpp
  phantom_command.cpp
  precision_command.cpp
  render_command.cpp
  sim_command.cpp
  scene_options.cpp
  frame_progress.cpp
)
target_link_libraries(erp PRIVATE erp_tlm erp_host erp_reference erp_warnings CLI11::CLI11)
if(ERP_BUILD_RTL)
  target_link_libraries(erp PRIVATE erp_cosim)
  target_compile_definitions(erp PRIVATE ERP_HAVE_RTL=1)
endif()
