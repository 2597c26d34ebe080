# The host driver: quantises the float plan into registers and tables, runs the golden model.
add_library(erp_host constraints.cpp formats_text.cpp golden_frame.cpp precision_search.cpp sections.cpp
                     registers.cpp)
target_link_libraries(erp_host PUBLIC erp_hls erp_reference PRIVATE erp_warnings)
