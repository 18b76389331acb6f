#include "units/BrowserModels.h"
#include "lab/DisplayNames.h"

#include "procedure/Campaign.h"
#include "store/RecordingRepository.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"
#include "units/Units.h"

#include <QCoreApplication>
#include <QLocale>

#include <map>

namespace imulab::ui {

namespace {
/// "a xyz · g xyz · temp", "a xyz", "g z": short enough for a column, every channel named.
QString channelsText(ChannelMask m)
{
    QStringList parts;
    for (const auto &[first, letter] : {std::pair{0, QStringLiteral("a")}, std::pair{3, QStringLiteral("g")}}) {
        QString axes;
        for (int k = 0; k < 3; ++k)
            if (m & valueChannelBit(first + k))
                axes += QLatin1Char("xyz"[k]);
        if (!axes.isEmpty())
            parts << letter + QLatin1Char(' ') + axes;
    }
    if (m & kTemperatureChannel)
        parts << QCoreApplication::translate("imulab::ui::RecordingsModel", "temp");
    return parts.join(QStringLiteral(" · "));
}
} // namespace


namespace {
QString range(const std::optional<double> &v, double scale, int digits)
{
    return v ? QStringLiteral("± %1").arg(QLocale().toString(*v * scale, 'f', digits)) : QString();
}

/// A stored UTC time to the minute, as the tables show it.
QString when(QString t) { return t.left(16).replace(QLatin1Char('T'), QLatin1Char(' ')); }
} // namespace

// ---- units

bool UnitsModel::reload(const store::Connection *db, QString *error)
{
    beginResetModel();
    QString e;
    m_units = db ? store::UnitRepository(*db, {}).all(&e) : std::vector<store::Unit>{};
    endResetModel();
    if (error)
        *error = e;
    return e.isEmpty();
}

int UnitsModel::rowCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : static_cast<int>(m_units.size()); }
int UnitsModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

int UnitsModel::rowOf(qint64 unitId) const
{
    for (std::size_t i = 0; i < m_units.size(); ++i)
        if (m_units[i].id == unitId)
            return static_cast<int>(i);
    return -1;
}

QVariant UnitsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    const auto &u = unit(index.row());
    if (role == Qt::UserRole)
        return u.id;
    if (role == Qt::ToolTipRole && index.column() == Notes)
        return u.notes;
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Serial: return u.serial;
    case Model: return u.model;
    case Manufacturer: return u.manufacturer;
    case AccelRange: return range(u.accelRange, 1.0 / units::kStandardGravity, 1);
    case GyroRange: return range(u.gyroRange, 1.0 / units::kDegreePerSecond, 0);
    case Notes: return u.notes.section(QLatin1Char('\n'), 0, 0);
    case Created: return u.createdAt.left(16).replace(QLatin1Char('T'), QLatin1Char(' '));
    }
    return {};
}

QVariant UnitsModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (o != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case AccelRange: return tr("Accelerometer full scale, ± g (standard gravity, 9.80665 m/s²)");
        case GyroRange: return tr("Gyroscope full scale, ± °/s");
        case Created: return tr("When the unit was added to the lab database (UTC)");
        }
        return {};
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Serial: return tr("Serial");
    case Model: return tr("Model");
    case Manufacturer: return tr("Manufacturer");
    case AccelRange: return tr("Accel range (g)");
    case GyroRange: return tr("Gyro range (°/s)");
    case Notes: return tr("Notes");
    case Created: return tr("Added (UTC)");
    }
    return {};
}

// ---- sessions

bool SessionsModel::reload(const store::Connection *db, qint64 unitId, QString *error)
{
    beginResetModel();
    QString e;
    m_sessions.clear();
    if (db && unitId > 0) {
        store::SessionFilter f;
        f.unitId = unitId;
        m_sessions = store::SessionRepository(*db, {}).list(f, &e);
    }
    endResetModel();
    if (error)
        *error = e;
    return e.isEmpty();
}

