#include "procedure/CampaignPage.h"

#include "calibration/CalibrationResultView.h"
#include "procedure/CompareResultsDialog.h"
#include "procedure/ComparisonView.h"
#include "lab/DisplayNames.h"
#include "lab/LabDatabase.h"
#include "devices/DevicePanel.h"
#include "devices/RecordPanel.h"
#include "procedure/BenchStaticStep.h"
#include "procedure/CampaignRunJob.h"
#include "procedure/CampaignTimeline.h"
#include "procedure/InterruptionBar.h"
#include "procedure/PlanEditBar.h"
#include "procedure/VirtualStepRunner.h"
#include "report/IssueReport.h"
#include "store/Database.h"
#include "store/ResultRepository.h"
#include "store/SessionRepository.h"
#include "store/UnitRepository.h"
#include "units/Duration.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGuiApplication>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

#include <cmath>

Q_LOGGING_CATEGORY(lcCampaign, "imulab.ui.campaign", QtInfoMsg)

namespace imulab::ui {

namespace {
/// Reloads of the campaign while a step runs, at most this often (the worker writes meanwhile).
constexpr qint64 kReloadIntervalMs = 1000;
/// Below this fraction of a step, a wall-clock ETA would be a guess.
constexpr double kEtaMinFraction = 0.02;

QString settingsKey(const QString &databasePath)
{
    return QStringLiteral("campaign/last/") + QString::number(qHash(databasePath));
}

QPushButton *makeButton(const QString &text, const QString &name, const QString &tip, QWidget *parent)
{
    auto *b = new QPushButton(text, parent);
    b->setObjectName(name);
    b->setToolTip(tip);
    return b;
}

/// A duration for the header: whole seconds and up ("0 s", not "0 ms").
QString durationText(double seconds)
{
    if (seconds < 0.5)
        return CampaignPage::tr("0 s");
    return units::formatDuration(seconds < 10 ? std::round(seconds) : seconds);
}

QString etaText(const QDateTime &t)
{
    return t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"));
}
} // namespace

CampaignPage::CampaignPage(LabDatabase *database, QWidget *parent)
    : QWidget(parent), m_database(database), m_job(new procedure::CampaignRunJob(this))
{
    setObjectName(QStringLiteral("CampaignPage"));
    buildLayout();
    connect(m_job, &procedure::CampaignRunJob::progress, this, &CampaignPage::runProgress);
    connect(m_job, &procedure::CampaignRunJob::stepFinished, this, [this](int position) {
        say(tr("Step %1 is done.").arg(position));
        refresh();
    });
    connect(m_job, &procedure::CampaignRunJob::finished, this, &CampaignPage::runFinished);
    connect(m_timeline, &CampaignTimeline::recordingActivated, this, &CampaignPage::reviewRequested);
    connect(m_timeline, &CampaignTimeline::resultActivated, this, [this](qint64 id) {
        const auto r = store::ResultRepository(*m_database->connection(), {}).byId(id);
        if (r && r->kind == store::ResultKind::Comparison) {
            openComparison(*r);
            return;
        }
        if (!r || r->inputs.empty())
            return;
        if (r->kind == store::ResultKind::Allan) {
            Q_EMIT allanResultRequested(id, r->inputs.front().recordingId);
            return;
        }
        // A calibration result: all its figures, from the store, beside the campaign.
        auto *view = new CalibrationResultView(*r, this);
        view->show();
        say(tr("Calibration result %1 (from recording %2) is open in its own window.").arg(id).arg(r->inputs.front().recordingId));
    });
    connect(m_timeline, &QTableWidget::itemSelectionChanged, this, &CampaignPage::updateActions);
    if (m_database) {
        connect(m_database, &LabDatabase::opened, this, &CampaignPage::databaseOpened);
        connect(m_database, &LabDatabase::changed, this, [this] {
            if (!isRunning())
                reload();
        });
        if (m_database->isOpen())
            databaseOpened();
    }
    updateActions();
}

CampaignPage::~CampaignPage() = default;

void CampaignPage::buildLayout()
{
    auto *column = new QVBoxLayout(this);

    // Which campaign: an existing one, or a new one for a unit.
    auto *choose = new QHBoxLayout;
    m_chooser = new QComboBox(this);
    m_chooser->setObjectName(QStringLiteral("campaignChooser"));
    m_chooser->setToolTip(tr("The campaigns (sessions) in this lab database"));
    m_chooser->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    m_chooser->setMinimumContentsLength(40);
    connect(m_chooser, &QComboBox::activated, this, [this](int index) {
        const qint64 id = m_chooser->itemData(index).toLongLong();
        if (id > 0 && id != currentSession())
            openCampaign(id);
    });
    choose->addWidget(new QLabel(tr("Campaign:"), this));
    choose->addWidget(m_chooser, 1);
    choose->addSpacing(24);
    m_serial = new QLineEdit(this);
    m_serial->setObjectName(QStringLiteral("campaignSerial"));
    m_serial->setPlaceholderText(tr("Unit serial"));
    m_serial->setToolTip(tr("The unit the new campaign tests; a serial not in the database yet is added"));
    m_template = new QComboBox(this);
    m_template->setObjectName(QStringLiteral("campaignTemplate"));
    for (const QString &name : procedure::campaignTemplateNames()) {
        const auto t = procedure::campaignTemplate(name);
        m_template->addItem(name, name);
        m_template->setItemData(m_template->count() - 1, t ? t->description : QString(), Qt::ToolTipRole);
    }
    m_new = makeButton(tr("New campaign"), QStringLiteral("campaignNew"),
                       tr("Create a campaign for the unit from the template and open it"), this);
    connect(m_new, &QPushButton::clicked, this, [this] {
        createCampaign(m_serial->text().trimmed(), m_template->currentData().toString());
    });
    connect(m_serial, &QLineEdit::returnPressed, m_new, &QPushButton::click);
    choose->addWidget(new QLabel(tr("Unit:"), this));
    choose->addWidget(m_serial);
    choose->addWidget(new QLabel(tr("Template:"), this));
    choose->addWidget(m_template);
    choose->addWidget(m_new);
    column->addLayout(choose);

    // Where it stands.
    m_title = new QLabel(this);
    m_title->setObjectName(QStringLiteral("campaignTitle"));
    QFont big = m_title->font();
    big.setPointSizeF(big.pointSizeF() * 1.4);
    big.setBold(true);
    m_title->setFont(big);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("campaignSummary"));
    m_times = new QLabel(this);
    m_times->setObjectName(QStringLiteral("campaignTimes"));
    m_times->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(m_title);
    column->addWidget(m_summary);
    column->addWidget(m_times);
    m_interruption = new InterruptionBar(this);
    connect(m_interruption, &InterruptionBar::continueRequested, this, [this](int position) {
        QString error;
        if (!m_campaign || !m_campaign->continueAfterInterruption(position, &error))
            return say(error, true);
        const auto plan = m_campaign->staticPlan(position, &error);
        say(tr("Step %1 goes on with a new recording of the %2 still missing.")
                .arg(position)
                .arg(units::formatDuration(plan ? plan->remainingSeconds : 0)));
        reload();
        m_database->notifyChanged();
    });
    connect(m_interruption, &InterruptionBar::restartRequested, this, [this](int position) {
        const auto reason = askReason(tr("Restart the recording of step %1").arg(position),
                                      tr("The whole planned time is recorded again; the interrupted recording stays with "
                                         "the step, left out of its analysis."));
        if (!reason || reason->isEmpty() || !m_campaign)
            return;
        QString error;
        if (!m_campaign->restartAfterInterruption(position, *reason, &error))
            return say(error, true);
        say(tr("Step %1 records again from the start.").arg(position));
        reload();
        m_database->notifyChanged();
    });
    column->addWidget(m_interruption);

