# Allan deviation: estimators, tau grids, EDF and intervals, noise identification, the IEEE 952 fit.
imulab_module(allan DEPENDS platform model units text LIBS Eigen3::Eigen)