int SessionsModel::rowCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : static_cast<int>(m_sessions.size()); }
int SessionsModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant SessionsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    const auto &s = session(index.row());
    if (role == Qt::UserRole)
        return s.id;
    if (role == Qt::ToolTipRole && index.column() == Notes && !s.notes.isEmpty())
        return s.notes;
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Id: return s.id;
    case Status: return statusName(s.status);
    case Operator: return s.operatorName;
    case Started: return when(s.startedAt);
    case Ended: return when(s.endedAt);
    case StepsDone: return procedure::campaignSummary(s);
    case Notes: return s.notes;
    }
    return {};
}

QVariant SessionsModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (o != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole && section == StepsDone)
        return tr("Steps done or skipped, of all steps, and the one running or next");
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Id: return tr("#");
    case Status: return tr("Status");
    case Operator: return tr("Operator");
    case Started: return tr("Started (UTC)");
    case Ended: return tr("Ended (UTC)");
    case StepsDone: return tr("Campaign");
    case Notes: return tr("Notes");
    }
    return {};
}

// ---- steps

bool StepsModel::reload(const store::Connection *db, qint64 sessionId, QString *error)
{
    beginResetModel();
    QString e;
    m_sessionId = 0;
    m_steps.clear();
    if (db && sessionId > 0) {
        if (auto s = store::SessionRepository(*db, {}).byId(sessionId, &e)) {
            m_sessionId = sessionId;
            m_steps = std::move(s->steps);
        }
    }
    endResetModel();
    if (error)
        *error = e;
    return e.isEmpty();
}

int StepsModel::rowCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : static_cast<int>(m_steps.size()); }
int StepsModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

Qt::ItemFlags StepsModel::flags(const QModelIndex &index) const
{
    const Qt::ItemFlags f = QAbstractTableModel::flags(index);
    return index.isValid() && index.column() == Notes && m_editable ? f | Qt::ItemIsEditable : f;
}

QVariant StepsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    const auto &s = step(index.row());
    if (role == Qt::UserRole)
        return s.id;
    if (index.column() == Notes && (role == Qt::EditRole || (role == Qt::ToolTipRole && !s.notes.isEmpty())))
        return s.notes;
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Position: return s.position;
    case Kind: return stepKindName(s.kind);
    case Status: return statusName(s.status);
    case Started: return when(s.startedAt);
    case Ended: return when(s.endedAt);
    case Notes: return s.notes.section(QLatin1Char('\n'), 0, 0);
    }
    return {};
}

namespace {
/// An edit of a Notes cell: stored through `store` first, then shown; the model's signals say which.
template <typename Model>
bool editNotes(Model *model, const QModelIndex &index, const QVariant &value, int role, qint64 id, QString &notes,
               const StepsModel::NotesStore &store)
{
    if (!index.isValid() || index.column() != Model::Notes || role != Qt::EditRole)
        return false;
    const QString text = value.toString();
    if (text == notes)
        return true;
    QString error = QCoreApplication::translate("imulab::ui::StepsModel", "the lab database is not open");
    if (!store || !store(id, text, &error)) {
        Q_EMIT model->saveFailed(index.row(), error);
        return false;
    }
    notes = text;
    Q_EMIT model->dataChanged(index, index, {Qt::DisplayRole, Qt::EditRole, Qt::ToolTipRole});
    Q_EMIT model->notesSaved(index.row());
    return true;
}
} // namespace

bool StepsModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (!index.isValid())
        return false;
    auto &s = m_steps[static_cast<std::size_t>(index.row())];
    return editNotes(this, index, value, role, s.id, s.notes, m_store);
}

Qt::ItemFlags RecordingsModel::flags(const QModelIndex &index) const
{
    const Qt::ItemFlags f = QAbstractTableModel::flags(index);
    return index.isValid() && index.column() == Notes && m_editable ? f | Qt::ItemIsEditable : f;
}

bool RecordingsModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (!index.isValid())
        return false;
    auto &r = m_rows[static_cast<std::size_t>(index.row())].recording;
    return editNotes(this, index, value, role, r.id, r.notes, m_store);
}

QVariant StepsModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (o != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Position: return tr("Order of the step in the procedure");
        case Notes: return tr("Double-click or F2 to edit; Enter stores the notes, and the audit log keeps the text before and after");
        }
        return {};
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Position: return tr("#");
    case Kind: return tr("Step");
    case Status: return tr("Status");
    case Started: return tr("Started (UTC)");
    case Ended: return tr("Ended (UTC)");
    case Notes: return tr("Notes");
    }
    return {};
}

