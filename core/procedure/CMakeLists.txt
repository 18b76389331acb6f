# The procedure: the campaign and its steps (the six-position run and its step store, the static
# recording and its Allan job, the signal-test runs, the vibration tracker), the demo lab.
imulab_module(procedure RECURSE DEPENDS platform model units text sim io acquisition allan calibration vibration signaltest comparison store)