    // Running: the next step, all of them, cancel; the demo pace; progress.
    auto *runBox = new QGroupBox(tr("Run on the virtual IMU"), this);
    auto *run = new QVBoxLayout(runBox);
    auto *buttons = new QHBoxLayout;
    m_next = makeButton(tr("Run the next step"), QStringLiteral("campaignNext"),
                        tr("Start the next step and run it on the virtual IMU"), runBox);
    QFont bold = m_next->font();
    bold.setBold(true);
    bold.setPointSizeF(bold.pointSizeF() * 1.15);
    m_next->setFont(bold);
    m_next->setMinimumHeight(m_next->sizeHint().height() * 3 / 2);
    m_next->setDefault(true);
    connect(m_next, &QPushButton::clicked, this, &CampaignPage::runNext);
    m_runAll = makeButton(tr("Run all remaining"), QStringLiteral("campaignRunAll"),
                          tr("Run every runnable step left, in order, up to the comparison"), runBox);
    connect(m_runAll, &QPushButton::clicked, this, &CampaignPage::runAll);
    m_cancel = makeButton(tr("Cancel"), QStringLiteral("campaignCancel"),
                          tr("Stop the run; the step stays running and the next run goes on from it"), runBox);
    connect(m_cancel, &QPushButton::clicked, this, &CampaignPage::cancelRun);
    m_timeFactor = new QDoubleSpinBox(runBox);
    m_timeFactor->setObjectName(QStringLiteral("campaignTimeFactor"));
    m_timeFactor->setRange(0, 100000);
    m_timeFactor->setDecimals(1);
    m_timeFactor->setValue(1);
    m_timeFactor->setSpecialValueText(tr("unpaced"));
    m_timeFactor->setPrefix(QStringLiteral("× "));
    m_timeFactor->setToolTip(tr("Bench seconds per wall-clock second: 1 is real time; anything else is a demo and "
                                "says so in each recording's source; 0 runs as fast as the computer goes"));
    connect(m_timeFactor, &QDoubleSpinBox::valueChanged, this, &CampaignPage::updateDemoNote);
    m_demoNote = new QLabel(runBox);
    m_demoNote->setObjectName(QStringLiteral("campaignDemoNote"));
    m_demoNote->setWordWrap(true);
    buttons->addWidget(m_next, 2);
    buttons->addWidget(m_runAll);
    buttons->addWidget(m_cancel);
    buttons->addSpacing(24);
    buttons->addWidget(new QLabel(tr("Time factor:"), runBox));
    buttons->addWidget(m_timeFactor);
    buttons->addWidget(m_demoNote, 1);
    run->addLayout(buttons);
    auto *progressRow = new QHBoxLayout;
    m_progress = new QProgressBar(runBox);
    m_progress->setObjectName(QStringLiteral("campaignProgress"));
    m_progress->setRange(0, 1000);
    m_progress->setFormat(QStringLiteral("%p %"));
    m_progress->setVisible(false); // until something runs
    m_runStatus = new QLabel(tr("Nothing running."), runBox);
    m_runStatus->setObjectName(QStringLiteral("campaignRunStatus"));
    progressRow->addWidget(m_progress, 1);
    progressRow->addWidget(m_runStatus, 2);
    run->addLayout(progressRow);
    column->addWidget(runBox);

