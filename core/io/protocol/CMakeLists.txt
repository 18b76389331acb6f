# Protocol decoders and encoders: pure byte <-> SampleBlock code, no event loop.
imulab_module(protocol DEPENDS platform model units)
