# erp estimate: memory, traffic, cycles, logic area and clock of a design point.
add_library(erp_estimate dram_types.cpp estimate.cpp synthesis.cpp)
target_include_directories(erp_estimate PUBLIC ${PROJECT_SOURCE_DIR} ${ERP_GENERATED_DIR})
target_link_libraries(erp_estimate PUBLIC erp_tlm PRIVATE erp_warnings)