    m_timeline = new CampaignTimeline(this);
    column->addWidget(m_timeline, 1);

    // What to do with the selected step.
    auto *stepRow = new QHBoxLayout;
    m_skip = makeButton(tr("Skip…"), QStringLiteral("campaignSkip"), tr("Skip the selected step, with a reason"), this);
    m_redo = makeButton(tr("Redo…"), QStringLiteral("campaignRedo"),
                        tr("Run the selected step again, with a reason; its old results are kept, superseded"), this);
    m_fail = makeButton(tr("Mark failed…"), QStringLiteral("campaignFail"),
                        tr("Mark the running step failed, with a reason"), this);
    m_benchTool = makeButton(tr("Open bench tool"), QStringLiteral("campaignBenchTool"),
                             tr("Do the selected step at the bench with the connected device: the six-position wizard, "
                                "the signal-test window, the vibration tracker, or the Live tab's recorder, bound to this unit, "
                                "campaign and step"),
                             this);
    m_done = makeButton(tr("Mark done"), QStringLiteral("campaignMarkDone"),
                        tr("The running step was done at the bench: its recordings (and, for a static recording, its "
                           "Allan result) are in the lab database"),
                        this);
    connect(m_benchTool, &QPushButton::clicked, this, [this] {
        const int position = actedOnPosition();
        const auto check = m_campaign ? m_campaign->checkStart(position) : procedure::Campaign::StartCheck{};
        const store::Step *s = m_campaign ? m_campaign->step(position) : nullptr;
        QString reason;
        if (s && s->status != store::StepStatus::Running &&
            check.verdict == procedure::Campaign::StartCheck::Verdict::NeedsReason) {
            const auto r = askReason(tr("Start step %1").arg(position), check.why);
            if (!r || r->isEmpty())
                return;
            reason = *r;
        }
        openBenchTool(position, reason);
    });
    connect(m_done, &QPushButton::clicked, this, [this] { markDone(actedOnPosition()); });
    connect(m_skip, &QPushButton::clicked, this, &CampaignPage::askAndSkip);
    connect(m_redo, &QPushButton::clicked, this, &CampaignPage::askAndRedo);
    connect(m_fail, &QPushButton::clicked, this, &CampaignPage::askAndFail);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("campaignStatus"));
    m_status->setWordWrap(true);
    stepRow->addWidget(new QLabel(tr("Selected step:"), this));
    stepRow->addWidget(m_skip);
    stepRow->addWidget(m_redo);
    stepRow->addWidget(m_fail);
    stepRow->addWidget(m_benchTool);
    stepRow->addWidget(m_done);
    stepRow->addWidget(m_status, 1);
    column->addLayout(stepRow);
    auto *planRow = new QHBoxLayout;
    m_plan = new PlanEditBar(this);
    connect(m_plan, &PlanEditBar::changed, this, [this](const QString &what, int select) {
        reload();
        if (select > 0)
            m_timeline->selectRow(select - 1);
        say(what);
    });
    connect(m_plan, &PlanEditBar::problem, this, [this](const QString &message) { say(message, true); });
    planRow->addWidget(new QLabel(tr("Plan, before a step starts:"), this));
    planRow->addWidget(m_plan);
    planRow->addStretch(1);
    m_compare = makeButton(tr("Compare results…"), QStringLiteral("campaignCompare"),
                           tr("Compare any two calibration and Allan results of this unit, chosen by hand"), this);
    connect(m_compare, &QPushButton::clicked, this, [this] {
        if (!m_campaign)
            return;
        auto *dialog = new CompareResultsDialog(m_database, m_campaign->session().unitId, procedure::campaignInputs(*m_campaign), this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->show();
    });
    planRow->addWidget(m_compare);
    m_report = makeButton(tr("Report (PDF)…"), QStringLiteral("campaignReport"),
                          tr("The campaign as a PDF report with its evidence, recorded with the session as issued"), this);
    connect(m_report, &QPushButton::clicked, this, [this] {
        if (!m_campaign)
            return;
        const QString name = QStringLiteral("%1-campaign-%2.pdf").arg(m_campaign->unitSerial()).arg(m_campaign->session().id);
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the campaign report"), name, tr("PDF (*.pdf)"));
        if (!path.isEmpty())
            writeReport(path);
    });
    planRow->addWidget(m_report);
    column->addLayout(planRow);
    updateDemoNote();
}

