# erp estimate: memory, traffic, cycles, logic area and clock of a design point.
add_library(erp_estimate cache_lock.cpp dram_types.cpp estimate.cpp sram_macros.cpp synthesis.cpp)
target_include_directories(erp_estimate PUBLIC ${PROJECT_SOURCE_DIR} ${ERP_GENERATED_DIR})
target_link_libraries(erp_estimate PUBLIC erp_tlm PRIVATE erp_warnings)
# The flow reads its SDC, ABC script and SRAM models from the source tree; osu018 (Debian
# qflow-tech-osu018) is its default library (synthesis.h, default_setup).
target_compile_definitions(erp_estimate PRIVATE
                           ERP_CONSTRAINTS_DIR="${PROJECT_SOURCE_DIR}/constraints"
                           ERP_DEFAULT_LIBERTY="/usr/share/qflow/tech/osu018/osu018_stdcells.lib")
