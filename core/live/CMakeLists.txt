# The live buffer the GUI reads: a ring per channel, decimated per pixel.
imulab_module(live DEPENDS model)