std::optional<store::IssuedReport> CampaignPage::writeReport(const QString &path)
{
    if (!m_campaign || !m_database->connection())
        return std::nullopt;
    // The lab and bench named in the settings (Settings… > Reports), A4 unless Letter is chosen there.
    const QSettings settings;
    report::CampaignReportOptions options;
    options.lab = settings.value(QStringLiteral("report/lab")).toString();
    options.bench = settings.value(QStringLiteral("report/bench")).toString();
    options.preparedBy = store::defaultActor();
    const auto paper = report::parsePaper(settings.value(QStringLiteral("report/paper"), QStringLiteral("a4")).toString()).value_or(report::Paper::A4);
    QGuiApplication::setOverrideCursor(Qt::WaitCursor);
    QString error;
    const auto issued = report::issueCampaignReport(*m_database->connection(), m_campaign->session().id, options, paper, path, &error);
    QGuiApplication::restoreOverrideCursor();
    if (!issued) {
        say(tr("No report: %1").arg(error), true);
        return std::nullopt;
    }
    say(tr("Report written to %1: %n page(s), SHA-256 %2, recorded as report %3 of this campaign.", nullptr, issued->pages)
            .arg(path, issued->sha256)
            .arg(issued->id));
    return issued;
}

void CampaignPage::databaseOpened()
{
    if (isRunning())
        cancelRun();
    m_campaign.reset();
    m_timeline->clearSteps();
    fillChooser();
    // Resume: the campaign last opened on this file, else the newest one still running, else the newest.
    const qint64 remembered = QSettings().value(settingsKey(m_database->path()), 0).toLongLong();
    qint64 pick = 0;
    for (int i = 0; i < m_chooser->count(); ++i)
        if (m_chooser->itemData(i).toLongLong() == remembered)
            pick = remembered;
    if (!pick) {
        QString error;
        const auto sessions = store::SessionRepository(*m_database->connection(), {}).list({}, &error);
        for (auto it = sessions.rbegin(); it != sessions.rend() && !pick; ++it)
            if (it->status == store::SessionStatus::Running)
                pick = it->id;
        if (!pick && !sessions.empty())
            pick = sessions.back().id;
    }
    if (pick)
        openCampaign(pick);
    else
        refresh();
}

void CampaignPage::fillChooser()
{
    const QSignalBlocker block(m_chooser);
    m_chooser->clear();
    if (!m_database || !m_database->connection())
        return;
    QString error;
    const auto &db = *m_database->connection();
    const auto sessions = store::SessionRepository(db, {}).list({}, &error);
    if (!error.isEmpty())
        say(error, true);
    for (auto it = sessions.rbegin(); it != sessions.rend(); ++it) {
        const auto unit = store::UnitRepository(db, {}).byId(it->unitId);
        const QString tmpl = it->templateName.isEmpty() ? tr("no template") : it->templateName;
        m_chooser->addItem(tr("%1 · unit %2 · %3 · %4")
                               .arg(it->id)
                               .arg(unit ? unit->serial : QString::number(it->unitId), tmpl, statusName(it->status)),
                           it->id);
    }
    const int index = m_chooser->findData(currentSession());
    m_chooser->setCurrentIndex(index);
}

