#include "units/UnitsBrowser.h"
#include "lab/DisplayNames.h"

#include "lab/LabDatabase.h"
#include "store/Database.h"
#include "store/Keywords.h"
#include "store/RecordingRepository.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"
#include "units/BrowserModels.h"
#include "units/NotesEditor.h"

#include <QAction>
#include <QDateTime>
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
#include <QTimer>
#include <QVBoxLayout>

Q_LOGGING_CATEGORY(lcUnits, "imulab.ui.units", QtInfoMsg)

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

QPushButton *makeButton(const QString &text, const QString &name, const QString &tip, QWidget *parent)
{
    auto *b = new QPushButton(text, parent);
    b->setObjectName(name);
    b->setToolTip(tip);
    return b;
}

QString nowUtcText() { return QDateTime::currentDateTimeUtc().toString(QStringLiteral("HH:mm:ss")); }
} // namespace

UnitsBrowser::UnitsBrowser(LabDatabase *database, QWidget *parent)
    : QWidget(parent), m_database(database), m_units(new UnitsModel(this)), m_proxy(new QSortFilterProxyModel(this)),
      m_sessions(new SessionsModel(this)), m_steps(new StepsModel(this)), m_recordings(new RecordingsModel(this))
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
    m_stepView = makeView(m_steps, this, QStringLiteral("stepsView"));
    m_stepView->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_recordingView = makeView(m_recordings, this, QStringLiteral("recordingsView"));
    m_recordingView->setEditTriggers(QAbstractItemView::EditKeyPressed); // F2; Enter and a double-click open it
    m_results = new QTableWidget(0, 5, this);
    m_results->setObjectName(QStringLiteral("resultsTable"));
    m_results->setHorizontalHeaderLabels({tr("#"), tr("Kind"), tr("Created (UTC)"), tr("Inputs"), tr("Software")});
    m_results->verticalHeader()->hide();
    m_results->horizontalHeader()->setStretchLastSection(true);
    m_results->setEditTriggers(QAbstractItemView::NoEditTriggers);

    m_unitTitle = new QLabel(this);
    m_unitTitle->setObjectName(QStringLiteral("unitTitle"));
    m_outcome = new QLabel(this);
    m_outcome->setObjectName(QStringLiteral("browserOutcome"));
    m_outcome->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_outcome->setWordWrap(true); // a refusal can be long; it must not widen the window
    m_unitNotes = new NotesEditor(QStringLiteral("unitNotes"), tr("Save unit notes"),
                                  tr("Notes on this unit: mounting, history, anything a reviewer should know"), this);
    m_sessionNotes = new NotesEditor(QStringLiteral("sessionNotes"), tr("Save session notes"),
                                     tr("Notes on this session: set-up, conditions, what went wrong"), this);
    connect(m_unitNotes, &NotesEditor::saveRequested, this, [this](qint64 id, const QString &t) { storeUnitNotes(id, t, true); });
    connect(m_unitNotes, &NotesEditor::leftUnsaved, this, [this](qint64 id, const QString &t) { storeUnitNotes(id, t, false); });
    connect(m_sessionNotes, &NotesEditor::saveRequested, this,
            [this](qint64 id, const QString &t) { storeSessionNotes(id, t, true); });
    connect(m_sessionNotes, &NotesEditor::leftUnsaved, this,
            [this](qint64 id, const QString &t) { storeSessionNotes(id, t, false); });
    // One shortcut for both editors, only while the Units tab has the focus.
    auto *save = new QAction(this);
    save->setShortcut(QKeySequence::Save);
    save->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(save, &QAction::triggered, this, [this] {
        for (NotesEditor *e : {m_unitNotes, m_sessionNotes})
            if (e->isModified() && e->owner() > 0)
                Q_EMIT e->saveRequested(e->owner(), e->text());
    });
    addAction(save);
    m_steps->setNotesStore([this](qint64 stepId, const QString &notes, QString *error) {
        return connection() && store::SessionRepository(*connection(), store::defaultActor()).setStepNotes(stepId, notes, error);
    });
    // Step notes are shown here only, so a save updates the row in place and reloads nothing (a reload
    // would also move the recording selection under the user).
    connect(m_steps, &StepsModel::notesSaved, this, [this](int row) {
        const auto &s = m_steps->step(row);
        qCInfo(lcUnits) << "notes of step" << s.id << "saved";
        say(tr("Notes of step %1 (%2) saved at %3 UTC.").arg(s.position).arg(stepKindName(s.kind), nowUtcText()));
    });
    connect(m_steps, &StepsModel::saveFailed, this, [this](int row, const QString &error) {
        refuse(tr("The notes of step %1 were not saved: %2").arg(m_steps->step(row).position).arg(error));
    });
    m_recordings->setNotesStore([this](qint64 recordingId, const QString &notes, QString *error) {
        return connection() &&
               store::RecordingRepository(*connection(), store::defaultActor()).setNotes(recordingId, notes, error);
    });
    connect(m_recordings, &RecordingsModel::notesSaved, this, [this](int row) {
        const qint64 id = m_recordings->recording(row).id;
        qCInfo(lcUnits) << "notes of recording" << id << "saved";
        say(tr("Notes of recording %1 saved at %2 UTC.").arg(id).arg(nowUtcText()));
    });
    connect(m_recordings, &RecordingsModel::saveFailed, this, [this](int row, const QString &error) {
        refuse(tr("The notes of recording %1 were not saved: %2").arg(m_recordings->recording(row).id).arg(error));
    });

    m_deleteUnit = makeButton(tr("Delete unit…"), QStringLiteral("deleteUnit"),
                              tr("Delete the selected unit with all its sessions, steps and recordings, after a "
                                 "confirmation. Refused when any stored result refers to it; the audit log keeps a note."),
                              this);
    connect(m_deleteUnit, &QPushButton::clicked, this, [this] { deleteCurrentUnit(true); });
    m_unitNotes->addButton(m_deleteUnit);
    m_abortSession = makeButton(tr("Mark aborted…"), QStringLiteral("abortSession"),
                                tr("Close the selected session as aborted, after a confirmation: its end time is stamped, "
                                   "recordings and results stay. Audited."),
                                this);
    connect(m_abortSession, &QPushButton::clicked, this, [this] { abortCurrentSession(true); });
    m_sessionNotes->addButton(m_abortSession);
    m_deleteSession = makeButton(tr("Delete session…"), QStringLiteral("deleteSession"),
                                 tr("Delete the selected session with its steps and recordings, after a confirmation. "
                                    "Refused when a stored result belongs to it or used one of its recordings (mark it "
                                    "aborted instead); the audit log keeps a note."),
                                 this);
    connect(m_deleteSession, &QPushButton::clicked, this, [this] { deleteCurrentSession(true); });
    m_sessionNotes->addButton(m_deleteSession);

    m_openCampaign = makeButton(tr("Open campaign"), QStringLiteral("openCampaign"),
                                    tr("Open the selected session in the Campaign tab: its steps, their recordings and "
                                       "results, and the next step (Enter on a session)"),
                                    this);
    connect(m_openCampaign, &QPushButton::clicked, this, [this] {
        if (currentSession() > 0)
            Q_EMIT campaignRequested(currentSession());
    });
    connect(m_sessionView, &QTableView::activated, this, [this](const QModelIndex &index) {
        if (index.column() != SessionsModel::Notes && currentSession() > 0)
            Q_EMIT campaignRequested(currentSession());
    });
    m_sessionNotes->addButton(m_openCampaign);

    m_review = makeButton(tr("Review recording"), QStringLiteral("reviewButton"),
                          tr("Open the selected recording in the Review tab (Enter)"), this);
    connect(m_review, &QPushButton::clicked, this, [this] {
        if (currentRecording() > 0)
            Q_EMIT reviewRequested(currentRecording());
    });
    connect(m_recordingView, &QTableView::activated, this, [this](const QModelIndex &index) {
        if (index.column() == RecordingsModel::Notes) // the notes cell edits the notes instead
            m_recordingView->edit(index);
        else if (currentRecording() > 0)
            Q_EMIT reviewRequested(currentRecording());
    });
    m_delete = makeButton(tr("Delete recording…"), QStringLiteral("deleteRecording"),
                          tr("Delete the selected recording and its samples, after a confirmation. Refused when a stored "
                             "result was computed from it; the audit log keeps a note."),
                          this);
    connect(m_delete, &QPushButton::clicked, this, [this] { deleteCurrentRecording(true); });

    buildLayout();

    connect(m_unitView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &UnitsBrowser::unitChanged);
    connect(m_sessionView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &UnitsBrowser::sessionChanged);
    connect(m_recordingView->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &UnitsBrowser::updateActions);
    if (m_database)
        connect(m_database, &LabDatabase::changed, this, &UnitsBrowser::reload);
    reload();
}

