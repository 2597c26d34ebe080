# The host driver: quantises the float plan into registers and tables, runs the golden model.
add_library(erp_host constraints.cpp formats_text.cpp golden_frame.cpp precision_search.cpp
                     registers.cpp)
target_link_libraries(erp_host PUBLIC erp_hls erp_reference PRIVATE erp_warnings)
# The width search's plot draws with OpenImageIO: apart, so only erp-sim (erp precision) links it.
add_library(erp_plot precision_plot.cpp)
target_link_libraries(erp_plot PUBLIC erp_host PRIVATE erp_warnings OpenImageIO::OpenImageIO)
