#include "vibration/TrackerPage.h"

#include "lab/LabDatabase.h"
#include "vibration/AsdPlot.h"
#include "vibration/EventDialogs.h"
#include "vibration/RunRecorder.h"

#include "analysis/vibration/ControlSpectrum.h"
#include "analysis/vibration/ProfileFigures.h"
#include "procedure/vibration/StepProfiles.h"
#include "store/Database.h"
#include "units/Duration.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QLoggingCategory>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

Q_LOGGING_CATEGORY(lcTracker, "imulab.ui.tracker", QtInfoMsg)

namespace imulab::ui {

namespace vib = procedure::vibration;

namespace {

QString sectionTitle(const vib::Section &s)
{
    const QString kind = s.kind == vib::SectionKind::Endurance     ? TrackerPage::tr("endurance")
                         : s.kind == vib::SectionKind::Functional1 ? TrackerPage::tr("functional (before)")
                                                                   : TrackerPage::tr("functional (after)");
    return TrackerPage::tr("%1 %2").arg(vib::axisName(s.axis), kind);
}

/// h:mm:ss, the running clock an operator reads from across the room.
QString clockText(double seconds)
{
    const qint64 s = qint64(std::floor(std::max(0.0, seconds)));
    return QStringLiteral("%1:%2:%3").arg(s / 3600).arg(s / 60 % 60, 2, 10, QLatin1Char('0')).arg(s % 60, 2, 10, QLatin1Char('0'));
}

QString statusText(vib::SectionStatus s)
{
    switch (s) {
    case vib::SectionStatus::Pending: return TrackerPage::tr("pending");
    case vib::SectionStatus::Running: return TrackerPage::tr("running");
    case vib::SectionStatus::Paused: return TrackerPage::tr("paused");
    case vib::SectionStatus::Interrupted: return TrackerPage::tr("interrupted");
    case vib::SectionStatus::AwaitingDecision: return TrackerPage::tr("awaiting a decision");
    case vib::SectionStatus::Complete: return TrackerPage::tr("complete");
    }
    return {};
}

/// A duration on the timeline: whole seconds and up ("0 s", not "0 ms").
QString barDuration(double seconds)
{
    return seconds < 0.5 ? TrackerPage::tr("0 s") : units::formatDuration(std::round(seconds));
}

QPushButton *bigButton(const QString &text, const QString &name, QWidget *parent)
{
    auto *b = new QPushButton(text, parent);
    b->setObjectName(name);
    b->setMinimumHeight(56);
    QFont f = b->font();
    f.setPointSizeF(f.pointSizeF() * 1.4);
    f.setBold(true);
    b->setFont(f);
    return b;
}

vib::Event eventAt(const vib::Plan &plan, int section, vib::EventType type, const QDateTime &utc)
{
    vib::Event e;
    e.utc = utc;
    e.type = type;
    e.operatorName = store::defaultActor();
    e.axis = plan.sections[std::size_t(section)].axis;
    e.section = plan.sections[std::size_t(section)].kind;
    return e;
}

} // namespace

TrackerPage::TrackerPage(LabDatabase *database, QWidget *parent) : QWidget(parent), m_database(database)
{
    m_title = new QLabel(this);
    QFont big = m_title->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    big.setBold(true);
    m_title->setFont(big);
    m_demo = new QLabel(this);
    m_demo->setObjectName(QStringLiteral("trackerDemo"));
    m_demo->setStyleSheet(QStringLiteral("QLabel { background: #b8860b; color: white; padding: 2px 8px; border-radius: 3px; }"));
    m_demo->hide();
    m_clock = new QLabel(this);
    m_clock->setObjectName(QStringLiteral("trackerClock"));
    QFont clockFont = m_clock->font();
    clockFont.setPointSizeF(clockFont.pointSizeF() * 2.2);
    clockFont.setBold(true);
    m_clock->setFont(clockFont);
    m_overall = new QLabel(this);
    m_message = new QLabel(this);
    m_message->setWordWrap(true);
    m_warnings = new QLabel(this);
    m_warnings->setWordWrap(true);
    m_warnings->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));

    // The timeline: one row per axis, one column per section.
    auto *grid = new QGridLayout;
    const QStringList columns{tr("Functional"), tr("Endurance"), tr("Functional")};
    for (int c = 0; c < 3; ++c)
        grid->addWidget(new QLabel(QStringLiteral("<b>%1</b>").arg(columns[c]), this), 0, c + 1, Qt::AlignHCenter);
    for (int r = 0; r < 3; ++r) {
        auto *label = new QLabel(this);
        label->setObjectName(QStringLiteral("trackerAxis%1").arg(vib::axisName(vib::Axis(r))));
        grid->addWidget(label, r + 1, 0);
        m_axisLabels.push_back(label);
        for (int c = 0; c < 3; ++c) {
            auto *bar = new QProgressBar(this);
            bar->setObjectName(QStringLiteral("trackerBar%1%2").arg(vib::axisName(vib::Axis(r))).arg(c));
            bar->setRange(0, 1000);
            bar->setMinimumHeight(34);
            bar->setTextVisible(true);
            bar->setAlignment(Qt::AlignCenter);
            grid->addWidget(bar, r + 1, c + 1);
            m_bars.push_back(bar);
        }
    }
    grid->setColumnStretch(2, 3); // the endurance column: ten times as long, three times as wide
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(3, 1);

    m_start = bigButton(tr("Start"), QStringLiteral("trackerStart"), this);
    m_pause = bigButton(tr("Pause"), QStringLiteral("trackerPause"), this);
    m_resume = bigButton(tr("Resume"), QStringLiteral("trackerResume"), this);
    m_abort = bigButton(tr("Abort…"), QStringLiteral("trackerAbort"), this);
    m_note = bigButton(tr("Note…"), QStringLiteral("trackerNote"), this);
    m_decision = bigButton(tr("Decision…"), QStringLiteral("trackerDecision"), this);
    m_start->setToolTip(tr("Log the start of the next section's run (after an abort, the run goes on from the credited time)"));
    m_abort->setToolTip(tr("Log that the controller stopped the run, and why: an overtest then waits for a decision"));
    connect(m_start, &QPushButton::clicked, this, [this] { start(); });
    connect(m_pause, &QPushButton::clicked, this, [this] { pause(); });
    connect(m_resume, &QPushButton::clicked, this, [this] { resume(); });
    connect(m_abort, &QPushButton::clicked, this, &TrackerPage::askAbort);
    connect(m_note, &QPushButton::clicked, this, &TrackerPage::askNote);
    connect(m_decision, &QPushButton::clicked, this, &TrackerPage::askDecision);
    auto *buttons = new QHBoxLayout;
    for (auto *b : {m_start, m_pause, m_resume, m_abort, m_note, m_decision})
        buttons->addWidget(b);

    m_factor = new QDoubleSpinBox(this);
    m_factor->setObjectName(QStringLiteral("trackerTimeFactor"));
    m_factor->setRange(1, 100000);
    m_factor->setValue(60);
    m_factor->setPrefix(QStringLiteral("× "));
    m_factor->setToolTip(tr("Schedule seconds per wall-clock second for the virtual shaker"));
    connect(m_factor, &QDoubleSpinBox::valueChanged, this, [this](double f) {
        if (shakerRunning())
            setTimeFactor(f);
    });
    m_virtual = new QPushButton(tr("Run on the virtual shaker"), this);
    m_virtual->setObjectName(QStringLiteral("trackerVirtual"));
    m_virtual->setToolTip(tr("No shaker: the virtual one runs the plan at full level and logs what a controller would"));
    connect(m_virtual, &QPushButton::clicked, this, [this] {
        if (shakerRunning())
            stopVirtualShaker();
        else
            runVirtualShaker(m_factor->value());
    });
    m_recordFunctional = new QCheckBox(tr("Record the IMU during functional sections"), this);
    m_recordFunctional->setObjectName(QStringLiteral("trackerRecordFunctional"));
    m_recordFunctional->setChecked(true);
    m_recordFunctional->setEnabled(false);
    m_recordFunctional->setToolTip(tr("From the bench device (Live tab): one recording per functional run, started and "
                                      "stopped with it and linked to it; endurance sections record nothing"));
    auto *virtualRow = new QHBoxLayout;
    virtualRow->addWidget(m_recordFunctional);
    virtualRow->addSpacing(24);
    virtualRow->addWidget(new QLabel(tr("No shaker at hand:"), this));
    virtualRow->addWidget(m_virtual);
    virtualRow->addWidget(m_factor);
    virtualRow->addStretch();

    m_log = new QTableWidget(0, 7, this);
    m_log->setObjectName(QStringLiteral("trackerLog"));
    m_log->setHorizontalHeaderLabels({tr("Time (local)"), tr("Section"), tr("Event"), tr("Reason"), tr("Level (dB)"), tr("Text"), tr("Operator")});
    m_log->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_log->horizontalHeader()->setStretchLastSection(true);
    m_log->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_log->verticalHeader()->hide();

    m_asd = new AsdPlot(this);
    m_asd->setMinimumSize(360, 260);
    m_figures = new QLabel(this);
    m_figures->setWordWrap(true);
    m_figures->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_control = new QPushButton(tr("Control spectrum…"), this);
    m_control->setObjectName(QStringLiteral("trackerControl"));
    m_control->setToolTip(tr("Draw a control spectrum exported by the shaker controller (CSV: f in Hz, ASD in g²/Hz) over the "
                             "section's profile"));
    connect(m_control, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Control spectrum"), {}, tr("CSV files (*.csv *.txt);;All files (*)"));
        if (!path.isEmpty())
            showControlSpectrum(path);
    });
    m_controlText = new QLabel(this);
    m_controlText->setWordWrap(true);
    auto *profileBox = new QWidget(this);
    auto *profileLayout = new QVBoxLayout(profileBox);
    profileLayout->setContentsMargins(0, 0, 0, 0);
    profileLayout->addWidget(m_asd, 1);
    profileLayout->addWidget(m_figures);
    auto *controlRow = new QHBoxLayout;
    controlRow->addWidget(m_control);
    controlRow->addWidget(m_controlText, 1);
    profileLayout->addLayout(controlRow);

    auto *split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(m_log);
    split->addWidget(profileBox);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);

    auto *head = new QHBoxLayout;
    head->addWidget(m_title);
    head->addWidget(m_demo);
    head->addStretch();
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(head);
    layout->addWidget(m_clock);
    layout->addWidget(m_overall);
    layout->addLayout(grid);
    layout->addLayout(buttons);
    layout->addWidget(m_message);
    layout->addWidget(m_warnings);
    layout->addLayout(virtualRow);
    layout->addWidget(split, 1);

    m_runs = new RunRecorder(this);
    connect(m_runs, &RunRecorder::stored, this, &TrackerPage::runRecorded);
    connect(m_runs, &RunRecorder::problem, this, [this](const QString &m) { say(m, true); });
    // Another lab file opened: what this page holds refers to the old connection.
    if (m_database)
        connect(m_database, &LabDatabase::opened, this, [this] {
            m_shaker.reset();
            m_tracker.reset();
            m_campaign.reset();
            m_runs->drop();
            m_log->setRowCount(0);
            say(tr("Another lab database was opened: open the campaign again from its Campaign tab."), true);
            refresh();
        });
    m_timer = new QTimer(this);
    m_timer->setInterval(200);
    connect(m_timer, &QTimer::timeout, this, &TrackerPage::tick);
    refresh();
}

