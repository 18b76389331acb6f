target_sources(imulab_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/Estimator.h
  ${CMAKE_CURRENT_LIST_DIR}/Estimator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PhaseData.h
  ${CMAKE_CURRENT_LIST_DIR}/PhaseData.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TauGrid.h
  ${CMAKE_CURRENT_LIST_DIR}/TauGrid.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ChiSquared.h
  ${CMAKE_CURRENT_LIST_DIR}/ChiSquared.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Edf.h
  ${CMAKE_CURRENT_LIST_DIR}/Edf.cpp
  ${CMAKE_CURRENT_LIST_DIR}/NoiseId.h
  ${CMAKE_CURRENT_LIST_DIR}/NoiseId.cpp
  ${CMAKE_CURRENT_LIST_DIR}/AllanAnalysis.h
  ${CMAKE_CURRENT_LIST_DIR}/AllanAnalysis.cpp
)
target_sources(imulab_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/NoiseFit.h
  ${CMAKE_CURRENT_LIST_DIR}/NoiseFit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/AllanCovariance.h
  ${CMAKE_CURRENT_LIST_DIR}/AllanCovariance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Coefficients.h
  ${CMAKE_CURRENT_LIST_DIR}/Coefficients.cpp
)
