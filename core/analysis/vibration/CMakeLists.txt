# Vibration profiles: random ASD breakpoints, swept narrow bands, sine sweeps, their figures (g-rms,
# velocity and displacement rms, sweep times), the paper's presets and control-spectrum comparison.
imulab_module(vibration DEPENDS units text)