TrackerPage::~TrackerPage() = default;

qint64 TrackerPage::session() const { return m_campaign ? m_campaign->session().id : 0; }

bool TrackerPage::openSession(qint64 sessionId)
{
    stopVirtualShaker();
    // A run's recording belongs to the campaign it was started for: stopped here, its note not logged
    // into another campaign.
    m_runs->drop();
    m_tracker.reset();
    m_campaign.reset();
    if (!m_database || !m_database->connection()) {
        say(tr("No lab database is open."), true);
        return false;
    }
    QString error;
    m_campaign = procedure::Campaign::open(*m_database->connection(), sessionId, store::defaultActor(), &error);
    if (!m_campaign) {
        say(tr("Campaign %1 cannot be opened: %2").arg(sessionId).arg(error), true);
        refresh();
        return false;
    }
    const auto step = std::find_if(m_campaign->steps().begin(), m_campaign->steps().end(),
                                   [](const store::Step &s) { return s.kind == store::StepKind::Vibration; });
    if (step == m_campaign->steps().end()) {
        say(tr("Campaign %1 has no vibration step.").arg(sessionId), true);
        m_campaign.reset();
        refresh();
        return false;
    }
    m_position = step->position;
    m_tracker = vib::Tracker::open(*m_database->connection(), step->id, step->parameters, store::defaultActor(), &error);
    if (!m_tracker) {
        say(tr("The vibration plan of campaign %1 cannot be read: %2").arg(sessionId).arg(error), true);
        m_campaign.reset();
        refresh();
        return false;
    }
    // A log written ahead of the wall clock (a demo) keeps its clock ahead, so new events follow it.
    m_aheadMs = 0;
    for (const auto &e : m_tracker->events())
        m_aheadMs = std::max(m_aheadMs, QDateTime::currentDateTimeUtc().msecsTo(e.utc));
    m_profileShown = -1;
    say({}, false);
    refresh();
    m_timer->start();
    return true;
}

