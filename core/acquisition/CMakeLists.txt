# Acquisition: the host of a source's thread, the live-buffer hookup and the one recording path.
imulab_module(acquisition DEPENDS platform model units io live store)
