# The lab's SQLite store: every test works on real database files in temporary directories.
imulab_add_test(tst_database core/store/tst_database.cpp)
target_compile_definitions(tst_database PRIVATE IMULAB_STORE_FIXTURES="${CMAKE_CURRENT_LIST_DIR}/fixtures")
imulab_add_test(tst_repositories core/store/tst_repositories.cpp)
imulab_add_test(tst_keywords core/store/tst_keywords.cpp)
imulab_add_test(tst_deletion core/store/tst_deletion.cpp)
imulab_add_test(tst_recordingwriter core/store/tst_recordingwriter.cpp)
imulab_add_test(tst_recordingcsv core/store/tst_recordingcsv.cpp)
imulab_add_test(tst_sessiontransfer core/store/tst_sessiontransfer.cpp)
imulab_add_test(tst_sixpositionstepstore core/store/tst_sixpositionstepstore.cpp)

# A child process that records into a database, to be killed (crash test) or starved of disk (full-disk test).
qt_add_executable(store_test_child ${CMAKE_CURRENT_LIST_DIR}/store_test_child.cpp)
target_link_libraries(store_test_child PRIVATE imulab_core)
foreach(t tst_crashrecovery tst_fulldisk)
  imulab_add_test(${t} core/store/${t}.cpp)
  target_compile_definitions(${t} PRIVATE IMULAB_STORE_CHILD_PATH="$<TARGET_FILE:store_test_child>")
  add_dependencies(${t} store_test_child)
endforeach()

# The store's imulab-cli commands, run as the real binary.
imulab_add_test(tst_cli_store app/tst_cli_store.cpp)
add_dependencies(tst_cli_store imulab-cli)
# Four imulab-cli record on one new file with a reader alongside, as the real binary (a few rounds).
imulab_add_test(tst_cli_record_concurrent app/tst_cli_record_concurrent.cpp)
add_dependencies(tst_cli_record_concurrent imulab-cli)

imulab_add_test(tst_cli_evidence app/tst_cli_evidence.cpp)
add_dependencies(tst_cli_evidence imulab-cli)
imulab_add_test(tst_corruption core/store/tst_corruption.cpp)
add_dependencies(tst_corruption imulab-cli)
