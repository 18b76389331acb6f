imulab_add_test(tst_duration tst_duration.cpp)
imulab_add_test(tst_gravity tst_gravity.cpp)
imulab_add_test(tst_unit tst_unit.cpp)
