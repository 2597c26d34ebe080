# The SystemC TLM-2.0 models: the structural model of the array (erp sim) and the burst-by-burst
# co-simulation frame (erp cosim).
add_library(erp_tlm
  combine_unit.cpp
  control_block.cpp
  design_point.cpp
  distributor.cpp
  dram.cpp
  frame_placement.cpp
  host_driver.cpp
  pe.cpp
  pe_array.cpp
  pe_compositor.cpp
  pe_rays.cpp
  register_map.cpp
  report.cpp
  ring.cpp
  simulation.cpp
  slice_fetcher.cpp
  strip_rows.cpp
  stage_kernels.cpp
  staged_frame.cpp
  staged_slice.cpp
  volume_layout.cpp
)
target_link_libraries(erp_tlm PUBLIC erp_host PkgConfig::SYSTEMC PRIVATE erp_warnings)
# Every executable linking SystemC needs an sc_main symbol; see systemc_entry.cpp.
target_sources(erp_tlm INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/systemc_entry.cpp)
