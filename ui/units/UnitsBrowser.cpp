#include "units/UnitsBrowser.h"

#include "lab/LabDatabase.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"
#include "units/BrowserModels.h"

#include <QAction>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace imulab::ui {

namespace {
QTableView *makeView(QAbstractItemModel *model, QWidget *parent, const QString &name)
{
    auto *v = new QTableView(parent);
    v->setObjectName(name);
    v->setModel(model);
    v->setSelectionBehavior(QAbstractItemView::SelectRows);
    v->setSelectionMode(QAbstractItemView::SingleSelection);
    v->setAlternatingRowColors(true);
    v->verticalHeader()->hide();
    v->horizontalHeader()->setStretchLastSection(true);
    v->setEditTriggers(QAbstractItemView::NoEditTriggers);
    return v;
}
} // namespace

UnitsBrowser::UnitsBrowser(LabDatabase *database, QWidget *parent)
    : QWidget(parent), m_database(database), m_units(new UnitsModel(this)), m_proxy(new QSortFilterProxyModel(this)),
      m_sessions(new SessionsModel(this)), m_recordings(new RecordingsModel(this))
{
    setObjectName(QStringLiteral("unitsBrowser"));
    m_proxy->setSourceModel(m_units);
    m_proxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
    m_proxy->setFilterKeyColumn(-1);
    m_proxy->setSortCaseSensitivity(Qt::CaseInsensitive);

    m_search = new QLineEdit(this);
    m_search->setObjectName(QStringLiteral("unitSearch"));
    m_search->setPlaceholderText(tr("Search units: serial, model, manufacturer, notes (Ctrl+F)"));
    m_search->setClearButtonEnabled(true);
    auto *find = new QAction(this);
    find->setShortcut(QKeySequence::Find);
    find->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(find, &QAction::triggered, m_search, [this] { m_search->setFocus(); m_search->selectAll(); });
    addAction(find);
    connect(m_search, &QLineEdit::textChanged, this, &UnitsBrowser::setFilter);

    m_unitView = makeView(m_proxy, this, QStringLiteral("unitsView"));
    m_unitView->setSortingEnabled(true);
    m_unitView->sortByColumn(UnitsModel::Serial, Qt::AscendingOrder);
    m_sessionView = makeView(m_sessions, this, QStringLiteral("sessionsView"));
    m_recordingView = makeView(m_recordings, this, QStringLiteral("recordingsView"));
    m_results = new QTableWidget(0, 5, this);
    m_results->setObjectName(QStringLiteral("resultsTable"));
    m_results->setHorizontalHeaderLabels({tr("#"), tr("Kind"), tr("Created (UTC)"), tr("Inputs"), tr("Software")});
    m_results->verticalHeader()->hide();
    m_results->horizontalHeader()->setStretchLastSection(true);
    m_results->setEditTriggers(QAbstractItemView::NoEditTriggers);

    m_unitTitle = new QLabel(this);
    m_unitTitle->setObjectName(QStringLiteral("unitTitle"));
    m_notes = new QPlainTextEdit(this);
    m_notes->setObjectName(QStringLiteral("unitNotes"));
    m_notes->setPlaceholderText(tr("Notes on this unit: mounting, history, anything a reviewer should know"));
    m_notes->setMaximumHeight(70);
    m_saveNotes = new QPushButton(tr("Save notes"), this);
    m_saveNotes->setObjectName(QStringLiteral("saveNotes"));
    m_saveNotes->setShortcut(QKeySequence::Save);
    m_saveNotes->setToolTip(tr("Store the notes (Ctrl+S); the change is kept in the audit log"));
    connect(m_saveNotes, &QPushButton::clicked, this, [this] { saveNotes(m_notes->toPlainText()); });
    m_review = new QPushButton(tr("Review recording"), this);
    m_review->setObjectName(QStringLiteral("reviewButton"));
    m_review->setToolTip(tr("Open the selected recording in the Review tab (Enter)"));
    connect(m_review, &QPushButton::clicked, this, [this] {
        if (currentRecording() > 0)
            Q_EMIT reviewRequested(currentRecording());
    });
    connect(m_recordingView, &QTableView::activated, this, [this] {
        if (currentRecording() > 0)
            Q_EMIT reviewRequested(currentRecording());
    });
    m_delete = new QPushButton(tr("Delete recording…"), this);
    m_delete->setObjectName(QStringLiteral("deleteRecording"));
    m_delete->setToolTip(tr("Delete the selected recording and its samples, after a confirmation; the audit log keeps a note"));
    connect(m_delete, &QPushButton::clicked, this, [this] { deleteCurrentRecording(true); });

    auto *left = new QWidget(this);
    auto *lc = new QVBoxLayout(left);
    lc->setContentsMargins(0, 0, 0, 0);
    lc->addWidget(m_search);
    lc->addWidget(m_unitView, 1);

    auto *right = new QWidget(this);
    auto *rc = new QVBoxLayout(right);
    rc->setContentsMargins(0, 0, 0, 0);
    rc->addWidget(m_unitTitle);
    auto *notesRow = new QHBoxLayout;
    notesRow->addWidget(m_notes, 1);
    notesRow->addWidget(m_saveNotes, 0, Qt::AlignTop);
    rc->addLayout(notesRow);
    auto *sessionsBox = new QGroupBox(tr("Sessions"), right);
    (new QVBoxLayout(sessionsBox))->addWidget(m_sessionView);
    auto *recBox = new QGroupBox(tr("Recordings of the session"), right);
    auto *recColumn = new QVBoxLayout(recBox);
    recColumn->addWidget(m_recordingView, 1);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_review);
    buttons->addStretch(1);
    buttons->addWidget(m_delete);
    recColumn->addLayout(buttons);
    auto *resBox = new QGroupBox(tr("Results of the session"), right);
    (new QVBoxLayout(resBox))->addWidget(m_results);
    auto *vsplit = new QSplitter(Qt::Vertical, right);
    vsplit->addWidget(sessionsBox);
    vsplit->addWidget(recBox);
    vsplit->addWidget(resBox);
    vsplit->setStretchFactor(0, 1);
    vsplit->setStretchFactor(1, 2);
    vsplit->setStretchFactor(2, 1);
    rc->addWidget(vsplit, 1);

    auto *split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(left);
    split->addWidget(right);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);
    split->setSizes({600, 900});
    auto *top = new QVBoxLayout(this);
    top->addWidget(split);

    connect(m_unitView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &UnitsBrowser::unitChanged);
    connect(m_sessionView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &UnitsBrowser::sessionChanged);
    connect(m_recordingView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this] {
        m_review->setEnabled(currentRecording() > 0);
        m_delete->setEnabled(currentRecording() > 0);
    });
    if (m_database)
        connect(m_database, &LabDatabase::changed, this, &UnitsBrowser::reload);
    reload();
}