bool CampaignPage::openCampaign(qint64 sessionId)
{
    if (!m_database || !m_database->connection())
        return false;
    if (isRunning()) {
        say(tr("A step is running: cancel it before opening another campaign."), true);
        return false;
    }
    QString error;
    auto c = procedure::Campaign::open(*m_database->connection(), sessionId, store::defaultActor(), &error);
    if (!c) {
        say(tr("Campaign %1 could not be opened: %2").arg(sessionId).arg(error), true);
        return false;
    }
    m_campaign = std::move(*c);
    m_progress->setVisible(false);
    if (const auto running = m_campaign->runningStep())
        m_runStatus->setText(tr("Step %1 was left running: Continue goes on from where it stood.").arg(*running));
    else
        m_runStatus->setText(tr("Nothing running."));
    QSettings().setValue(settingsKey(m_database->path()), sessionId);
    qCInfo(lcCampaign) << "opened campaign" << sessionId << m_campaign->summary();
    const int index = m_chooser->findData(sessionId);
    if (index < 0)
        fillChooser();
    else
        m_chooser->setCurrentIndex(index);
    refresh();
    return true;
}

std::optional<qint64> CampaignPage::createCampaign(const QString &serial, const QString &templateName)
{
    if (!m_database || !m_database->connection() || m_database->isReadOnly())
        return std::nullopt;
    if (serial.isEmpty()) {
        say(tr("Give the unit's serial for the new campaign."), true);
        return std::nullopt;
    }
    const auto plan = procedure::campaignTemplate(templateName);
    if (!plan) {
        say(tr("There is no campaign template \"%1\".").arg(templateName), true);
        return std::nullopt;
    }
    const auto &db = *m_database->connection();
    QString error;
    if (!store::UnitRepository(db, store::defaultActor()).findOrAdd(serial, &error)) {
        say(tr("Unit %1 could not be added: %2").arg(serial, error), true);
        return std::nullopt;
    }
    const auto id = procedure::Campaign::create(db, serial, *plan, store::defaultActor(), &error);
    if (!id) {
        say(tr("The campaign could not be created: %1").arg(error), true);
        return std::nullopt;
    }
    qCInfo(lcCampaign) << "created campaign" << *id << "for" << serial << "from" << templateName;
    fillChooser();
    openCampaign(*id);
    say(tr("Campaign %1 for unit %2 from the %3 template.").arg(*id).arg(serial, templateName));
    m_database->notifyChanged();
    return id;
}

void CampaignPage::reload()
{
    fillChooser();
    if (m_campaign) {
        QString error;
        if (!m_campaign->reload(&error))
            say(error, true);
    }
    refresh();
}

void CampaignPage::refresh()
{
    if (!m_campaign) {
        m_title->setText(tr("No campaign open"));
        m_summary->setText(tr("Create one for a unit above, or choose one."));
        m_times->clear();
        m_timeline->clearSteps();
        updateActions();
        return;
    }
    const auto &c = *m_campaign;
    const auto p = c.progress();
    m_title->setText(tr("Unit %1 · %2 template · %3")
                         .arg(c.unitSerial(), c.session().templateName.isEmpty() ? tr("no") : c.session().templateName,
                              statusName(c.session().status)));
    m_summary->setText(c.summary());
    QString times = tr("Planned in all: %1 · spent: %2 · remaining (planned): %3")
                        .arg(durationText(p.plannedSeconds), durationText(p.spentSeconds), durationText(p.remainingSeconds));
    if (p.eta && p.remainingSeconds > 0)
        times += tr(" · ETA at real time: %1 (local time)").arg(etaText(*p.eta));
    m_times->setText(times);
    m_timeline->fill(c);
    const auto running = c.runningStep();
    m_interruption->showFor(running.value_or(0), running ? c.interruption(*running) : std::nullopt);
    updateActions();
}

bool CampaignPage::isRunning() const { return m_job->isRunning() || m_benchStep; }

void CampaignPage::setBench(RecordPanel *record, DevicePanel *device)
{
    m_record = record;
    m_device = device;
}

bool CampaignPage::runBenchStatic(int position)
{
    const QString serial = m_campaign->unitSerial();
    const store::StepKind kind = m_campaign->step(position)->kind;
    RecordPanel *record = m_record;
    m_benchStep = new procedure::BenchStaticStep(*m_database->connection(), record->recorder(), [record, serial, kind, this](QString *error) {
        record->setUnitSerial(serial);
        record->setSession(m_campaign->session().id, kind);
        if (record->startRecording())
            return true;
        *error = tr("the recorder refused (see the notice)");
        return false;
    }, this);
    connect(m_benchStep, &procedure::BenchStaticStep::progress, this, [this, position](double f, const QString &what, double left) {
        m_progress->setValue(int(f * 1000));
        QString text = tr("Step %1: %2 %, %3").arg(position).arg(int(f * 100)).arg(what);
        if (left > 0)
            text += tr(" · about %1 left").arg(units::formatDuration(std::ceil(left)));
        m_runStatus->setText(text);
    });
    connect(m_benchStep, &procedure::BenchStaticStep::finished, this, [this](bool ok, const QString &message) {
        m_benchStep->deleteLater();
        m_benchStep = nullptr;
        runFinished(ok, false, message);
    });
    QString error;
    if (!m_benchStep->start(*m_campaign, position, &error)) {
        delete m_benchStep;
        m_benchStep = nullptr;
        say(tr("Step %1 could not run at the bench: %2").arg(position).arg(error), true);
        return false;
    }
    m_progress->setValue(0);
    m_progress->setVisible(true);
    say(tr("Step %1 records at the bench: warm-up, then %2; the Live tab shows the unit meanwhile.")
            .arg(position)
            .arg(units::formatDuration(m_campaign->step(position)->parameters.value(QStringLiteral("duration_s")).toDouble())));
    refresh();
    return true;
}