// Left: what to look at (a unit, one of its sessions). Right: what is known about it, the unit's notes
// above the session's notes, steps, recordings and results.
void UnitsBrowser::buildLayout()
{
    auto *unitsPane = new QWidget(this);
    auto *uc = new QVBoxLayout(unitsPane);
    uc->setContentsMargins(0, 0, 0, 0);
    uc->addWidget(m_search);
    uc->addWidget(m_unitView, 1);
    auto *sessionsBox = new QGroupBox(tr("Sessions of the unit"), this);
    (new QVBoxLayout(sessionsBox))->addWidget(m_sessionView);
    auto *left = new QSplitter(Qt::Vertical, this);
    left->setObjectName(QStringLiteral("unitsLeft")); // its sizes are restored on restart
    left->addWidget(unitsPane);
    left->addWidget(sessionsBox);
    left->setSizes({500, 300});

    auto *right = new QWidget(this);
    auto *rc = new QVBoxLayout(right);
    rc->setContentsMargins(0, 0, 0, 0);
    auto *titleRow = new QHBoxLayout;
    titleRow->addWidget(m_unitTitle, 1);
    titleRow->addWidget(m_outcome, 1);
    rc->addLayout(titleRow);
    m_unitNotes->editor()->setMaximumHeight(60);
    rc->addWidget(m_unitNotes);

    auto *sessionBox = new QGroupBox(tr("Session: notes and steps"), right);
    auto *sc = new QVBoxLayout(sessionBox);
    m_sessionNotes->editor()->setMaximumHeight(80);
    sc->addWidget(m_sessionNotes);
    sc->addWidget(m_stepView, 1);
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
    vsplit->setObjectName(QStringLiteral("unitsRight")); // its sizes are restored on restart
    vsplit->addWidget(sessionBox);
    vsplit->addWidget(recBox);
    vsplit->addWidget(resBox);
    vsplit->setSizes({380, 280, 90}); // all eight steps of the paper's procedure and six recordings in view
    vsplit->setStretchFactor(1, 1); // a taller window shows more recordings; the steps are eight at most
    rc->addWidget(vsplit, 1);

    auto *split = new QSplitter(Qt::Horizontal, this);
    split->setObjectName(QStringLiteral("unitsMain")); // its sizes are restored on restart
    split->addWidget(left);
    split->addWidget(right);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);
    split->setSizes({560, 940});
    auto *top = new QVBoxLayout(this);
    top->addWidget(split);
}