QDateTime TrackerPage::clock() const
{
    if (m_shaker)
        return m_shakerOrigin.addMSecs(qint64(double(m_shakerWall.elapsed()) * m_timeFactor));
    return QDateTime::currentDateTimeUtc().addMSecs(m_aheadMs);
}

vib::ScheduleState TrackerPage::state() const
{
    return m_tracker ? m_tracker->state(clock()) : vib::ScheduleState{};
}

const std::vector<vib::Event> &TrackerPage::events() const
{
    static const std::vector<vib::Event> none;
    return m_tracker ? m_tracker->events() : none;
}

std::optional<int> TrackerPage::target() const
{
    if (!m_tracker)
        return std::nullopt;
    const auto s = state();
    if (s.current)
        return s.current;
    if (s.pendingDecision)
        return s.pendingDecision;
    for (std::size_t i = 0; i < s.sections.size(); ++i)
        if (s.sections[i].status != vib::SectionStatus::Complete)
            return int(i);
    return std::nullopt;
}

bool TrackerPage::log(vib::Event e)
{
    if (!m_tracker || !m_campaign) {
        say(tr("Open a campaign first."), true);
        return false;
    }
    QString error;
    if (!m_campaign->reload(&error)) {
        say(error, true);
        return false;
    }
    // The log as it stands now (imulab-cli may have logged since), and the event checked against it
    // before anything changes: a refused event must not start the step.
    const store::Step *step = m_campaign->step(m_position);
    auto fresh = vib::Tracker::open(*m_database->connection(), step->id, step->parameters, store::defaultActor(), &error);
    if (!fresh) {
        say(error, true);
        return false;
    }
    m_tracker = std::move(fresh);
    if (const QString why = vib::refuse(m_tracker->plan(), m_tracker->events(), e); !why.isEmpty()) {
        say(tr("Not logged: %1").arg(why), true);
        refresh();
        return false;
    }
    if (step->status != store::StepStatus::Running) {
        if (e.type != vib::EventType::Start) {
            say(tr("The vibration step has not started: its first event is a start."), true);
            return false;
        }
        const auto check = m_campaign->checkStart(m_position);
        if (check.verdict != procedure::Campaign::StartCheck::Verdict::Allowed) {
            say(tr("The vibration step cannot start here: %1. Start it from the Campaign tab, with a reason.").arg(check.why), true);
            return false;
        }
        if (!m_campaign->start(m_position, {}, &error)) {
            say(error, true);
            return false;
        }
    }
    if (!m_tracker->log(e, &error)) {
        say(tr("Not logged: %1").arg(error), true);
        refresh();
        return false;
    }
    qCInfo(lcTracker).noquote() << "campaign" << session() << vib::axisName(e.axis) << vib::sectionName(e.section)
                                << vib::eventTypeName(e.type) << e.utc.toString(Qt::ISODateWithMs);
    say(tr("Logged: %1 %2 at %3 (local time).")
            .arg(sectionTitle(m_tracker->plan().sections[std::size_t(*m_tracker->plan().find(e.axis, e.section))]),
                 vib::eventTypeName(e.type), e.utc.toLocalTime().toString(QStringLiteral("HH:mm:ss"))),
        false);
    followWithRecording(e); // after "Logged", so a recording problem stays on the page
    const auto s = m_tracker->state(e.utc);
    if (std::all_of(s.sections.begin(), s.sections.end(),
                    [](const vib::SectionState &x) { return x.status == vib::SectionStatus::Complete; })) {
        if (m_campaign->reload(&error) && m_campaign->finish(m_position, &error))
            say(tr("Every section is credited: the vibration step is done."), false);
        else
            say(tr("Every section is credited, but the step could not be marked done: %1").arg(error), true);
        stopVirtualShaker();
    }
    refreshLog();
    refresh();
    if (m_database)
        m_database->notifyChanged();
    Q_EMIT logged();
    return true;
}