int CampaignPage::actedOnPosition() const
{
    if (const int p = m_timeline->selectedPosition())
        return p;
    return m_campaign && m_campaign->nextStep() ? *m_campaign->nextStep() : 0;
}

void CampaignPage::updateActions()
{
    const bool writable = m_database && m_database->isOpen() && !m_database->isReadOnly();
    const bool running = isRunning();
    m_new->setEnabled(writable && !running);
    m_chooser->setEnabled(!running);
    m_cancel->setEnabled(running);
    m_timeFactor->setEnabled(!running);
    const auto next = m_campaign ? m_campaign->nextStep() : std::nullopt;
    const store::Step *n = next ? m_campaign->step(*next) : nullptr;
    const bool runnable = n != nullptr;
    const bool chooseFirst = m_interruption->isVisibleTo(this); // an interrupted recording waits for its choice
    m_next->setEnabled(writable && !running && runnable && !chooseFirst);
    m_runAll->setEnabled(writable && !running && runnable && !chooseFirst);
    if (!m_campaign)
        m_next->setText(tr("Run the next step"));
    else if (!n)
        m_next->setText(tr("Campaign complete"));
    else
        m_next->setText((n->status == store::StepStatus::Running ? tr("Continue step %1: %2") : tr("Run step %1: %2"))
                            .arg(n->position)
                            .arg(procedure::stepTitle(n->kind)));
    m_next->setToolTip(tr("Start the next step and run it on the virtual IMU (the comparison: on the stored results)"));
    const int position = actedOnPosition();
    const store::Step *s = m_campaign && position ? m_campaign->step(position) : nullptr;
    const bool idle = writable && !running && s;
    m_skip->setEnabled(idle && s->status != store::StepStatus::Done && s->status != store::StepStatus::Skipped);
    m_redo->setEnabled(idle && (s->status == store::StepStatus::Done || s->status == store::StepStatus::Skipped ||
                                s->status == store::StepStatus::Failed));
    m_fail->setEnabled(idle && s->status == store::StepStatus::Running);
    m_benchTool->setEnabled(idle && hasBenchTool(s->kind) && s->status != store::StepStatus::Done &&
                            s->status != store::StepStatus::Skipped);
    m_done->setEnabled(idle && s->status == store::StepStatus::Running);
    m_compare->setEnabled(m_campaign.has_value());
    m_report->setEnabled(m_campaign.has_value());
    if (m_plan)
        m_plan->setTarget(m_campaign ? &*m_campaign : nullptr, position, writable && !running);
}

void CampaignPage::openComparison(const store::Result &r)
{
    auto *view = ComparisonView::open(m_database->path(), r, this);
    say(tr("Comparison %1 is open in its own window: %2").arg(r.id).arg(view->verdictText()));
}

bool CampaignPage::hasBenchTool(store::StepKind kind)
{
    return kind != store::StepKind::Comparison;
}

bool CampaignPage::openBenchTool(int position, const QString &reason)
{
    if (!m_campaign || isRunning())
        return false;
    const store::Step *s = m_campaign->step(position);
    if (!s || !hasBenchTool(s->kind)) {
        say(tr("Step %1 has no bench tool yet.").arg(position), true);
        return false;
    }
    QString error;
    if (s->status != store::StepStatus::Running && !m_campaign->start(position, reason, &error)) {
        say(tr("Step %1 could not start: %2").arg(position).arg(error), true);
        return false;
    }
    const store::StepKind kind = m_campaign->step(position)->kind;
    const bool isStatic = kind == store::StepKind::StaticAllan || kind == store::StepKind::StaticAllanAfter;
    if (isStatic && m_record && m_device && m_device->state() == io::ImuSource::State::Running) {
        reload();
        return runBenchStatic(position);
    }
    say(tr("Step %1 (%2) is running at the bench; mark it done here when its data are stored (planned: %3).")
            .arg(position)
            .arg(procedure::stepTitle(kind), units::formatDuration(procedure::plannedSeconds(kind, m_campaign->step(position)->parameters))));
    reload();
    m_database->notifyChanged();
    Q_EMIT benchToolRequested(m_campaign->session().id, m_campaign->unitSerial(), position, kind);
    return true;
}

