# Value types every layer shares: SampleBlock and its channels.
imulab_module(model)
