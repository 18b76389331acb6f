#pragma once

#include <QLoggingCategory>
#include <QObject>
#include <QString>

#include <memory>

Q_DECLARE_LOGGING_CATEGORY(lcLabDb)

namespace imulab::store {
class Connection;
}

namespace imulab::ui {

/// The lab database the GUI works on: one store::Connection owned by the GUI thread (the models and
/// the browser read through it), the file's path remembered in QSettings ("database/path").
/// Writers (the recorder, the demo builder) open connections of their own on their own threads and
/// call notifyChanged() when they are done, so the views reload.
/// A file this process may not write, or one in a folder it may not write (SQLite needs to create its
/// -wal and -shm there), is opened read-only: the views read it, and whatever would write asks
/// isReadOnly() first, so the user sees it disabled instead of "attempt to write a readonly database".
class LabDatabase : public QObject
{
    Q_OBJECT
public:
    explicit LabDatabase(QObject *parent = nullptr);
    ~LabDatabase() override;

    /// Opens (creating or migrating) the file, read-only when mustOpenReadOnly() says so; on failure keeps
    /// the previous one and emits errorOccurred once.
    bool open(const QString &path);
    [[nodiscard]] bool isOpen() const { return m_connection != nullptr; }
    [[nodiscard]] bool isReadOnly() const;
    /// True for an existing file this process cannot write, or whose folder it cannot write.
    static bool mustOpenReadOnly(const QString &path);
    [[nodiscard]] QString path() const;
    /// The GUI thread's connection, for the store's repositories and readers; null when none is open.
    [[nodiscard]] store::Connection *connection() const { return m_connection.get(); }
    [[nodiscard]] QString lastError() const { return m_error; }
    /// True when the file holds no unit yet (the first start: offer the demo).
    [[nodiscard]] bool isEmpty() const;

    /// The path opened last time, else store::defaultDatabasePath().
    static QString rememberedPath();

public Q_SLOTS:
    void notifyChanged();

Q_SIGNALS:
    void opened(const QString &path);
    void changed();
    void errorOccurred(const QString &message);

private:
    std::unique_ptr<store::Connection> m_connection;
    QString m_error;
};

} // namespace imulab::ui
