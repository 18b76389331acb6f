# Value types every layer shares: SampleBlock and its channels, TimeSeries.
imulab_module(model)
