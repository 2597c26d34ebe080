add_library(erp_reference
  frame.cpp
  image.cpp
  nrrd_data.cpp
  phantom.cpp
  plan.cpp
  ray_buffer.cpp
  renderer.cpp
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
  PRIVATE erp_warnings OpenImageIO::OpenImageIO ${NIFTIIO_LIBRARY} ${ZNZ_LIBRARY} ${TEEM_LIBRARY} ZLIB::ZLIB)
