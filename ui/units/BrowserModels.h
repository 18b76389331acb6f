#pragma once

#include "store/Entities.h"

#include <QAbstractTableModel>
#include <QSqlDatabase>

#include <vector>

namespace imulab::ui {

/// The units of the lab database on the GUI connection: serial, model, manufacturer, full scales
/// (m/s², °/s), notes, added. Filtered and sorted through a QSortFilterProxyModel in the browser.
class UnitsModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { Serial, Model, Manufacturer, AccelRange, GyroRange, Notes, Created, ColumnCount };
    using QAbstractTableModel::QAbstractTableModel;
    bool reload(const QSqlDatabase &db, QString *error = nullptr);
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
    bool reload(const QSqlDatabase &db, qint64 unitId, QString *error = nullptr);
    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
    [[nodiscard]] const store::Session &session(int row) const { return m_sessions[static_cast<std::size_t>(row)]; }

private:
    std::vector<store::Session> m_sessions;
};

/// A session's recordings (or a unit's, when no session is chosen) with the step each belongs to:
/// id, step, status, duration (min), samples, rate (Hz), missing samples, faces, notes.
class RecordingsModel : public QAbstractTableModel
{
    Q_OBJECT
public:
    enum Column { Id, Step, Status, Duration, Samples, Rate, Missing, Segments, Notes, ColumnCount };
    using QAbstractTableModel::QAbstractTableModel;
    bool reload(const QSqlDatabase &db, qint64 unitId, std::optional<qint64> sessionId, QString *error = nullptr);
    [[nodiscard]] int rowCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex &parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
    [[nodiscard]] const store::Recording &recording(int row) const { return m_rows[static_cast<std::size_t>(row)].recording; }

private:
    struct Row
    {
        store::Recording recording;
        QString stepKind;
        QStringList faces;
    };
    std::vector<Row> m_rows;
};

/// Changes a unit's notes (audited by the repository with before and after).
bool setUnitNotes(const QSqlDatabase &db, qint64 unitId, const QString &notes, const QString &actor, QString *error);

} // namespace imulab::ui