void UnitsBrowser::reload()
{
    const qint64 unit = currentUnit();
    QString error;
    if (!m_units->reload(m_database && m_database->isOpen() ? m_database->db() : QSqlDatabase(), &error))
        Q_EMIT problem(error);
    for (int c = 0; c < UnitsModel::Notes; ++c)
        m_unitView->resizeColumnToContents(c);
    if (unit > 0)
        selectUnit(unit);
    else if (m_proxy->rowCount() > 0)
        m_unitView->setCurrentIndex(m_proxy->index(0, 0));
    else
        unitChanged();
}

void UnitsBrowser::setFilter(const QString &text)
{
    if (m_search->text() != text)
        m_search->setText(text);
    m_proxy->setFilterFixedString(text);
    if (!m_unitView->currentIndex().isValid() && m_proxy->rowCount() > 0)
        m_unitView->setCurrentIndex(m_proxy->index(0, 0));
}

void UnitsBrowser::selectUnit(qint64 unitId)
{
    const int row = m_units->rowOf(unitId);
    if (row < 0)
        return;
    const QModelIndex i = m_proxy->mapFromSource(m_units->index(row, 0));
    if (i.isValid()) {
        m_unitView->setCurrentIndex(i);
        unitChanged();
    }
}

qint64 UnitsBrowser::currentUnit() const
{
    const QModelIndex i = m_unitView->currentIndex();
    return i.isValid() ? m_proxy->data(i, Qt::UserRole).toLongLong() : 0;
}

qint64 UnitsBrowser::currentSession() const
{
    const QModelIndex i = m_sessionView->currentIndex();
    return i.isValid() ? m_sessions->data(i, Qt::UserRole).toLongLong() : 0;
}

qint64 UnitsBrowser::currentRecording() const
{
    const QModelIndex i = m_recordingView->currentIndex();
    return i.isValid() ? m_recordings->data(i, Qt::UserRole).toLongLong() : 0;
}

