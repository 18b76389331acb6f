# The core: one static library per folder (imulab_<module>), each linking only the modules it
# declares in DEPENDS; imulab_core is all of them. tests/layers/check_layers.py holds every
# #include to the same declarations.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/imulab/version.h @ONLY)
set(IMULAB_CORE_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})

# Lowest first; a folder is added after the ones it depends on.
set(IMULAB_CORE_FOLDERS platform model units text sim io/protocol io live analysis/allan analysis/calibration
                        analysis/vibration analysis/signal analysis/comparison store acquisition procedure)
add_library(imulab_core INTERFACE)
foreach(folder IN LISTS IMULAB_CORE_FOLDERS)
  add_subdirectory(${folder})
endforeach()
