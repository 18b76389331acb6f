# The procedure: the six-position run and its step store, the stored-recording Allan job, the demo
# lab, and the campaign to come.
imulab_module(procedure RECURSE DEPENDS platform model units text sim io acquisition allan calibration vibration store)
