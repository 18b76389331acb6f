# Text formats below io and store: the delimited text tables that CSV files are.
imulab_module(text)
