# Signal tests (paper §5.3): IEEE 1057 sine fits, the chirp fit, harmonics, SINAD and ENOB.
imulab_module(signaltest LIBS Eigen3::Eigen)
