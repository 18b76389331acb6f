# Six-position calibration: closed form, least squares, norm fit, stillness, level, positions.
imulab_module(calibration DEPENDS model units text LIBS Eigen3::Eigen)