bool CampaignPage::markDone(int position)
{
    if (!m_campaign || isRunning())
        return false;
    QString error;
    if (!m_campaign->reload(&error)) { // its data were stored elsewhere (the wizard, the Allan view)
        say(error, true);
        return false;
    }
    const store::Step *s = m_campaign->step(position);
    if (!s)
        return false;
    const bool isStatic = s->kind == store::StepKind::StaticAllan || s->kind == store::StepKind::StaticAllanAfter;
    const bool records = hasBenchTool(s->kind);
    if (records && m_campaign->recordings(position).empty()) {
        say(tr("Step %1 has no recording yet: record it first (or skip it with a reason).").arg(position), true);
        return false;
    }
    if (isStatic && !m_campaign->currentResult(position, store::ResultKind::Allan)) {
        say(tr("Step %1 has no Allan result yet: open its recording in Review, compute its Allan deviation and save it.")
                .arg(position),
            true);
        return false;
    }
    if (!m_campaign->finish(position, &error)) {
        say(tr("Step %1 was not marked done: %2").arg(position).arg(error), true);
        return false;
    }
    say(tr("Step %1 done.").arg(position));
    reload();
    m_database->notifyChanged();
    return true;
}

void CampaignPage::updateDemoNote()
{
    const double f = m_timeFactor->value();
    if (f == 1.0) {
        m_demoNote->setText(tr("real time"));
        m_demoNote->setStyleSheet({});
    } else {
        m_demoNote->setText(f == 0 ? tr("DEMO: unpaced, bench time runs as fast as the computer goes")
                                   : tr("DEMO: bench time runs %1 × faster than the clock").arg(f));
        m_demoNote->setStyleSheet(QStringLiteral("QLabel { background: #f0ad4e; color: black; padding: 2px 6px; "
                                                 "border-radius: 3px; font-weight: bold; }"));
    }
}

void CampaignPage::say(const QString &message, bool isProblem)
{
    m_lastMessage = message;
    m_status->setText(message);
    if (isProblem) {
        qCWarning(lcCampaign) << message;
        Q_EMIT problem(message);
    } else {
        qCInfo(lcCampaign) << message;
    }
}

std::optional<QString> CampaignPage::askReason(const QString &title, const QString &why)
{
    if (m_prompt)
        return m_prompt(title, why);
    bool ok = false;
    const QString text = QInputDialog::getText(this, title, tr("%1\n\nReason:").arg(why), QLineEdit::Normal, {}, &ok);
    if (!ok)
        return std::nullopt;
    return text.trimmed();
}

bool CampaignPage::runNext() { return begin(false); }

bool CampaignPage::runAll() { return begin(true); }

bool CampaignPage::begin(bool all)
{
    if (!m_campaign || isRunning())
        return false;
    const auto next = m_campaign->nextStep();
    if (!next)
        return false;
    if (m_campaign->step(*next)->status == store::StepStatus::Running)
        return startRun(*next, all, {}, false); // left running (cancelled, or the app was closed): go on
    const auto check = m_campaign->checkStart(*next);
    if (check.verdict == procedure::Campaign::StartCheck::Verdict::Refused) {
        say(check.why, true);
        return false;
    }
    QString reason;
    if (check.verdict == procedure::Campaign::StartCheck::Verdict::NeedsReason) {
        const auto r = askReason(tr("Start step %1 out of order").arg(*next), check.why);
        if (!r || r->isEmpty()) {
            say(tr("Step %1 was not started: %2").arg(*next).arg(check.why), true);
            return false;
        }
        reason = *r;
    }
    return startRun(*next, all, reason, true);
}

bool CampaignPage::startRun(int position, bool all, const QString &reason, bool needsStart)
{
    const store::Step *s = m_campaign->step(position);
    if (!s) {
        say(tr("The campaign has no step %1.").arg(position), true);
        return false;
    }
    QString error;
    // Started here, on the GUI connection, so the reason is the technician's; the worker runs it.
    if (needsStart && !m_campaign->start(position, reason, &error)) {
        say(tr("Step %1 could not start: %2").arg(position).arg(error), true);
        return false;
    }
    procedure::CampaignRunJob::Request request;
    request.databasePath = m_database->path();
    request.sessionId = m_campaign->session().id;
    request.firstPosition = position;
    request.runAll = all;
    request.actor = store::defaultActor();
    request.options.timeFactor = m_timeFactor->value();
    request.options.seed = quint64(m_campaign->session().id);
    if (!m_job->start(request))
        return false;
    m_runningPosition = position;
    m_stepClock.start();
    m_reloadClock.start();
    m_progress->setValue(0);
    m_progress->setVisible(true);
    m_runStatus->setText(tr("Step %1: starting…").arg(position));
    say(all ? tr("Running the remaining steps from step %1.").arg(position) : tr("Running step %1.").arg(position));
    refresh();
    return true;
}

