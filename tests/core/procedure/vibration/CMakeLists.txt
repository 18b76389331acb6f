# The vibration schedule: plan, runs, events and credited time (issue 16).
imulab_add_test(tst_vibrationschedule tst_vibrationschedule.cpp)
imulab_add_test(tst_virtualshaker tst_virtualshaker.cpp)
