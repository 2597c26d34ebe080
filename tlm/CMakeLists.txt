# The SystemC TLM-2.0 pipeline around the golden kernels.
add_library(erp_tlm control_block.cpp host_driver.cpp pipeline.cpp register_map.cpp simulation.cpp
                    stage_kernels.cpp staged_slice.cpp volume_memory.cpp)
target_link_libraries(erp_tlm PUBLIC erp_host PkgConfig::SYSTEMC PRIVATE erp_warnings)
# Every executable linking SystemC needs an sc_main symbol; see systemc_entry.cpp.
target_sources(erp_tlm INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/systemc_entry.cpp)