bool TrackerPage::start()
{
    flushShaker(); // the controller's events due before this press come first
    const auto at = target();
    if (!at) {
        say(tr("Every section is complete."), true);
        return false;
    }
    auto e = eventAt(m_tracker->plan(), *at, vib::EventType::Start, clock());
    e.levelDb = 0.0;
    return log(e);
}

bool TrackerPage::pause()
{
    flushShaker(); // the controller's events due before this press come first
    const auto at = target();
    return at && log(eventAt(m_tracker->plan(), *at, vib::EventType::Pause, clock()));
}

bool TrackerPage::resume()
{
    flushShaker(); // the controller's events due before this press come first
    const auto at = target();
    return at && log(eventAt(m_tracker->plan(), *at, vib::EventType::Resume, clock()));
}

bool TrackerPage::abort(vib::Reason reason, std::optional<double> levelDb, const QString &text)
{
    flushShaker();
    const auto at = target();
    if (!at)
        return false;
    auto e = eventAt(m_tracker->plan(), *at, vib::EventType::Abort, clock());
    e.reason = reason == vib::Reason::None ? vib::Reason::Other : reason;
    e.levelDb = levelDb;
    e.text = text;
    return log(e);
}

bool TrackerPage::note(const QString &text)
{
    flushShaker(); // the controller's events due before this press come first
    const auto at = target();
    auto e = eventAt(m_tracker ? m_tracker->plan() : vib::Plan::paper(), at.value_or(0), vib::EventType::Note, clock());
    e.text = text;
    return log(e);
}

