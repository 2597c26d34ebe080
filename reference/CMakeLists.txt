add_library(erp_reference
  anatomy.cpp
  frame.cpp
  ground_truth.cpp
  image.cpp
  nrrd_data.cpp
  phantom.cpp
  plan.cpp
  ray_buffer.cpp
  renderer.cpp
  sample_kernels.cpp
  scene.cpp
  stats.cpp
  thread_pool.cpp
  transfer_function.cpp
  view.cpp
  volume.cpp
  volume_io.cpp
  warp.cpp
)
target_include_directories(erp_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(erp_reference SYSTEM PRIVATE ${TEEM_INCLUDE_DIR} ${NIFTI_INCLUDE_DIR})
target_link_libraries(erp_reference
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE erp_warnings PkgConfig::HWY PkgConfig::DEFLATE PNG::PNG ${CMAKE_DL_LIBS} ${NIFTIIO_LIBRARY} ${ZNZ_LIBRARY} ${TEEM_LIBRARY}
          ZLIB::ZLIB)

# Every image format but PNG, through OpenImageIO, in a plugin opened on first use
# (reference/oiio_plugin.h says why); built beside the erp executable.
add_library(erp_oiio MODULE oiio_plugin.cpp)
target_include_directories(erp_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(erp_oiio PRIVATE erp_warnings OpenImageIO::OpenImageIO)
set_target_properties(erp_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
add_dependencies(erp_reference erp_oiio)
target_compile_definitions(erp_reference PRIVATE
                           ERP_OIIO_PLUGIN="$<TARGET_FILE:erp_oiio>")