// ---- recordings

bool RecordingsModel::reload(const store::Connection *db, qint64 unitId, std::optional<qint64> sessionId, QString *error)
{
    beginResetModel();
    QString e;
    m_rows.clear();
    if (db && unitId > 0) {
        store::RecordingFilter f;
        f.unitId = unitId;
        f.sessionId = sessionId;
        store::RecordingRepository repo(*db, {});
        std::map<qint64, store::StepKind> stepKinds;
        store::SessionFilter sf;
        sf.unitId = unitId;
        for (const auto &s : store::SessionRepository(*db, {}).list(sf, &e))
            for (const auto &st : s.steps)
                stepKinds[st.id] = st.kind;
        for (auto &r : repo.list(f, &e)) {
            Row row;
            if (const auto kind = r.stepId ? stepKinds.find(*r.stepId) : stepKinds.end(); kind != stepKinds.end())
                row.stepKind = kind->second;
            for (const auto &seg : repo.segments(r.id))
                row.faces << seg.label;
            row.recording = std::move(r);
            m_rows.push_back(std::move(row));
        }
    }
    endResetModel();
    if (error)
        *error = e;
    return e.isEmpty();
}

int RecordingsModel::rowCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : static_cast<int>(m_rows.size()); }
int RecordingsModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant RecordingsModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid())
        return {};
    const auto &row = m_rows[static_cast<std::size_t>(index.row())];
    const auto &r = row.recording;
    if (role == Qt::UserRole)
        return r.id;
    if (role == Qt::TextAlignmentRole && (index.column() == Duration || index.column() == Samples || index.column() == Rate ||
                                          index.column() == Missing))
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && index.column() == Status && !r.error.isEmpty())
        return r.error;
    if (index.column() == Notes && (role == Qt::EditRole || (role == Qt::ToolTipRole && !r.notes.isEmpty())))
        return r.notes;
    if (role != Qt::DisplayRole)
        return {};
    const QLocale l;
    switch (index.column()) {
    case Id: return r.id;
    case Step: return row.stepKind ? stepKindName(*row.stepKind) : QString();
    case Status: return statusName(r.status);
    case Duration: return r.tFirst && r.tLast ? l.toString((*r.tLast - *r.tFirst) / 60.0, 'f', 1) : QString();
    case Samples: return l.toString(r.sampleCount);
    case Rate: return l.toString(r.sampleRate, 'f', 1);
    case Channels: return channelsText(r.valueChannels());
    case Missing: return l.toString(r.counters.missingSamples);
    case Segments: return row.faces.join(QLatin1Char(' '));
    case Notes: return r.notes.section(QLatin1Char('\n'), 0, 0);
    }
    return {};
}

QVariant RecordingsModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (o != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        switch (section) {
        case Duration: return tr("Time from the first to the last stored sample, minutes");
        case Samples: return tr("Samples stored");
        case Rate: return tr("Nominal sample rate, Hz");
        case Channels: return tr("The channels the recording holds: accelerometer (a), gyro (g) axes and temperature");
        case Missing: return tr("Samples that never arrived (counter gaps, link losses)");
        case Segments: return tr("Labelled positions of a six-position recording");
        }
        return {};
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Id: return tr("#");
    case Step: return tr("Step");
    case Status: return tr("Status");
    case Duration: return tr("Duration (min)");
    case Samples: return tr("Samples");
    case Rate: return tr("Rate (Hz)");
    case Channels: return tr("Channels");
    case Missing: return tr("Missing");
    case Segments: return tr("Positions");
    case Notes: return tr("Notes");
    }
    return {};
}

// ---- changes

bool setUnitNotes(const store::Connection &db, qint64 unitId, const QString &notes, const QString &actor, QString *error)
{
    store::UnitRepository repo(db, actor);
    auto u = repo.byId(unitId, error);
    if (!u)
        return false;
    u->notes = notes;
    return repo.update(*u, error);
}

} // namespace imulab::ui
