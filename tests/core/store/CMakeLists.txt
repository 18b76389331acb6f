# The lab's SQLite store: every test works on real database files in temporary directories.
imulab_add_test(tst_database tst_database.cpp)
target_compile_definitions(tst_database PRIVATE IMULAB_STORE_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
imulab_add_test(tst_repositories tst_repositories.cpp)
imulab_add_test(tst_keywords tst_keywords.cpp)
imulab_add_test(tst_deletion tst_deletion.cpp)
imulab_add_test(tst_recordingwriter tst_recordingwriter.cpp)
imulab_add_test(tst_recordingcsv tst_recordingcsv.cpp)
imulab_add_test(tst_sessiontransfer tst_sessiontransfer.cpp)
imulab_add_test(tst_digestcheck tst_digestcheck.cpp)

# A child process that records into a database, to be killed (crash test) or starved of disk (full-disk test).
qt_add_executable(store_test_child ${CMAKE_CURRENT_SOURCE_DIR}/store_test_child.cpp)
target_link_libraries(store_test_child PRIVATE imulab_core)
foreach(t tst_crashrecovery tst_fulldisk)
  imulab_add_test(${t} ${t}.cpp)
  target_compile_definitions(${t} PRIVATE IMULAB_STORE_CHILD_PATH="$<TARGET_FILE:store_test_child>")
  add_dependencies(${t} store_test_child)
endforeach()


imulab_add_test(tst_corruption tst_corruption.cpp)
add_dependencies(tst_corruption imulab-cli)
