#pragma once

#include <QByteArray>

#include <cstddef>

namespace imulab::platform {

/// SHA-256 of a buffer, the 32-byte digest. OpenSSL's, which uses the CPU's SHA extensions: about
/// nine times QCryptographicHash's speed in Qt 6.4 here, which is what lets every read of a stored
/// chunk be checked against its digest (bench_stored_allan). Thread-safe.
QByteArray sha256(const char *data, std::size_t size);
inline QByteArray sha256(const QByteArray &data) { return sha256(data.constData(), std::size_t(data.size())); }

} // namespace imulab::platform
