target_sources(imulab_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/OutputFile.h
  ${CMAKE_CURRENT_LIST_DIR}/OutputFile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Sha256.h
  ${CMAKE_CURRENT_LIST_DIR}/Sha256.cpp
  ${CMAKE_CURRENT_LIST_DIR}/VectorState.h
)
