#include "lab/LabDatabase.h"

#include "store/Database.h"
#include "store/UnitRepository.h"

#include <QDir>
#include <QFileInfo>
#include <QSettings>

Q_LOGGING_CATEGORY(lcLabDb, "imulab.ui.database", QtInfoMsg)

namespace imulab::ui {

namespace {
const QString kPathKey = QStringLiteral("database/path");
}

LabDatabase::LabDatabase(QObject *parent) : QObject(parent) {}

LabDatabase::~LabDatabase() = default;

bool LabDatabase::mustOpenReadOnly(const QString &path)
{
    // QFileInfo asks access(2), so this is the process's own right (root may write a 0444 file).
    const QFileInfo file(path);
    return file.exists() && (!file.isWritable() || !QFileInfo(file.absolutePath()).isWritable());
}

bool LabDatabase::open(const QString &path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    store::OpenOptions options;
    options.readOnly = mustOpenReadOnly(absolute);
    if (!options.readOnly)
        QDir().mkpath(QFileInfo(absolute).absolutePath());
    QString error;
    auto c = store::Connection::open(absolute, options, &error);
    if (!c) {
        m_error = tr("Cannot open the lab database %1: %2").arg(QDir::toNativeSeparators(absolute), error);
        qCWarning(lcLabDb).noquote() << m_error;
        Q_EMIT errorOccurred(m_error);
        return false;
    }
    m_connection = std::move(c);
    m_error.clear();
    QSettings().setValue(kPathKey, absolute);
    qCDebug(lcLabDb).noquote() << "opened" << absolute << (options.readOnly ? "read-only" : "read-write");
    Q_EMIT opened(absolute);
    Q_EMIT changed();
    return true;
}

bool LabDatabase::isReadOnly() const { return m_connection && m_connection->isReadOnly(); }

QString LabDatabase::path() const { return m_connection ? m_connection->path() : QString(); }

bool LabDatabase::isEmpty() const
{
    if (!m_connection)
        return false;
    return store::UnitRepository(*m_connection, {}).count() == 0;
}

QString LabDatabase::rememberedPath()
{
    const QString p = QSettings().value(kPathKey).toString();
    return p.isEmpty() ? store::defaultDatabasePath() : p;
}

void LabDatabase::notifyChanged() { Q_EMIT changed(); }

} // namespace imulab::ui
