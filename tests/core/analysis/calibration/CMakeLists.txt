# Calibration engine (core/analysis/calibration) and `imulab-cli calibrate`.
# Reads $IMULAB_REFDATA (CI sets it); without it CTest reports it Skipped. It also runs imulab-cli.
imulab_add_test(tst_calibration_refdata tst_calibration_refdata.cpp REFDATA)
add_dependencies(tst_calibration_refdata imulab-cli)
imulab_add_test(tst_sixposition tst_sixposition.cpp)
imulab_add_test(tst_calibrationcomparison tst_calibrationcomparison.cpp)
imulab_add_test(tst_leastsquaresfit tst_leastsquaresfit.cpp)
imulab_add_test(tst_normfit tst_normfit.cpp)
imulab_add_test(tst_stillnessdetector tst_stillnessdetector.cpp)
imulab_add_test(tst_levelcheck tst_levelcheck.cpp)
imulab_add_test(tst_autopositions tst_autopositions.cpp)
imulab_add_test(tst_positionrecording tst_positionrecording.cpp)
imulab_add_test(tst_sixpositionprocedure tst_sixpositionprocedure.cpp)
