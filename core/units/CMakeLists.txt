# Quantities, their spellings and conversions; durations; local gravity.
imulab_module(units)
