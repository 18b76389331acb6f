imulab_add_test(tst_allan_estimators tst_allan_estimators.cpp)
imulab_add_test(tst_allan_statistics tst_allan_statistics.cpp)
imulab_add_test(tst_allan_refdata tst_allan_refdata.cpp REFDATA)
imulab_add_test(tst_allan_noisefit tst_allan_noisefit.cpp)
# The fit's 1σ, term selection and bounds over random records (IMULAB_PROPERTY_CASES scales it).
imulab_add_test(tst_allan_noisefit_coverage tst_allan_noisefit_coverage.cpp)