bool TrackerPage::decide(const QString &text)
{
    flushShaker(); // the controller's events due before this press come first
    const auto s = state();
    if (!s.pendingDecision) {
        say(tr("Nothing waits for a decision."), true);
        return false;
    }
    auto e = eventAt(m_tracker->plan(), *s.pendingDecision, vib::EventType::Decision, clock());
    e.text = text;
    return log(e);
}

void TrackerPage::setBench(RecordPanel *record, DevicePanel *device)
{
    m_runs->setBench(record, device);
    m_recordFunctional->setEnabled(m_runs->hasBench());
}

void TrackerPage::setRecordFunctional(bool on) { m_recordFunctional->setChecked(on); }

qint64 TrackerPage::recordingInProgress() const { return m_runs->recordingInProgress(); }

void TrackerPage::followWithRecording(const vib::Event &e)
{
    if (!m_runs->hasBench() || !m_tracker)
        return;
    const bool closes = e.type == vib::EventType::Complete || e.type == vib::EventType::Abort || e.type == vib::EventType::DutFailure;
    if (closes) {
        m_runs->endRun(vib::axisName(e.axis), vib::sectionName(e.section));
        return;
    }
    if (e.type != vib::EventType::Start || e.section == vib::SectionKind::Endurance || !m_recordFunctional->isChecked())
        return;
    const int at = *m_tracker->plan().find(e.axis, e.section);
    if (!m_runs->deviceConnected()) {
        say(tr("No device is connected at the bench: %1 runs without an IMU recording.")
                .arg(sectionTitle(m_tracker->plan().sections[std::size_t(at)])),
            true);
        return;
    }
    m_runs->startRun({{QStringLiteral("axis"), vib::axisName(e.axis)},
                      {QStringLiteral("section"), vib::sectionName(e.section)},
                      {QStringLiteral("run"), m_tracker->state(e.utc).sections[std::size_t(at)].runs},
                      {QStringLiteral("start_event"), e.id}},
                     m_campaign->unitSerial(), session());
}

