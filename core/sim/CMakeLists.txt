# The virtual IMU: error model, noise processes, poses and sequences.
imulab_module(sim DEPENDS platform model units LIBS Eigen3::Eigen)
