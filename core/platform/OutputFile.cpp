#include "platform/OutputFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

Q_LOGGING_CATEGORY(lcOutput, "imulab.output")

namespace imulab::platform {

namespace {

QString tr(const char *s) { return QCoreApplication::translate("imulab::platform::OutputFile", s); }

std::mutex protectedMutex;
std::vector<QString> &protectedFiles()
{
    static std::vector<QString> files;
    return files;
}

/// Temporary outputs a terminating signal removes; plain arrays, read by an async-signal handler.
struct Pending
{
    std::atomic<bool> claimed{false}; ///< the slot belongs to an output
    std::atomic<bool> armed{false};   ///< its path is complete
    char path[4096] = {};
};
std::array<Pending, 8> pending;

std::atomic<int> standardOutputErrno{0};

extern "C" void removePendingAndDie(int signal)
{
    for (auto &p : pending)
        if (p.armed.load())
            ::unlink(p.path);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

Pending *track(const QString &path)
{
    const QByteArray name = QFile::encodeName(path);
    if (name.size() >= int(sizeof(Pending::path)))
        return nullptr;
    for (auto &p : pending) {
        bool expected = false;
        if (p.claimed.compare_exchange_strong(expected, true)) {
            std::memcpy(p.path, name.constData(), std::size_t(name.size()) + 1);
            p.armed = true;
            return &p;
        }
    }
    return nullptr;
}

void untrack(const QString &path)
{
    const QByteArray name = QFile::encodeName(path);
    for (auto &p : pending)
        if (p.armed.load() && name == p.path) {
            p.armed = false;
            p.claimed = false;
        }
}

/// The absolute path with the folder resolved (symlinks, `..`), for a file that may not exist yet.
QString resolved(const QString &path)
{
    const QFileInfo fi(path);
    if (fi.exists() && !fi.canonicalFilePath().isEmpty())
        return fi.canonicalFilePath();
    const QString folder = QFileInfo(fi.absolutePath()).canonicalFilePath();
    return (folder.isEmpty() ? fi.absolutePath() : folder) + QLatin1Char('/') + fi.fileName();
}

bool sameFile(const QString &a, const QString &b)
{
    struct stat sa{}, sb{};
    if (::stat(QFile::encodeName(a).constData(), &sa) == 0 && ::stat(QFile::encodeName(b).constData(), &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    return resolved(a) == resolved(b);
}

/// "1.23 GB": three significant digits in the largest unit that keeps a number ≥ 1.
QString bytesText(double bytes)
{
    const char *units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
    int u = 0;
    while (bytes >= 1000 && u < 5) {
        bytes /= 1000;
        ++u;
    }
    return QStringLiteral("%1 %2").arg(bytes, 0, 'g', 3).arg(QLatin1String(units[u]));
}

} // namespace

QString systemError(int error) { return QString::fromLocal8Bit(std::strerror(error)); }

void OutputFile::protect(const QString &path)
{
    std::lock_guard lock(protectedMutex);
    protectedFiles().push_back(QFileInfo(path).absoluteFilePath());
}

void OutputFile::unprotect(const QString &path)
{
    std::lock_guard lock(protectedMutex);
    auto &files = protectedFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    for (auto it = files.begin(); it != files.end(); ++it)
        if (*it == absolute) {
            files.erase(it);
            return;
        }
}

QString OutputFile::refusal(const QString &path)
{
    if (path.isEmpty() || path == QLatin1String("-"))
        return {};
    std::lock_guard lock(protectedMutex);
    for (const QString &db : protectedFiles())
        for (const char *suffix : {"", "-wal", "-shm", "-journal"})
            if (sameFile(path, db + QLatin1String(suffix)))
                return tr("%1 is the lab database %2 (or one of its journal files): an output never goes onto it")
                    .arg(path, QDir::toNativeSeparators(db));
    return {};
}

void OutputFile::installSignalHandlers()
{
    static std::once_flag once;
    std::call_once(once, [] {
        std::signal(SIGXFSZ, SIG_IGN);
        for (int s : {SIGTERM, SIGINT, SIGHUP}) {
            struct sigaction now{}, before{};
            ::sigaction(s, nullptr, &before);
            if (before.sa_handler != SIG_DFL)
                continue; // someone chose what this signal does (nohup: ignore)
            now.sa_handler = removePendingAndDie;
            sigemptyset(&now.sa_mask);
            ::sigaction(s, &now, nullptr);
        }
    });
}

QString OutputFile::likelyCause(const QString &path)
{
    rlimit limit{};
    const qint64 size = QFileInfo(path).size();
    if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
        size + (1 << 16) >= qint64(limit.rlim_cur)) // SQLite writes whole pages
        return tr("the file-size limit (ulimit -f) of %1 is reached").arg(bytesText(double(limit.rlim_cur)));
    const qint64 free = freeBytes(path);
    if (free >= 0 && free < (1 << 20))
        return tr("the disk is full (%1 free)").arg(bytesText(double(free)));
    return {};
}

qint64 OutputFile::freeBytes(const QString &path)
{
    QFileInfo fi(path);
    const QString where = fi.exists() ? fi.absoluteFilePath() : fi.absolutePath();
    struct statvfs s{};
    if (::statvfs(QFile::encodeName(where).constData(), &s) != 0)
        return -1;
    return qint64(s.f_bavail) * qint64(s.f_frsize);
}

std::unique_ptr<OutputFile> OutputFile::open(const QString &path, const Options &options, QString *error)
{
    auto refuse = [error](const QString &why) {
        if (error)
            *error = why;
        return std::unique_ptr<OutputFile>();
    };
    std::unique_ptr<OutputFile> out(new OutputFile);
    out->m_target = path;
    out->m_mustBeNew = options.mustBeNew;
    QString spaceFor; // where the free space is measured
    struct stat st{};
    if (path.isEmpty() || path == QLatin1String("-")) {
        if (options.regularFileOnly)
            return refuse(tr("this output is a file of its own: give a file name, not standard output"));
        out->m_kind = Kind::StandardOutput;
        out->m_stream = stdout;
        if (::fstat(STDOUT_FILENO, &st) == 0 && S_ISREG(st.st_mode))
            spaceFor = QStringLiteral("/proc/self/fd/1");
    } else {
        if (const QString why = refusal(path); !why.isEmpty())
            return refuse(why);
        const QByteArray name = QFile::encodeName(path);
        const bool exists = ::stat(name.constData(), &st) == 0;
        if (exists && S_ISDIR(st.st_mode))
            return refuse(tr("%1 is a folder, not a file").arg(path));
        if (exists && options.regularFileOnly && !S_ISREG(st.st_mode))
            return refuse(tr("%1 is not a regular file").arg(path));
        if (exists && options.mustBeNew)
            return refuse(tr("%1 already exists; this output goes to a new file").arg(path));
        if (exists && !S_ISREG(st.st_mode)) {
            // A device, FIFO or terminal is written where it is: replacing it would put a regular
            // file where the system expects a device node.
            out->m_kind = Kind::InPlace;
            const int fd = ::open(name.constData(), O_WRONLY | O_CLOEXEC);
            if (fd < 0 || !(out->m_stream = ::fdopen(fd, "wb"))) {
                const int e = errno;
                if (fd >= 0)
                    ::close(fd);
                return refuse(tr("cannot write %1: %2").arg(path, systemError(e)));
            }
        } else {
            out->m_kind = Kind::Replaced;
            const QFileInfo fi(path);
            if (!QFileInfo(fi.absolutePath()).isDir())
                return refuse(tr("cannot write %1: the folder %2 does not exist").arg(path, fi.absolutePath()));
            QByteArray pattern = QFile::encodeName(fi.absolutePath() + QStringLiteral("/.") + fi.fileName() +
                                                   QStringLiteral(".partial-XXXXXX"));
            const int fd = ::mkostemp(pattern.data(), O_CLOEXEC);
            if (fd < 0)
                return refuse(tr("cannot write %1: %2").arg(path, systemError(errno)));
            out->m_temporary = QFile::decodeName(pattern);
            if (!track(out->m_temporary))
                qCWarning(lcOutput) << "too many outputs at once: a kill would leave" << out->m_temporary;
            // mkstemp makes 0600; an output gets the permissions a new file would (umask).
            const mode_t mask = ::umask(0);
            ::umask(mask);
            ::fchmod(fd, exists ? (st.st_mode & 07777) : (0666 & ~mask));
            if (!(out->m_stream = ::fdopen(fd, "wb"))) {
                const int e = errno;
                ::close(fd);
                return refuse(tr("cannot write %1: %2").arg(path, systemError(e)));
            }
            spaceFor = out->m_temporary;
        }
    }
    if (options.expectedBytes > 0 && !spaceFor.isEmpty()) {
        const qint64 free = freeBytes(spaceFor);
        if (free >= 0 && free < options.expectedBytes)
            return refuse(tr("%1 would need about %2 and its file system has %3 free: nothing was written")
                              .arg(out->displayName(), bytesText(double(options.expectedBytes)), bytesText(double(free))));
    }
    return out;
}

bool OutputFile::writeAll(const QString &path, const QByteArray &bytes, QString *error)
{
    Options o;
    o.expectedBytes = bytes.size();
    const auto out = open(path, o, error);
    if (!out)
        return false;
    out->write(bytes); // a failure is kept for commit()
    return out->commit(error);
}

OutputFile::~OutputFile()
{
    if (!m_committed)
        discard();
}

void OutputFile::discard()
{
    if (m_stream && m_stream != stdout)
        std::fclose(m_stream);
    m_stream = nullptr;
    if (!m_temporary.isEmpty()) {
        for (const char *suffix : {"", "-wal", "-shm", "-journal"})
            QFile::remove(m_temporary + QLatin1String(suffix));
        untrack(m_temporary);
    }
}

QString OutputFile::workingPath()
{
    if (m_stream && m_stream != stdout) {
        std::fclose(m_stream);
        m_stream = nullptr;
    }
    return m_temporary;
}

bool OutputFile::write(const char *data, std::size_t size)
{
    if (!m_error.isEmpty() || !m_stream)
        return false;
    if (std::fwrite(data, 1, size, m_stream) != size)
        return fail(errno);
    return true;
}

bool OutputFile::ok() const { return m_error.isEmpty() && !(m_stream && std::ferror(m_stream)); }

bool OutputFile::fail(int error)
{
    if (m_kind == Kind::StandardOutput)
        standardOutputErrno = error;
    if (m_error.isEmpty())
        m_error = systemError(error);
    return false;
}

int OutputFile::standardOutputError() { return standardOutputErrno.load(); }

bool OutputFile::commit(QString *error)
{
    auto failed = [&](int e) {
        fail(e);
        if (error)
            *error = tr("cannot write %1: %2").arg(displayName(), m_error);
        discard();
        return false;
    };
    if (!m_error.isEmpty()) {
        if (error)
            *error = tr("cannot write %1: %2").arg(displayName(), m_error);
        discard();
        return false;
    }
    if (m_stream) {
        errno = 0;
        if (std::fflush(m_stream) != 0 || std::ferror(m_stream))
            return failed(errno ? errno : EIO);
        if (m_kind == Kind::Replaced && ::fdatasync(::fileno(m_stream)) != 0)
            return failed(errno);
        if (m_stream != stdout) {
            std::FILE *s = m_stream;
            m_stream = nullptr;
            if (std::fclose(s) != 0)
                return failed(errno);
        }
    }
    if (m_kind == Kind::Replaced) {
        const QByteArray from = QFile::encodeName(m_temporary), to = QFile::encodeName(m_target);
        if (m_mustBeNew) {
            // link() fails if the target appeared meanwhile: a new file is never written over.
            if (::link(from.constData(), to.constData()) != 0)
                return failed(errno);
            ::unlink(from.constData());
        } else if (::rename(from.constData(), to.constData()) != 0) {
            return failed(errno);
        }
        untrack(m_temporary);
    }
    m_committed = true;
    return true;
}

QString OutputFile::failureNote() const
{
    return m_kind == Kind::Replaced ? tr("; nothing is left at %1").arg(m_target) : QString();
}

QString OutputFile::displayName() const
{
    return m_kind == Kind::StandardOutput ? tr("standard output") : m_target;
}

} // namespace imulab::platform
