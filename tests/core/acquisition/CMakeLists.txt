# The recording path (a pty device through the sink into the store) and the device probe.
imulab_add_test(tst_recordingsink tst_recordingsink.cpp)
imulab_add_test(tst_deviceprobe tst_deviceprobe.cpp)
