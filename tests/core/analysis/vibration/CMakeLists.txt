# Vibration profiles (core/analysis/vibration): the ASD integrals, the profile model and its JSON,
# the paper's presets and the control-spectrum comparison.
foreach(t tst_vibration_asd tst_vibration_profile tst_vibration_paper tst_vibration_control)
  imulab_add_test(${t} ${t}.cpp)
endforeach()