void TrackerPage::runRecorded(qint64 recordingId, const QJsonObject &link, bool ok, const QString &message)
{
    if (!m_tracker)
        return;
    // The log says which data belong to the run, next to the run's own events.
    const auto at = m_tracker->plan().find(vib::parseAxis(link.value(QStringLiteral("axis")).toString()).value_or(vib::Axis::X),
                                           vib::parseSection(link.value(QStringLiteral("section")).toString()).value_or(vib::SectionKind::Functional1));
    if (!at)
        return;
    auto e = eventAt(m_tracker->plan(), *at, vib::EventType::Note, std::max(clock(), m_tracker->state().sections[std::size_t(*at)].lastEvent));
    const int run = link.value(QStringLiteral("run")).toInt();
    e.text = ok ? tr("IMU recording %1 stored for run %2").arg(recordingId).arg(run)
                : tr("IMU recording %1 of run %2 ended with a problem: %3").arg(recordingId).arg(run).arg(message);
    QString error;
    if (!m_tracker->log(e, &error))
        say(tr("The note of recording %1 was not logged: %2").arg(recordingId).arg(error), true);
    refreshLog();
}

void TrackerPage::runVirtualShaker(double timeFactor, std::vector<vib::Injection> injections)
{
    if (!m_tracker)
        return;
    m_shakerOrigin = clock();
    m_shakerBegin = m_shakerOrigin;
    m_shakerWall.start();
    m_shaker = std::make_unique<vib::VirtualShaker>(m_tracker->plan(), std::move(injections));
    setTimeFactor(timeFactor);
    qCInfo(lcTracker) << "virtual shaker at" << m_timeFactor << "x for campaign" << session();
    tick();
}

void TrackerPage::stopVirtualShaker()
{
    if (!m_shaker)
        return;
    flushShaker();
    if (!m_shaker)
        return;
    const QDateTime now = clock();
    m_aheadMs = QDateTime::currentDateTimeUtc().msecsTo(now);
    m_shaker.reset();
    if (const auto s = state(); s.current) {
        auto e = eventAt(m_tracker->plan(), *s.current, vib::EventType::Abort, now);
        e.operatorName = vib::VirtualShaker::operatorName();
        e.reason = vib::Reason::Operator;
        e.text = tr("the virtual shaker was stopped");
        log(e);
    }
    refresh();
}

void TrackerPage::setTimeFactor(double timeFactor)
{
    flushShaker(); // what fell due at the old speed is logged at its own time
    if (m_shaker) {
        m_shakerOrigin = clock();
        m_shakerWall.restart();
    }
    m_timeFactor = std::max(1.0, timeFactor);
    const QSignalBlocker quiet(m_factor);
    m_factor->setValue(m_timeFactor);
    refresh();
}

void TrackerPage::tick()
{
    flushShaker();
    refresh();
}

void TrackerPage::flushShaker()
{
    if (m_shaker && m_tracker) {
        const QDateTime now = clock();
        // Each event the shaker has due, in order, through log() (the step starts and ends there).
        for (auto e = m_shaker->next(m_tracker->events(), m_shakerBegin); m_shaker && e && e->utc <= now;
             e = m_shaker ? m_shaker->next(m_tracker->events(), m_shakerBegin) : std::nullopt) {
            e->operatorName = vib::VirtualShaker::operatorName();
            if (!log(*e)) {
                const QString why = m_lastMessage;
                m_shaker.reset(); // its run is left as the log has it; the reason stays on the page
                m_aheadMs = QDateTime::currentDateTimeUtc().msecsTo(now);
                say(tr("The virtual shaker stopped: %1").arg(why), true);
                break;
            }
            if (m_shaker)
                m_shaker->logged(*e);
        }
    }
}

