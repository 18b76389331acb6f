# The operating system: output files that never end half-written, SHA-256 (libcrypto).
imulab_module(platform LIBS OpenSSL::Crypto)