void UnitsBrowser::selectRecordingRow(int row) { m_recordingView->setCurrentIndex(m_recordings->index(row, 0)); }

void UnitsBrowser::unitChanged()
{
    const qint64 id = currentUnit();
    const int row = m_units->rowOf(id);
    if (row >= 0) {
        const auto &u = m_units->unit(row);
        m_unitTitle->setText(tr("<b>%1</b> %2 %3").arg(u.serial.toHtmlEscaped(), u.model.toHtmlEscaped(), u.manufacturer.toHtmlEscaped()));
        m_notes->setPlainText(u.notes);
    } else {
        m_unitTitle->setText(m_units->rowCount() ? tr("Choose a unit") : tr("No units yet: record one in the Live tab, or create the demo (File menu)"));
        m_notes->clear();
    }
    m_notes->setEnabled(row >= 0);
    m_saveNotes->setEnabled(row >= 0);
    const qint64 session = currentSession();
    QString error;
    if (!m_sessions->reload(m_database && m_database->isOpen() ? m_database->db() : QSqlDatabase(), id, &error))
        Q_EMIT problem(error);
    m_sessionView->resizeColumnsToContents();
    int pick = m_sessions->rowCount() - 1;
    for (int r = 0; r < m_sessions->rowCount(); ++r)
        if (m_sessions->session(r).id == session)
            pick = r;
    if (pick >= 0)
        m_sessionView->setCurrentIndex(m_sessions->index(pick, 0));
    sessionChanged();
}

void UnitsBrowser::sessionChanged()
{
    const qint64 sid = currentSession();
    QString error;
    if (!m_recordings->reload(m_database && m_database->isOpen() ? m_database->db() : QSqlDatabase(), currentUnit(),
                              sid > 0 ? std::optional<qint64>(sid) : std::nullopt, &error))
        Q_EMIT problem(error);
    m_recordingView->resizeColumnsToContents();
    if (m_recordings->rowCount() > 0)
        m_recordingView->setCurrentIndex(m_recordings->index(0, 0));
    m_review->setEnabled(currentRecording() > 0);
    m_delete->setEnabled(currentRecording() > 0);
    fillResults();
}

void UnitsBrowser::fillResults()
{
    m_results->setRowCount(0);
    if (!m_database || !m_database->isOpen() || currentUnit() <= 0)
        return;
    const qint64 sid = currentSession();
    for (const auto &r : store::ResultRepository(m_database->db(), {}).forUnit(currentUnit(), true)) {
        if (sid > 0 && r.sessionId != sid)
            continue;
        const int row = m_results->rowCount();
        m_results->insertRow(row);
        QStringList inputs;
        for (const auto &in : r.inputs)
            inputs << QStringLiteral("#%1").arg(in.recordingId);
        const QStringList cells{QString::number(r.id), r.kind, r.createdAt.left(16).replace(QLatin1Char('T'), QLatin1Char(' ')),
                                inputs.join(QLatin1Char(' ')), r.softwareVersion};
        for (int c = 0; c < cells.size(); ++c)
            m_results->setItem(row, c, new QTableWidgetItem(cells[c]));
    }
    m_results->resizeColumnsToContents();
}

bool UnitsBrowser::saveNotes(const QString &notes)
{
    const qint64 id = currentUnit();
    if (id <= 0 || !m_database || !m_database->isOpen())
        return false;
    QString error;
    if (!setUnitNotes(m_database->db(), id, notes, store::defaultActor(), &error)) {
        Q_EMIT problem(tr("The notes could not be saved: %1").arg(error));
        return false;
    }
    m_database->notifyChanged();
    return true;
}

bool UnitsBrowser::deleteCurrentRecording(bool confirm)
{
    const qint64 id = currentRecording();
    if (id <= 0 || !m_database || !m_database->isOpen())
        return false;
    if (confirm &&
        QMessageBox::question(this, tr("Delete recording"),
                              tr("Delete recording %1 and all its samples? This cannot be undone; the audit log keeps a note "
                                 "of what was deleted.").arg(id),
                              QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) != QMessageBox::Yes)
        return false;
    QString error;
    if (!store::RecordingRepository(m_database->db(), store::defaultActor()).remove(id, &error)) {
        Q_EMIT problem(tr("Recording %1 was not deleted: %2").arg(id).arg(error));
        return false;
    }
    m_database->notifyChanged();
    return true;
}

} // namespace imulab::ui
