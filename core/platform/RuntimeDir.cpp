#include "platform/RuntimeDir.h"

#include <QByteArray>
#include <QDir>
#include <QFile>

#include <cerrno>

#include <sys/stat.h>
#include <unistd.h>

namespace imulab::platform {

void ensureRuntimeDir()
{
    if (qEnvironmentVariableIsSet("XDG_RUNTIME_DIR"))
        return;
    const QByteArray dir = QFile::encodeName(QDir::tempPath() + QStringLiteral("/imulab-runtime-%1").arg(::getuid()));
    if (::mkdir(dir.constData(), 0700) != 0 && errno != EEXIST)
        return;
    struct stat st {};
    // Someone else's folder of that name (made first to catch our sockets) is never used.
    if (::lstat(dir.constData(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::getuid() || (st.st_mode & 0077) != 0)
        return;
    qputenv("XDG_RUNTIME_DIR", dir);
}

} // namespace imulab::platform
