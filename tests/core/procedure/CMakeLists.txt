imulab_add_test(tst_sixpositionstepstore tst_sixpositionstepstore.cpp)
imulab_add_test(tst_campaign tst_campaign.cpp)
target_compile_definitions(tst_campaign PRIVATE IMULAB_STORE_FIXTURES="${CMAKE_SOURCE_DIR}/tests/core/store/fixtures")
add_subdirectory(vibration)