void CampaignPage::runProgress(int position, double fraction, const QString &what)
{
    if (position != m_runningPosition) {
        // run all moved on to the next step
        m_runningPosition = position;
        m_stepClock.start();
        refresh();
    }
    m_progress->setValue(int(fraction * 1000));
    QString text = tr("Step %1: %2 %, %3").arg(position).arg(int(fraction * 100)).arg(what);
    const double elapsed = double(m_stepClock.elapsed()) / 1000.0;
    if (fraction >= kEtaMinFraction && fraction < 1.0)
        text += tr(" · about %1 left").arg(units::formatDuration(std::ceil(elapsed * (1.0 - fraction) / fraction)));
    m_runStatus->setText(text);
    // A new phase (a vibration section, a signal-test run) has just been noted in the store: show it.
    const bool newPhase = what != m_lastPhase;
    m_lastPhase = what;
    if (newPhase || m_reloadClock.elapsed() >= kReloadIntervalMs) {
        m_reloadClock.restart();
        QString error;
        if (m_campaign && m_campaign->reload(&error))
            refresh();
    }
}

void CampaignPage::runFinished(bool ok, bool cancelled, const QString &message)
{
    m_runningPosition = 0;
    QString error;
    if (m_campaign && !m_campaign->reload(&error))
        say(error, true);
    if (ok) {
        m_progress->setValue(m_progress->maximum());
        m_runStatus->setText(tr("Finished."));
        const auto next = m_campaign ? m_campaign->nextStep() : std::nullopt;
        std::optional<store::Result> verdict;
        if (m_campaign && !next)
            for (const auto &s : m_campaign->steps())
                if (s.kind == store::StepKind::Comparison)
                    verdict = m_campaign->currentResult(s.position, store::ResultKind::Comparison);
        if (next)
            say(tr("Done; next: step %1 (%2).").arg(*next).arg(procedure::stepTitle(m_campaign->step(*next)->kind)));
        else if (verdict)
            say(tr("The campaign is complete. Verdict: %1 (double-click the comparison's result for the figures).")
                    .arg(verdict->coefficients.value(QStringLiteral("verdict")).toString()));
        else
            say(tr("The campaign is complete."));
    } else {
        m_runStatus->setText(cancelled ? tr("Cancelled.") : tr("Failed."));
        say(message, !cancelled);
    }
    reload();
    if (m_database)
        m_database->notifyChanged();
}

void CampaignPage::cancelRun()
{
    if (isRunning()) {
        m_job->cancel();
        if (m_benchStep)
            m_benchStep->cancel();
        m_runStatus->setText(tr("Cancelling…"));
    }
}

bool CampaignPage::skipStep(int position, const QString &reason)
{
    if (!m_campaign || isRunning())
        return false;
    QString error;
    if (!m_campaign->skip(position, reason.trimmed(), &error)) {
        say(tr("Step %1 was not skipped: %2").arg(position).arg(error), true);
        return false;
    }
    say(tr("Step %1 skipped: %2").arg(position).arg(reason.trimmed()));
    reload();
    m_database->notifyChanged();
    return true;
}

bool CampaignPage::failStep(int position, const QString &reason)
{
    if (!m_campaign || isRunning())
        return false;
    QString error;
    if (!m_campaign->fail(position, reason.trimmed(), &error)) {
        say(tr("Step %1 was not marked failed: %2").arg(position).arg(error), true);
        return false;
    }
    say(tr("Step %1 failed: %2").arg(position).arg(reason.trimmed()));
    reload();
    m_database->notifyChanged();
    return true;
}

bool CampaignPage::redoStep(int position, const QString &reason)
{
    if (!m_campaign || isRunning())
        return false;
    if (!m_campaign->step(position))
        return false;
    return startRun(position, false, reason.trimmed(), true);
}

void CampaignPage::askAndSkip()
{
    const int position = actedOnPosition();
    if (const auto r = askReason(tr("Skip step %1").arg(position), tr("Why is this step skipped?")))
        skipStep(position, *r);
}

void CampaignPage::askAndFail()
{
    const int position = actedOnPosition();
    if (const auto r = askReason(tr("Mark step %1 failed").arg(position), tr("What went wrong?")))
        failStep(position, *r);
}

void CampaignPage::askAndRedo()
{
    const int position = actedOnPosition();
    const auto check = m_campaign ? m_campaign->checkStart(position) : procedure::Campaign::StartCheck{};
    if (check.verdict == procedure::Campaign::StartCheck::Verdict::Refused) {
        say(check.why, true);
        return;
    }
    if (const auto r = askReason(tr("Redo step %1").arg(position), check.why.isEmpty() ? tr("Why is it run again?") : check.why))
        redoStep(position, *r);
}

} // namespace imulab::ui