void TrackerPage::refresh()
{
    const bool open = m_tracker.has_value();
    const auto s = state();
    const bool complete = open && std::all_of(s.sections.begin(), s.sections.end(),
                                              [](const vib::SectionState &x) { return x.status == vib::SectionStatus::Complete; });
    const bool writable = m_database && !m_database->isReadOnly();
    m_title->setText(open ? tr("Vibration tracker — campaign %1, unit %2, step %3").arg(session()).arg(m_campaign->unitSerial()).arg(m_position)
                          : tr("Vibration tracker — no campaign open"));
    m_demo->setVisible(m_shaker || m_aheadMs > 1000);
    m_demo->setText(m_shaker ? tr("virtual shaker × %1").arg(m_timeFactor) : tr("demo: the schedule's clock is ahead of the wall's"));
    for (std::size_t r = 0; r < m_axisLabels.size(); ++r) {
        const QString axis = vib::axisName(vib::Axis(r));
        const auto progress = std::find_if(s.axes.begin(), s.axes.end(), [&](const vib::AxisProgress &a) { return a.axis == vib::Axis(r); });
        QString text = QStringLiteral("<b>%1</b>").arg(tr("%1 axis").arg(axis));
        if (open && progress != s.axes.end())
            text += QStringLiteral("<br>") + tr("IMU %1 · %2 %").arg(m_tracker->plan().axisMapping.value(axis).toString(QStringLiteral("?")))
                                                 .arg(std::floor(100 * progress->creditedSeconds / std::max(1e-9, progress->plannedSeconds)));
        m_axisLabels[r]->setText(text);
    }
    for (std::size_t i = 0; i < m_bars.size(); ++i) {
        QProgressBar *bar = m_bars[i];
        const auto at = open ? m_tracker->plan().find(vib::Axis(i / 3), vib::SectionKind(i % 3)) : std::nullopt;
        bar->setEnabled(at.has_value());
        if (!at) {
            bar->setValue(0);
            bar->setFormat(open ? tr("not in the plan") : QString());
            continue;
        }
        const auto &sec = s.sections[std::size_t(*at)];
        bar->setValue(int(std::lround(1000 * std::min(1.0, sec.creditedSeconds / sec.section.plannedSeconds))));
        QString text = tr("%1 of %2 · %3").arg(barDuration(sec.creditedSeconds), barDuration(sec.section.plannedSeconds), statusText(sec.status));
        if (sec.runs > 1)
            text += tr(" · %1 runs").arg(sec.runs);
        bar->setFormat(text);
        const bool current = s.current && *s.current == *at;
        bar->setStyleSheet(current ? QStringLiteral("QProgressBar { border: 2px solid #1565c0; }") : QString());
    }
    if (s.current) {
        const auto &sec = s.sections[std::size_t(*s.current)];
        m_clock->setText(tr("%1 · run %2 · %3 · %4 left")
                             .arg(sectionTitle(sec.section))
                             .arg(sec.runs)
                             .arg(clockText(s.currentRunSeconds), clockText(sec.remainingSeconds())));
    } else if (open && complete) {
        m_clock->setText(tr("Schedule complete"));
    } else if (open && s.stopped) {
        m_clock->setText(tr("Stopped: the engineering decision calls for a new unit"));
    } else if (open && s.pendingDecision) {
        m_clock->setText(tr("Stopped: %1 waits for a decision").arg(sectionTitle(s.sections[std::size_t(*s.pendingDecision)].section)));
    } else {
        const auto at = target();
        m_clock->setText(at ? tr("Next: %1").arg(sectionTitle(s.sections[std::size_t(*at)].section)) : QString());
    }
    m_overall->setText(open ? tr("Credited %1 of %2, %3 left%4")
                                  .arg(barDuration(s.creditedSeconds), barDuration(s.plannedSeconds), barDuration(s.remainingSeconds),
                                       s.eta ? tr("; ETA %1 (local time, on the schedule's clock)")
                                                   .arg(s.eta->toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")))
                                             : QString())
                            : QString());
    m_warnings->setText(s.warnings.join(QLatin1Char('\n')));
    m_warnings->setVisible(!s.warnings.isEmpty());
    const bool running = s.current && s.sections[std::size_t(*s.current)].status == vib::SectionStatus::Running;
    const bool paused = s.current && s.sections[std::size_t(*s.current)].status == vib::SectionStatus::Paused;
    const bool canStart = open && !s.current && !s.pendingDecision && !s.stopped && target().has_value();
    m_start->setEnabled(writable && canStart && !m_shaker);
    m_pause->setEnabled(writable && running);
    m_resume->setEnabled(writable && paused);
    m_abort->setEnabled(writable && (running || paused));
    m_note->setEnabled(writable && open);
    m_decision->setEnabled(writable && s.pendingDecision.has_value());
    m_virtual->setEnabled(writable && open && (m_shaker || (!s.stopped && !complete)));
    m_virtual->setText(m_shaker ? tr("Stop the virtual shaker") : tr("Run on the virtual shaker"));
    if (m_log->rowCount() != int(events().size()))
        refreshLog();
    const int shown = s.current.value_or(target().value_or(0));
    if (open && shown != m_profileShown)
        showProfile(shown);
}

void TrackerPage::refreshLog()
{
    const auto &list = events();
    m_log->setRowCount(int(list.size()));
    for (int r = 0; r < int(list.size()); ++r) {
        const auto &e = list[std::size_t(r)];
        const QStringList cells{e.utc.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")),
                                QStringLiteral("%1 %2").arg(vib::axisName(e.axis), vib::sectionName(e.section)),
                                vib::eventTypeName(e.type),
                                vib::reasonName(e.reason),
                                e.levelDb ? QString::number(*e.levelDb, 'f', 1) : QString(),
                                e.text,
                                e.operatorName};
        for (int c = 0; c < cells.size(); ++c)
            m_log->setItem(r, c, new QTableWidgetItem(cells[c]));
    }
    m_log->scrollToBottom();
}

void TrackerPage::showProfile(int section)
{
    m_profileShown = section;
    const vib::Section &sec = m_tracker->plan().sections[std::size_t(section)];
    QString error;
    const auto profile = vib::sectionProfile(m_campaign->step(m_position)->parameters, sec.kind, &error);
    if (!profile) {
        m_figures->setText(tr("%1: %2").arg(sectionTitle(sec), error));
        return;
    }
    const auto &p = *profile;
    // A control spectrum was measured on the section it was imported for: not compared with another.
    if (m_asd->comparison() && p.name != m_controlProfile) {
        m_asd->setControl(std::nullopt);
        m_controlText->clear();
    }
    m_shownProfileName = p.name;
    m_asd->setProfile(p);
    const auto f = vibration::computeFigures(p);
    QString text = tr("<b>%1</b> — profile %2: %3 g rms (broadband %4 g rms), velocity %5 m/s rms, displacement %6 mm rms, "
                      "%7 mm peak to peak (3σ)")
                       .arg(sectionTitle(sec), p.name, vibration::formatFigure(f.grms), vibration::formatFigure(f.grmsBroadband),
                            vibration::formatFigure(f.velocityRmsMPerS), vibration::formatFigure(f.displacementRmsM * 1e3),
                            vibration::formatFigure(f.displacementPeakToPeakM * 1e3));
    for (const auto &w : f.warnings)
        text += QStringLiteral("<br><span style='color:#b00020'>%1</span>").arg(w.toHtmlEscaped());
    m_figures->setText(text);
}

bool TrackerPage::showControlSpectrum(const QString &path)
{
    QString error;
    const auto control = vibration::readControlSpectrum(path, &error);
    if (!control) {
        say(tr("The control spectrum was not read: %1").arg(error), true);
        return false;
    }
    m_asd->setControl(control);
    m_controlProfile = m_shownProfileName;
    const auto &c = m_asd->comparison();
    if (!c) {
        say(tr("No profile is shown to compare the control spectrum with."), true);
        return false;
    }
    m_controlText->setText(tr("%1: %2 g rms (tolerance %3–%4 g rms, %5); %6 lines beyond alarm, %7 beyond abort; worst %8 dB at "
                              "%9 Hz")
                               .arg(QFileInfo(path).fileName(), vibration::formatFigure(c->controlGrms),
                                    vibration::formatFigure(c->grmsLowLimit), vibration::formatFigure(c->grmsHighLimit),
                                    c->grmsWithin ? tr("within") : tr("outside"))
                               .arg(c->alarmLines)
                               .arg(c->abortLines)
                               .arg(vibration::formatFigure(c->worstDeviationDb, 3), vibration::formatFigure(c->worstFrequencyHz)));
    m_controlText->setStyleSheet(c->abortLines > 0 || !c->grmsWithin ? QStringLiteral("QLabel { color: #b00020; }") : QString());
    say({}, false);
    return true;
}

void TrackerPage::say(const QString &text, bool problem)
{
    m_lastMessage = problem ? text : QString();
    m_message->setText(text);
    m_message->setStyleSheet(problem ? QStringLiteral("QLabel { color: #b00020; font-weight: bold; }") : QString());
}

void TrackerPage::askAbort()
{
    if (const auto a = askAbortDetails(this))
        abort(a->reason, a->levelDb, a->text);
}

void TrackerPage::askNote()
{
    bool ok = false;
    const QString text = QInputDialog::getText(this, tr("Note"), tr("Note for the vibration log:"), QLineEdit::Normal, {}, &ok);
    if (ok && !text.trimmed().isEmpty())
        note(text.trimmed());
}

void TrackerPage::askDecision()
{
    if (const auto d = askDecisionText(this))
        decide(*d);
}

} // namespace imulab::ui