const store::Connection *UnitsBrowser::connection() const { return m_database ? m_database->connection() : nullptr; }

bool UnitsBrowser::writable() const { return m_database && m_database->isOpen() && !m_database->isReadOnly(); }

bool UnitsBrowser::refuseReadOnly()
{
    // The window's notice already says the file is read-only; the outcome line only answers the click.
    say(tr("Nothing was changed: the lab database is read-only."));
    return false;
}

void UnitsBrowser::reload()
{
    const bool canWrite = writable();
    m_unitNotes->setReadOnly(!canWrite);
    m_sessionNotes->setReadOnly(!canWrite);
    m_steps->setEditable(canWrite);
    m_recordings->setEditable(canWrite);
    const qint64 unit = currentUnit();
    QString error;
    if (!m_units->reload(connection(), &error))
        Q_EMIT problem(error);
    for (int c = 0; c < UnitsModel::Notes; ++c)
        m_unitView->resizeColumnToContents(c);
    if (unit > 0 && selectUnit(unit))
        return;
    if (m_proxy->rowCount() > 0) // the first start, or the unit shown was deleted
        m_unitView->setCurrentIndex(m_proxy->index(0, 0));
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

bool UnitsBrowser::selectUnit(qint64 unitId)
{
    const int row = m_units->rowOf(unitId);
    if (row < 0)
        return false;
    const QModelIndex i = m_proxy->mapFromSource(m_units->index(row, 0));
    if (!i.isValid())
        return false;
    m_unitView->setCurrentIndex(i);
    unitChanged();
    return true;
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

void UnitsBrowser::selectSessionRow(int row) { m_sessionView->setCurrentIndex(m_sessions->index(row, 0)); }

void UnitsBrowser::selectRecordingRow(int row) { m_recordingView->setCurrentIndex(m_recordings->index(row, 0)); }

QString UnitsBrowser::outcome() const { return m_outcome->text(); }

void UnitsBrowser::unitChanged()
{
    const qint64 id = currentUnit();
    const int row = m_units->rowOf(id);
    if (row >= 0) {
        const auto &u = m_units->unit(row);
        m_unitTitle->setText(tr("<b>%1</b> %2 %3").arg(u.serial.toHtmlEscaped(), u.model.toHtmlEscaped(), u.manufacturer.toHtmlEscaped()));
        m_unitNotes->setOwner(id, u.notes);
    } else {
        m_unitTitle->setText(m_units->rowCount() ? tr("Choose a unit") : tr("No units yet: record one in the Live tab, or create the demo (File menu)"));
        m_unitNotes->setOwner(0, {});
    }
    const qint64 session = currentSession();
    QString error;
    if (!m_sessions->reload(connection(), row >= 0 ? id : 0, &error))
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
    const QModelIndex current = m_sessionView->currentIndex();
    m_sessionNotes->setOwner(sid, sid > 0 ? m_sessions->session(current.row()).notes : QString());
    QString error;
    if (!m_steps->reload(connection(), sid, &error))
        Q_EMIT problem(error);
    m_stepView->resizeColumnsToContents();
    if (!m_recordings->reload(connection(), currentUnit(), sid > 0 ? std::optional<qint64>(sid) : std::nullopt, &error))
        Q_EMIT problem(error);
    m_recordingView->resizeColumnsToContents();
    if (m_recordings->rowCount() > 0)
        m_recordingView->setCurrentIndex(m_recordings->index(0, 0));
    updateActions();
    fillResults();
}

void UnitsBrowser::updateActions()
{
    const qint64 sid = currentSession();
    const QModelIndex s = m_sessionView->currentIndex();
    const auto status = sid > 0 ? std::optional(m_sessions->session(s.row()).status) : std::nullopt;
    const bool canWrite = writable();
    m_deleteUnit->setEnabled(canWrite && currentUnit() > 0);
    m_deleteSession->setEnabled(canWrite && sid > 0);
    m_openCampaign->setEnabled(sid > 0); // reading one needs no write access
    m_abortSession->setEnabled(canWrite && sid > 0 && status != store::SessionStatus::Complete &&
                               status != store::SessionStatus::Aborted);
    m_review->setEnabled(currentRecording() > 0);
    m_delete->setEnabled(canWrite && currentRecording() > 0);
}

void UnitsBrowser::fillResults()
{
    m_results->setRowCount(0);
    if (!connection() || currentUnit() <= 0)
        return;
    const qint64 sid = currentSession();
    for (const auto &r : store::ResultRepository(*connection(), {}).forUnit(currentUnit(), true)) {
        if (sid > 0 && r.sessionId != sid)
            continue;
        const int row = m_results->rowCount();
        m_results->insertRow(row);
        QStringList inputs;
        for (const auto &in : r.inputs)
            inputs << QStringLiteral("#%1").arg(in.recordingId);
        const QStringList cells{QString::number(r.id), store::keyword(r.kind),
                                r.createdAt.left(16).replace(QLatin1Char('T'), QLatin1Char(' ')),
                                inputs.join(QLatin1Char(' ')), r.softwareVersion};
        for (int c = 0; c < cells.size(); ++c)
            m_results->setItem(row, c, new QTableWidgetItem(cells[c]));
    }
    m_results->resizeColumnsToContents();
}

void UnitsBrowser::say(const QString &message) { m_outcome->setText(message); }

void UnitsBrowser::refuse(const QString &message)
{
    qCWarning(lcUnits).noquote() << message;
    say(message);
    Q_EMIT problem(message);
}

void UnitsBrowser::changed(bool now)
{
    if (now)
        m_database->notifyChanged();
    else
        QTimer::singleShot(0, m_database, &LabDatabase::notifyChanged);
}

bool UnitsBrowser::confirmed(bool confirm, const QString &title, const QString &question)
{
    return !confirm || QMessageBox::question(this, title, question, QMessageBox::Yes | QMessageBox::Cancel,
                                             QMessageBox::Cancel) == QMessageBox::Yes;
}

bool UnitsBrowser::saveNotes(const QString &notes) { return storeUnitNotes(currentUnit(), notes, true); }

bool UnitsBrowser::saveSessionNotes(const QString &notes) { return storeSessionNotes(currentSession(), notes, true); }

bool UnitsBrowser::storeUnitNotes(qint64 unitId, const QString &notes, bool now)
{
    if (unitId <= 0 || !connection())
        return false;
    if (!writable())
        return refuseReadOnly();
    QString error;
    if (!setUnitNotes(*connection(), unitId, notes, store::defaultActor(), &error)) {
        refuse(tr("The notes of the unit were not saved: %1").arg(error));
        return false;
    }
    qCInfo(lcUnits) << "notes of unit" << unitId << "saved";
    if (m_unitNotes->owner() == unitId)
        m_unitNotes->markSaved();
    say(tr("Unit notes saved at %1 UTC.").arg(nowUtcText()));
    changed(now);
    return true;
}

bool UnitsBrowser::storeSessionNotes(qint64 sessionId, const QString &notes, bool now)
{
    if (sessionId <= 0 || !connection())
        return false;
    if (!writable())
        return refuseReadOnly();
    QString error;
    if (!store::SessionRepository(*connection(), store::defaultActor()).setNotes(sessionId, notes, &error)) {
        refuse(tr("The notes of session %1 were not saved: %2").arg(sessionId).arg(error));
        return false;
    }
    qCInfo(lcUnits) << "notes of session" << sessionId << "saved";
    if (m_sessionNotes->owner() == sessionId)
        m_sessionNotes->markSaved();
    say(tr("Notes of session %1 saved at %2 UTC.").arg(sessionId).arg(nowUtcText()));
    changed(now);
    return true;
}

bool UnitsBrowser::deleteCurrentRecording(bool confirm)
{
    const qint64 id = currentRecording();
    if (id <= 0 || !connection())
        return false;
    if (!writable())
        return refuseReadOnly();
    if (!confirmed(confirm, tr("Delete recording"),
                   tr("Delete recording %1 and all its samples? This cannot be undone; the audit log keeps a note "
                      "of what was deleted.").arg(id)))
        return false;
    QString error;
    if (!store::RecordingRepository(*connection(), store::defaultActor()).remove(id, &error)) {
        refuse(tr("Recording %1 was not deleted: %2").arg(id).arg(error));
        return false;
    }
    qCInfo(lcUnits) << "recording" << id << "deleted";
    say(tr("Recording %1 deleted.").arg(id));
    changed(true);
    return true;
}

bool UnitsBrowser::deleteCurrentSession(bool confirm)
{
    const qint64 id = currentSession();
    if (id <= 0 || !connection())
        return false;
    if (!writable())
        return refuseReadOnly();
    if (!confirmed(confirm, tr("Delete session"),
                   tr("Delete session %1 with its %2 and %3, samples included? This cannot be undone; the audit "
                      "log keeps a note of what was deleted.")
                       .arg(id)
                       .arg(tr("%n step(s)", nullptr, m_steps->rowCount()), tr("%n recording(s)", nullptr, m_recordings->rowCount()))))
        return false;
    QString error;
    if (!store::SessionRepository(*connection(), store::defaultActor()).remove(id, &error)) {
        refuse(tr("Session %1 was not deleted: %2").arg(id).arg(error));
        return false;
    }
    qCInfo(lcUnits) << "session" << id << "deleted";
    m_sessionNotes->forget(); // its notes went with it
    say(tr("Session %1 deleted.").arg(id));
    changed(true);
    return true;
}

bool UnitsBrowser::deleteCurrentUnit(bool confirm)
{
    const qint64 id = currentUnit();
    const int row = m_units->rowOf(id);
    if (row < 0 || !connection())
        return false;
    if (!writable())
        return refuseReadOnly();
    const QString serial = m_units->unit(row).serial;
    store::RecordingFilter f;
    f.unitId = id;
    const auto recordings = store::RecordingRepository(*connection(), {}).list(f).size();
    if (!confirmed(confirm, tr("Delete unit"),
                   tr("Delete unit %1 with its %2 and %3, samples included? This cannot be undone; the audit log "
                      "keeps a note of what was deleted.")
                       .arg(serial, tr("%n session(s)", nullptr, m_sessions->rowCount()),
                            tr("%n recording(s)", nullptr, int(recordings)))))
        return false;
    QString error;
    if (!store::UnitRepository(*connection(), store::defaultActor()).remove(id, &error)) {
        refuse(tr("Unit %1 was not deleted: %2").arg(serial, error));
        return false;
    }
    qCInfo(lcUnits) << "unit" << id << serial << "deleted";
    m_unitNotes->forget();
    m_sessionNotes->forget();
    say(tr("Unit %1 deleted.").arg(serial));
    changed(true);
    return true;
}

bool UnitsBrowser::abortCurrentSession(bool confirm)
{
    const qint64 id = currentSession();
    if (id <= 0 || !connection())
        return false;
    if (!writable())
        return refuseReadOnly();
    if (!confirmed(confirm, tr("Mark session aborted"),
                   tr("Mark session %1 aborted? Its end time is stamped now; its recordings and results stay.").arg(id)))
        return false;
    QString error;
    if (!store::SessionRepository(*connection(), store::defaultActor()).setStatus(id, store::SessionStatus::Aborted, &error)) {
        refuse(tr("Session %1 was not marked aborted: %2").arg(id).arg(error));
        return false;
    }
    qCInfo(lcUnits) << "session" << id << "marked aborted";
    say(tr("Session %1 marked aborted.").arg(id));
    changed(true);
    return true;
}

} // namespace imulab::ui
