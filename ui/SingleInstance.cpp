#include "SingleInstance.h"

#include <QCryptographicHash>
#include <QFileInfo>
#include <QLocalServer>
#include <QLocalSocket>
#include <QLoggingCategory>

#include <unistd.h>

Q_LOGGING_CATEGORY(lcInstance, "imulab.ui.instance")

namespace imulab::ui {

namespace {
constexpr int kTimeoutMs = 1500;
} // namespace

QString SingleInstance::serverNameFor(const QString &databasePath)
{
    const QFileInfo info(databasePath);
    const QString canonical = info.exists() ? info.canonicalFilePath() : info.absoluteFilePath();
    const QByteArray digest = QCryptographicHash::hash(canonical.toUtf8(), QCryptographicHash::Sha256).toHex().left(16);
    return QStringLiteral("imulab-%1-%2").arg(::getuid()).arg(QString::fromLatin1(digest));
}

SingleInstance::SingleInstance(const QString &databasePath, QObject *parent) : QObject(parent), m_name(serverNameFor(databasePath)) {}

bool SingleInstance::forward(const QStringList &message)
{
    QLocalSocket socket;
    socket.connectToServer(m_name);
    if (!socket.waitForConnected(kTimeoutMs))
        return false;
    socket.write(message.join(QLatin1Char('\n')).toUtf8() + "\n\n");
    const bool sent = socket.waitForBytesWritten(kTimeoutMs);
    socket.disconnectFromServer();
    return sent;
}

bool SingleInstance::listen(QString *why)
{
    m_server = new QLocalServer(this);
    m_server->setSocketOptions(QLocalServer::UserAccessOption);
    if (!m_server->listen(m_name)) {
        // Nobody answered forward(): the name is a crashed window's leftover.
        QLocalServer::removeServer(m_name);
        if (!m_server->listen(m_name)) {
            if (why)
                *why = m_server->errorString();
            return false;
        }
    }
    connect(m_server, &QLocalServer::newConnection, this, [this] {
        while (QLocalSocket *s = m_server->nextPendingConnection()) {
            auto buffer = std::make_shared<QByteArray>();
            connect(s, &QLocalSocket::readyRead, s, [this, s, buffer] {
                buffer->append(s->readAll());
                if (!buffer->endsWith("\n\n"))
                    return;
                const QStringList message = QString::fromUtf8(buffer->chopped(2)).split(QLatin1Char('\n'));
                qCInfo(lcInstance) << "a second start asked:" << message;
                buffer->clear();
                Q_EMIT messageReceived(message);
            });
            connect(s, &QLocalSocket::disconnected, s, &QObject::deleteLater);
        }
    });
    return true;
}

} // namespace imulab::ui
