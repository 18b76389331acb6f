#pragma once

#include "store/Entities.h"

#include <QAbstractTableModel>

#include <functional>
#include <vector>

namespace imulab::store {
class Connection;
}

namespace imulab::ui {

/// The units of the lab database on the GUI connection: serial, model, manufacturer, full scales
/// (m/s², °/s), notes, added. Filtered and sorted through a QSortFilterProxyModel in the browser.
class UnitsModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { Serial, Model, Manufacturer, AccelRange, GyroRange, Notes, Created, ColumnCount };
    using QAbstractTableModel::QAbstractTableModel;
    /// The units of `db` (none when it is null).
    bool reload(const store::Connection *db, QString *error = nullptr);
    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
    [[nodiscard]] const store::Unit &unit(int row) const { return m_units[static_cast<std::size_t>(row)]; }
    [[nodiscard]] int rowOf(qint64 unitId) const;

private:
    std::vector<store::Unit> m_units;
};

/// One unit's test sessions: id, status, operator, start, end, steps done, notes.
class SessionsModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { Id, Status, Operator, Started, Ended, StepsDone, Notes, ColumnCount };
    using QAbstractTableModel::QAbstractTableModel;
    bool reload(const store::Connection *db, qint64 unitId, QString *error = nullptr);
    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
    [[nodiscard]] const store::Session &session(int row) const { return m_sessions[static_cast<std::size_t>(row)]; }

private:
    std::vector<store::Session> m_sessions;
};

/// A session's steps in order: position, kind, status, started and ended (UTC), notes. The notes are
/// editable in place: setData hands them to the notes store (which audits them) and reports the outcome
/// through notesSaved or saveFailed, since a view's editor has no other way to hear of it. The store is
/// a function rather than a database handle kept here, so a reopened lab database is never written
/// through a stale connection.
class StepsModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { Position, Kind, Status, Started, Ended, Notes, ColumnCount };
    using NotesStore = std::function<bool(qint64 stepId, const QString &notes, QString *error)>;
    using QAbstractTableModel::QAbstractTableModel;
    /// The steps of `sessionId` (none for 0).
    bool reload(const store::Connection *db, qint64 sessionId, QString *error = nullptr);
    void setNotesStore(NotesStore store) { m_store = std::move(store); }
    /// Off for a read-only lab database: the notes column is not editable.
    void setEditable(bool editable) { m_editable = editable; }
    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    [[nodiscard]] const store::Step &step(int row) const { return m_steps[static_cast<std::size_t>(row)]; }
    [[nodiscard]] qint64 sessionId() const { return m_sessionId; }

Q_SIGNALS:
    void notesSaved(int row);
    void saveFailed(int row, const QString &message);

private:
    NotesStore m_store;
    bool m_editable = true;
    qint64 m_sessionId = 0;
    std::vector<store::Step> m_steps;
};

/// A session's recordings (or a unit's, when no session is chosen) with the step each belongs to:
/// id, step, status, duration (min), samples, rate (Hz), missing samples, faces, notes.
class RecordingsModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { Id, Step, Status, Duration, Samples, Rate, Channels, Missing, Segments, Notes, ColumnCount };
    using NotesStore = StepsModel::NotesStore;
    using QAbstractTableModel::QAbstractTableModel;
    bool reload(const store::Connection *db, qint64 unitId, std::optional<qint64> sessionId, QString *error = nullptr);
    void setNotesStore(NotesStore store) { m_store = std::move(store); }
    /// Off for a read-only lab database: the notes column is not editable.
    void setEditable(bool editable) { m_editable = editable; }
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex &index) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
    [[nodiscard]] const store::Recording &recording(int row) const { return m_rows[static_cast<std::size_t>(row)].recording; }

Q_SIGNALS:
    void notesSaved(int row);
    void saveFailed(int row, const QString &message);

private:
    NotesStore m_store;
    bool m_editable = true;
    struct Row
    {
        store::Recording recording;
        std::optional<store::StepKind> stepKind;
        QStringList faces;
    };
    std::vector<Row> m_rows;
};

/// Changes a unit's notes (audited by the repository with before and after).
bool setUnitNotes(const store::Connection &db, qint64 unitId, const QString &notes, const QString &actor, QString *error);

} // namespace imulab::ui
