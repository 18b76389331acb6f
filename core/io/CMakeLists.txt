# Devices: the ImuSource interface, serial, virtual and replay sources, sinks, time mapping.
imulab_module(io DEPENDS platform model units text sim protocol LIBS Qt6::SerialPort)
