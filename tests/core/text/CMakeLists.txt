imulab_add_test(tst_texttable tst_texttable.cpp)
imulab_add_test(tst_numbers tst_numbers.cpp)
