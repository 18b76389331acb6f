# Before/after comparison and verdict (paper §6): Table 6 and the spreads, the bias-instability
# region with its uncertainty, the IEEE 952 coefficients' changes, the criteria and the verdict.
imulab_module(comparison DEPENDS units allan calibration LIBS Eigen3::Eigen)
