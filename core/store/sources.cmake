# The lab's SQLite store: schema and migrations, repositories, the recording writer and reader,
# CSV and session transfer.
target_sources(imulab_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/SixPositionStepStore.h
  ${CMAKE_CURRENT_LIST_DIR}/SixPositionStepStore.cpp
  ${CMAKE_CURRENT_LIST_DIR}/AuditLog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/AuditLog.h
  ${CMAKE_CURRENT_LIST_DIR}/ChunkCodec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ChunkCodec.h
  ${CMAKE_CURRENT_LIST_DIR}/Database.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Database.h
  ${CMAKE_CURRENT_LIST_DIR}/Deletion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Deletion.h
  ${CMAKE_CURRENT_LIST_DIR}/Entities.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Entities.h
  ${CMAKE_CURRENT_LIST_DIR}/RecordingCsv.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RecordingCsv.h
  ${CMAKE_CURRENT_LIST_DIR}/RecordingReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RecordingReader.h
  ${CMAKE_CURRENT_LIST_DIR}/RecordingRepository.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RecordingRepository.h
  ${CMAKE_CURRENT_LIST_DIR}/RecordingWriter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RecordingWriter.h
  ${CMAKE_CURRENT_LIST_DIR}/ResultRepository.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ResultRepository.h
  ${CMAKE_CURRENT_LIST_DIR}/Schema.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Schema.h
  ${CMAKE_CURRENT_LIST_DIR}/SessionRepository.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SessionRepository.h
  ${CMAKE_CURRENT_LIST_DIR}/SessionTransfer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SessionTransfer.h
  ${CMAKE_CURRENT_LIST_DIR}/Sql.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Sql.h
  ${CMAKE_CURRENT_LIST_DIR}/UnitRepository.cpp
  ${CMAKE_CURRENT_LIST_DIR}/UnitRepository.h
)
