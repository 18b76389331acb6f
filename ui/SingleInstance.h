#pragma once

#include <QObject>
#include <QStringList>

class QLocalServer;

namespace imulab::ui {

/// One window per lab database: the first start listens on a local socket named for the database
/// (and the user); a second start on the same file hands what it was asked to do (come to the
/// front, files to import) to the first and ends, so two windows never write one file.
class SingleInstance : public QObject
{
    Q_OBJECT
public:
    explicit SingleInstance(const QString &databasePath, QObject *parent = nullptr);

    /// Another window holds the database: `message` was delivered to it (true). False when none
    /// answers (then listen()).
    bool forward(const QStringList &message);
    /// Becomes the database's window; a socket left by a window that crashed is taken over.
    /// False with why when the name cannot be held.
    bool listen(QString *why);
    [[nodiscard]] QString serverName() const { return m_name; }
    /// The socket name for a database file: its canonical path hashed, per user.
    static QString serverNameFor(const QString &databasePath);

Q_SIGNALS:
    /// A second start's request: "raise", then the files it was given.
    void messageReceived(const QStringList &message);

private:
    QString m_name;
    QLocalServer *m_server = nullptr;
};

} // namespace imulab::ui
