#pragma once

#include <QString>

#include <cstdio>
#include <memory>

namespace imulab::platform {

/// Where a command's output goes, so that no output is ever half-written or written over evidence:
/// - "-" or an empty path: standard output;
/// - an existing device, FIFO or terminal: written in place, never replaced (`/dev/null`, a pipe);
/// - anything else: a hidden temporary file in the target's folder, renamed over the target by
///   commit() only when every byte is written and synced; removed if the process is killed
///   (SIGTERM, SIGINT, SIGHUP), the file-size limit is hit or the disk fills.
/// A target that is one of the lab databases this process has open (or their -wal, -shm, -journal),
/// under any spelling (relative, `..`, a symlink, a hard link), is refused.
class OutputFile
{
public:
    struct Options
    {
        /// Bytes the output is expected to take: refused when the target's file system has less free.
        qint64 expectedBytes = -1;
        /// The output is a file in its own right (a SQLite session file): no device, FIFO or stdout.
        bool regularFileOnly = false;
        /// The target must not exist yet (a session export goes to a new file).
        bool mustBeNew = false;
    };

    /// Null with a one-line reason when the target is refused or cannot be opened.
    static std::unique_ptr<OutputFile> open(const QString &path, const Options &options, QString *error);
    static std::unique_ptr<OutputFile> open(const QString &path, QString *error) { return open(path, Options{}, error); }
    /// The whole of `bytes` to `path` ("" or "-": standard output): open, write, commit.
    static bool writeAll(const QString &path, const QByteArray &bytes, QString *error);
    ~OutputFile(); ///< removes the temporary file unless commit() succeeded
    OutputFile(const OutputFile &) = delete;
    OutputFile &operator=(const OutputFile &) = delete;

    /// The stream to write to (stdio-buffered); check ok() or commit() for errors.
    [[nodiscard]] std::FILE *stream() const { return m_stream; }
    /// The file a writer that needs a path (SQLite) writes instead of the target; empty for stdout
    /// and devices. stream() is closed once this is asked for.
    QString workingPath();
    bool write(const char *data, std::size_t size);
    bool write(const QByteArray &bytes) { return write(bytes.constData(), std::size_t(bytes.size())); }
    /// False once a write failed (its reason is kept for commit()).
    [[nodiscard]] bool ok() const;
    /// Flushes, syncs and closes; renames the temporary file over the target. False with the
    /// reason ("No space left on device", "File too large") and nothing left at the target.
    bool commit(QString *error);
    /// "standard output" or the path, for messages.
    [[nodiscard]] QString displayName() const;
    [[nodiscard]] bool isStandardOutput() const { return m_kind == Kind::StandardOutput; }
    /// For a failure message: "; nothing is left at PATH" when the target is a file (it was never
    /// touched), empty for standard output and devices.
    [[nodiscard]] QString failureNote() const;

    /// Marks a file (a lab database) as one no output may be written onto, with its journal files.
    static void protect(const QString &path);
    static void unprotect(const QString &path);
    /// Null when `path` may be written; else why not.
    static QString refusal(const QString &path);
    /// Once per process: ignore SIGXFSZ (a file-size limit then fails a write with EFBIG instead of
    /// killing the process), and remove temporary outputs on SIGTERM, SIGINT and SIGHUP.
    static void installSignalHandlers();
    /// The errno of the last failed write to standard output through an OutputFile, or 0.
    static int standardOutputError();
    /// What an I/O error writing `path` most likely was, for a library that does not say (SQLite's
    /// "disk I/O error"): the file-size limit reached, the disk full; empty when neither.
    static QString likelyCause(const QString &path);
    /// Free bytes on the file system holding `path` (or its folder); -1 when unknown.
    static qint64 freeBytes(const QString &path);

private:
    enum class Kind { StandardOutput, InPlace, Replaced };
    OutputFile() = default;
    bool fail(int error);
    void discard();

    Kind m_kind = Kind::StandardOutput;
    QString m_target;
    QString m_temporary;
    std::FILE *m_stream = nullptr;
    bool m_mustBeNew = false;
    bool m_committed = false;
    QString m_error;
};

/// strerror(errno) as a QString, for messages.
QString systemError(int error);

} // namespace imulab::platform
