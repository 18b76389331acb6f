# imulab_core: everything that is not a widget. QtCore, QtSql, QtSerialPort, Eigen, and libcrypto for SHA-256.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/imulab/version.h @ONLY)

qt_add_library(imulab_core STATIC)
target_include_directories(imulab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(imulab_core PUBLIC Qt6::Core Qt6::Sql Qt6::SerialPort Eigen3::Eigen PRIVATE OpenSSL::Crypto)
# `#pragma omp simd` on the analysis kernels: vectorised reductions, no OpenMP runtime.
target_compile_options(imulab_core PRIVATE -fopenmp-simd)
target_compile_definitions(imulab_core PRIVATE QT_NO_KEYWORDS)

# Each folder lists its own sources, so capabilities grow without touching this file's neighbours.
include(model/sources.cmake)
include(units/sources.cmake)
include(sim/sources.cmake)
include(io/sources.cmake)
include(platform/sources.cmake)
include(live/sources.cmake)
include(analysis/allan/sources.cmake OPTIONAL)
include(analysis/calibration/sources.cmake OPTIONAL)
include(store/sources.cmake OPTIONAL)
# text/: formats of numbers and tables, below io and store.
target_sources(imulab_core PRIVATE text/Numbers.h text/Numbers.cpp)
