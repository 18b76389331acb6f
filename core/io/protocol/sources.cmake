# Protocol decoders and encoders: pure byte <-> SampleBlock code, no event loop.
target_sources(imulab_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/Checksums.h
  ${CMAKE_CURRENT_LIST_DIR}/Checksums.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Numbers.h
  ${CMAKE_CURRENT_LIST_DIR}/FrameDecoder.h
  ${CMAKE_CURRENT_LIST_DIR}/FrameScan.h
  ${CMAKE_CURRENT_LIST_DIR}/FrameDecoder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/MavLinkDecoder.h
  ${CMAKE_CURRENT_LIST_DIR}/MavLinkDecoder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/VectorNavDecoder.h
  ${CMAKE_CURRENT_LIST_DIR}/VectorNavDecoder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/XsensDecoder.h
  ${CMAKE_CURRENT_LIST_DIR}/XsensDecoder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TextLineDecoder.h
  ${CMAKE_CURRENT_LIST_DIR}/TextLineDecoder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Encoders.h
  ${CMAKE_CURRENT_LIST_DIR}/Encoders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DeviceResponder.h
  ${CMAKE_CURRENT_LIST_DIR}/DeviceResponder.cpp
)
