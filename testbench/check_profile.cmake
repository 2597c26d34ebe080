# After the array models' training frames (testbench/CMakeLists.txt, ERP_COSIM_PGO): fails
# unless every array model source has its count file in PROFILE_DIR, so that a change in how the
# two builds name those files cannot leave the models compiled without their profile unnoticed
# (they are compiled with -Wno-missing-profile, since GCC reports every static initialiser as
# unprofiled, so the compiler would say nothing).
# NAMES_FILE lists the expected file names, one a line.
file(STRINGS "${NAMES_FILE}" names)
list(LENGTH names expected)
set(missing 0)
foreach(name IN LISTS names)
  if(NOT EXISTS "${PROFILE_DIR}/${name}")
    math(EXPR missing "${missing} + 1")
    set(example "${name}")
  endif()
endforeach()
if(missing GREATER 0)
  message(FATAL_ERROR "array model profile: ${missing} of ${expected} count files missing in "
                      "${PROFILE_DIR}, ${example} among them")
endif()
