# Signal tests (issue 17): the IEEE 1057 fits against the refdata vectors and as properties.
imulab_add_test(tst_sinefit tst_sinefit.cpp)
imulab_add_test(tst_sinefit_refdata tst_sinefit_refdata.cpp REFDATA)
imulab_add_test(tst_reference tst_reference.cpp)
