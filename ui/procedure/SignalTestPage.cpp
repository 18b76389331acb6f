#include "procedure/SignalTestPage.h"

#include "acquisition/Recorder.h"
#include "devices/DevicePanel.h"
#include "devices/RecordPanel.h"
#include "io/SimulatedSource.h"
#include "lab/LabDatabase.h"
#include "procedure/CampaignTemplate.h"
#include "procedure/ReferenceFileDialog.h"
#include "procedure/ReferenceRecording.h"
#include "procedure/SignalResults.h"
#include "procedure/SignalRunPlots.h"
#include "sim/ReferenceAccelerometer.h"
#include "store/Database.h"
#include "store/Keywords.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/Sql.h"
#include "units/Duration.h"
#include "units/Units.h"
#include "vibration/RunRecorder.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QLoggingCategory>
#include <QPushButton>
#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QSplitter>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

Q_LOGGING_CATEGORY(lcSignalTests, "imulab.ui.signaltests")

namespace imulab::ui {

namespace {

enum Column { Number, Name, Setting, State, Amplitude, Before, Error, VsReference, Cv, Thd, Cross, ColumnCount };

constexpr double kG = units::kStandardGravity;
const char *const kStateKey = "run_recordings";     ///< the step's state: run index → recording id
const char *const kReferenceKey = "run_references"; ///< run index → the reference accelerometer's recording

QString sha256Of(const QString &path)
{
    QFile f(path);
    QCryptographicHash h(QCryptographicHash::Sha256);
    return f.open(QIODevice::ReadOnly) && h.addData(&f) ? QString::fromLatin1(h.result().toHex()) : QString();
}

QString percent(double fraction, int decimals = 2) { return QStringLiteral("%1 %").arg(fraction * 100, 0, 'f', decimals); }

} // namespace

SignalTestPage::SignalTestPage(LabDatabase *database, QWidget *parent)
    : QWidget(parent), m_database(database), m_recorder(new RunRecorder(this)), m_timer(new QTimer(this))
{
    setObjectName(QStringLiteral("signalTestPage"));
    m_timer->setSingleShot(true);
    connect(m_timer, &QTimer::timeout, this, &SignalTestPage::stopRun);
    connect(m_recorder, &RunRecorder::stored, this, &SignalTestPage::runStored);
    connect(m_recorder, &RunRecorder::problem, this, [this](const QString &m) { say(m, true); });
    buildLayout();
    updateActions();
}

SignalTestPage::~SignalTestPage()
{
    if (isRecording())
        stopRun();
}

void SignalTestPage::setBench(RecordPanel *record, DevicePanel *device)
{
    m_record = record;
    m_device = device;
    m_recorder->setBench(record, device);
    if (device)
        connect(device, &DevicePanel::stateChanged, this, &SignalTestPage::updateActions);
    updateActions();
}

void SignalTestPage::buildLayout()
{
    auto *column = new QVBoxLayout(this);
    m_title = new QLabel(this);
    m_title->setObjectName(QStringLiteral("signalTitle"));
    m_title->setStyleSheet(QStringLiteral("font-size: 15pt; font-weight: bold;"));
    column->addWidget(m_title);
    auto *controls = new QHBoxLayout;
    m_instruction = new QLabel(this);
    m_instruction->setObjectName(QStringLiteral("signalInstruction"));
    m_instruction->setWordWrap(true);
    m_instruction->setStyleSheet(QStringLiteral("font-size: 13pt; padding: 6px; background: #eef4fb; border: 1px solid #9bb8d9;"));
    m_start = new QPushButton(tr("Start run"), this);
    m_start->setObjectName(QStringLiteral("signalStart"));
    m_start->setMinimumHeight(44);
    m_start->setToolTip(tr("Start the shaker as shown, then this: the bench device is recorded for the run's planned time"));
    m_stop = new QPushButton(tr("Stop"), this);
    m_stop->setObjectName(QStringLiteral("signalStop"));
    m_stop->setMinimumHeight(44);
    m_stop->setToolTip(tr("Stop this run's recording now; it is kept and measured"));
    m_reference = new QPushButton(tr("Reference file…"), this);
    m_reference->setObjectName(QStringLiteral("signalReference"));
    m_reference->setMinimumHeight(44);
    m_reference->setToolTip(tr("Attach the reference accelerometer's record of the selected run, as the DAQ wrote it (CSV or WAV)"));
    connect(m_start, &QPushButton::clicked, this, [this] { startRun(); });
    connect(m_stop, &QPushButton::clicked, this, &SignalTestPage::stopRun);
    connect(m_reference, &QPushButton::clicked, this, &SignalTestPage::chooseReferenceFile);
    controls->addWidget(m_instruction, 1);
    controls->addWidget(m_start);
    controls->addWidget(m_stop);
    controls->addWidget(m_reference);
    column->addLayout(controls);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("signalStatus"));
    m_status->setWordWrap(true);
    column->addWidget(m_status);

    auto *split = new QSplitter(Qt::Vertical, this);
    m_table = new QTableWidget(0, ColumnCount, split);
    m_table->setObjectName(QStringLiteral("signalRuns"));
    m_table->setHorizontalHeaderLabels({tr("#"), tr("Run"), tr("Set on the shaker"), tr("State"), tr("Amplitude (g)"),
                                        tr("Before vibration"), tr("Error vs commanded"), tr("Error vs reference"), tr("Amplitude CV"), tr("THD"),
                                        tr("Cross-axis (max)")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(Setting, QHeaderView::Stretch);
    m_table->verticalHeader()->setVisible(false);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, [this] {
        showRun(m_table->currentRow());
        updateActions();
    });
    m_across = new QLabel(this);
    m_across->setObjectName(QStringLiteral("signalAcross"));
    m_across->setWordWrap(true);
    m_across->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *lower = new QWidget(split);
    auto *row = new QHBoxLayout(lower);
    row->setContentsMargins(0, 0, 0, 0);
    m_figuresText = new QLabel(lower);
    m_figuresText->setObjectName(QStringLiteral("signalFigures"));
    m_figuresText->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_figuresText->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    m_figuresText->setMinimumWidth(300);
    m_plots = new SignalRunPlots(lower);
    row->addWidget(m_figuresText);
    row->addWidget(m_plots, 1);
    auto *upper = new QWidget(split);
    auto *upperColumn = new QVBoxLayout(upper);
    upperColumn->setContentsMargins(0, 0, 0, 0);
    upperColumn->addWidget(m_table, 1);
    upperColumn->addWidget(m_across);
    split->addWidget(upper);
    split->addWidget(lower);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 2);
    column->addWidget(split, 1);
}

bool SignalTestPage::openStep(qint64 sessionId, int position)
{
    if (isRecording()) {
        say(tr("Run %1 is being recorded: stop it before another step opens.").arg(m_recordingRun + 1), true);
        return false;
    }
    QString error;
    auto c = procedure::Campaign::open(*m_database->connection(), sessionId, store::defaultActor(), &error);
    const store::Step *s = c ? c->step(position) : nullptr;
    if (!s || (s->kind != store::StepKind::SignalTests && s->kind != store::StepKind::SignalTestsAfter)) {
        say(s ? tr("Step %1 is not a signal-test step.").arg(position) : error, true);
        return false;
    }
    std::vector<procedure::SignalRun> runs;
    for (const auto &v : s->parameters.value(QStringLiteral("runs")).toArray()) {
        auto run = procedure::SignalRun::fromJson(v.toObject(), &error);
        if (!run) {
            say(tr("Step %1 cannot run: %2").arg(position).arg(error), true);
            return false;
        }
        runs.push_back(std::move(*run));
    }
    m_campaign = std::move(c);
    m_position = position;
    m_runs = std::move(runs);
    m_figures.clear();
    m_samples.clear();
    m_failures.clear();
    m_before.clear();
    // An after step shows each run beside the same run before the vibration (its stored result).
    if (s->kind == store::StepKind::SignalTestsAfter)
        for (const auto &step : m_campaign->steps())
            if (step.kind == store::StepKind::SignalTests)
                for (const auto &run : m_runs)
                    if (const auto r = procedure::currentSignalTestResult(*m_campaign, step.position, run.name))
                        m_before[run.name] = r->coefficients;
    m_table->setColumnHidden(Before, s->kind != store::StepKind::SignalTestsAfter);
    m_title->setText(tr("Step %1: %2 · unit %3 · campaign %4")
                         .arg(position)
                         .arg(procedure::stepTitle(s->kind), m_campaign->unitSerial())
                         .arg(sessionId));
    // What was recorded before (another shift, a restart) is measured again from the store.
    const QJsonObject done = runRecordings();
    for (auto it = done.begin(); it != done.end(); ++it)
        measure(it.key().toInt(), qint64(it.value().toDouble()));
    fillTable();
    const int next = nextPending();
    m_table->selectRow(next >= 0 ? next : 0);
    say(next >= 0 ? tr("%1 of %2 runs recorded.").arg(done.size()).arg(m_runs.size())
                  : tr("All %1 runs are recorded: mark step %2 done in the Campaign tab.").arg(m_runs.size()).arg(position));
    updateActions();
    return true;
}

QJsonObject SignalTestPage::runRecordings() const
{
    const store::Step *s = m_campaign ? m_campaign->step(m_position) : nullptr;
    return s ? s->state.value(QLatin1String(kStateKey)).toObject() : QJsonObject{};
}

QJsonObject SignalTestPage::runReferences() const
{
    const store::Step *s = m_campaign ? m_campaign->step(m_position) : nullptr;
    return s ? s->state.value(QLatin1String(kReferenceKey)).toObject() : QJsonObject{};
}

bool SignalTestPage::note(const char *key, int index, qint64 recordingId)
{
    QString error;
    QJsonObject state = m_campaign->step(m_position)->state;
    QJsonObject byRun = state.value(QLatin1String(key)).toObject();
    byRun.insert(QString::number(index), recordingId);
    state.insert(QLatin1String(key), byRun);
    if (m_campaign->setState(m_position, state, &error))
        return true;
    say(tr("Run %1: recording %2 is stored, but the step could not note it: %3").arg(index + 1).arg(recordingId).arg(error), true);
    return false;
}

const procedure::SignalRunFigures *SignalTestPage::figures(int index) const
{
    const auto it = m_figures.find(index);
    return it == m_figures.end() ? nullptr : &it->second;
}

int SignalTestPage::nextPending() const
{
    const QJsonObject done = runRecordings();
    for (int i = 0; i < int(m_runs.size()); ++i)
        if (!done.contains(QString::number(i)))
            return i;
    return -1;
}

void SignalTestPage::fillTable()
{
    const QJsonObject done = runRecordings();
    m_table->setRowCount(int(m_runs.size()));
    for (int i = 0; i < int(m_runs.size()); ++i) {
        const auto &run = m_runs[std::size_t(i)];
        const auto *f = figures(i);
        QString state = tr("pending");
        if (i == m_recordingRun)
            state = tr("recording…");
        else if (done.contains(QString::number(i)))
            state = m_failures.count(i) ? tr("recording %1: no figures").arg(done.value(QString::number(i)).toInteger())
                                        : tr("recording %1").arg(done.value(QString::number(i)).toInteger());
        const double cross = f ? std::max({f->crossAxis[0], f->crossAxis[1], f->crossAxis[2]}) : 0;
        const QStringList cells{QString::number(i + 1),
                                run.name,
                                run.instruction(),
                                state,
                                f ? QString::number(f->fit.amplitude / kG, 'f', 4) : QString(),
                                beforeText(i),
                                f ? QStringLiteral("%1 %").arg(f->amplitudeErrorPercent, 0, 'f', 2) : QString(),
                                f && f->reference ? QStringLiteral("%1 %").arg(f->reference->amplitudeErrorPercent, 0, 'f', 2)
                                : f               ? tr("no reference")
                                                  : QString(),
                                f && run.kind == procedure::SignalRun::Kind::Sine ? percent(f->stability.cv, 3) : QString(),
                                f && run.kind == procedure::SignalRun::Kind::Sine ? percent(f->thd) : QString(),
                                f ? percent(cross) : QString()};
        for (int c = 0; c < ColumnCount; ++c) {
            auto *item = new QTableWidgetItem(cells[c]);
            if (c == State && m_failures.count(i))
                item->setToolTip(m_failures.at(i));
            m_table->setItem(i, c, item);
        }
    }
    m_across->setText(acrossRuns());
}

QString SignalTestPage::beforeText(int index) const
{
    const auto it = m_before.find(m_runs[std::size_t(index)].name);
    if (it == m_before.end())
        return m_table->isColumnHidden(Before) ? QString() : tr("not measured");
    const double before = it->second.value(QStringLiteral("amplitude")).toDouble();
    const auto *f = figures(index);
    return f && before > 0 ? tr("%1 g (now %2 %)").arg(before / kG, 0, 'f', 4).arg((f->fit.amplitude / before - 1) * 100, 0, 'f', 2)
                           : tr("%1 g").arg(before / kG, 0, 'f', 4);
}

QString SignalTestPage::acrossRuns() const
{
    std::vector<const procedure::SignalRunFigures *> measured;
    for (int i = 0; i < int(m_runs.size()); ++i)
        measured.push_back(figures(i));
    QStringList lines;
    for (const auto &c : procedure::compareSignalRuns(m_runs, measured))
        lines << c.describe();
    return lines.isEmpty() ? tr("Across runs: nothing to compare yet (two levels, two frequencies or a sweep both ways).")
                           : tr("Across runs: %1.").arg(lines.join(QStringLiteral("; ")));
}

bool SignalTestPage::startRun(int index)
{
    if (index < 0)
        index = m_table->currentRow() >= 0 ? m_table->currentRow() : nextPending();
    const store::Step *s = m_campaign ? m_campaign->step(m_position) : nullptr;
    const auto refuse = [this](const QString &why) {
        say(why, true);
        return false;
    };
    if (!s || index < 0 || index >= int(m_runs.size()))
        return refuse(tr("No run to record."));
    if (isRecording())
        return refuse(tr("Run %1 is being recorded.").arg(m_recordingRun + 1));
    if (s->status != store::StepStatus::Running)
        return refuse(tr("Step %1 is %2: start it from the Campaign tab (Open bench tool).").arg(m_position).arg(store::keyword(s->status)));
    if (!m_recorder->hasBench() || !m_recorder->deviceConnected())
        return refuse(tr("No device is connected: connect the unit in the Live tab first."));
    const auto &run = m_runs[std::size_t(index)];
    QJsonObject link = s->parameters.value(QStringLiteral("runs")).toArray().at(index).toObject();
    link.insert(QStringLiteral("run"), index + 1);
    m_recordingRun = index;
    setShaking(run);
    m_recorder->startStepRun(s->kind, QStringLiteral("signal_test"), link, tr("signal test, run %1: %2").arg(index + 1).arg(run.name),
                             m_campaign->unitSerial(), m_campaign->session().id);
    if (!m_recorder->recordingInProgress() && !m_record->recorder()->isStopping()) {
        m_recordingRun = -1;
        setShaking(std::nullopt);
        updateActions();
        return false; // the recorder said why
    }
    // The run's planned time (a virtual device runs at real time too), and a quarter second for the
    // recording's own start: a run is measured whole or it is cut short at the end.
    m_timer->start(int(std::ceil(run.durationS * 1000)) + 250);
    fillTable();
    say(tr("Recording run %1 for %2: %3").arg(index + 1).arg(units::formatDuration(run.durationS), run.instruction()));
    updateActions();
    return true;
}

void SignalTestPage::stopRun()
{
    m_timer->stop();
    if (isRecording())
        m_recorder->endStepRun();
}

void SignalTestPage::setShaking(const std::optional<procedure::SignalRun> &run)
{
    // The virtual unit is shaken as the run commands; a real one by the shaker the technician set.
    // The motion is kept: the virtual reference accelerometer reads the same one.
    m_shaking.reset();
    auto *source = m_device ? qobject_cast<io::SimulatedSource *>(m_device->source()) : nullptr;
    if (!source)
        return;
    std::optional<sim::SineMotion> applied;
    const auto apply = [source, run, &applied] {
        if (run)
            applied = run->motion(source->imu().time());
        source->setVibration(applied ? std::vector<sim::SineMotion>{*applied} : std::vector<sim::SineMotion>{});
    };
    if (source->thread() == QThread::currentThread())
        apply();
    else
        QMetaObject::invokeMethod(source, apply, Qt::BlockingQueuedConnection);
    m_shaking = applied;
}

void SignalTestPage::runStored(qint64 recordingId, const QJsonObject &, bool ok, const QString &message)
{
    const int index = m_recordingRun;
    const std::optional<sim::SineMotion> motion = m_shaking;
    m_recordingRun = -1;
    setShaking(std::nullopt);
    if (index < 0 || !m_campaign)
        return;
    if (!ok)
        say(tr("Run %1: the recording ended with a problem: %2").arg(index + 1).arg(message), true);
    note(kStateKey, index, recordingId);
    QString error;
    const auto &run = m_runs[std::size_t(index)];
    // A reference of an earlier take is not this one's.
    forgetReference(index);
    if (motion) {
        // The virtual reference accelerometer beside the virtual unit read the same motion over the
        // run's recorded span, on its own 1 kHz clock.
        const auto span = store::RecordingRepository(*m_database->connection(), store::defaultActor()).byId(recordingId, &error);
        if (span && span->tFirst && span->tLast) {
            const auto seed = std::uint64_t(recordingId) * 7919u;
            const TimeSeries ref = sim::readReference({*motion}, run.axis, *span->tFirst, *span->tLast - *span->tFirst, seed);
            const auto id = procedure::storeReferenceRecording(
                *m_database->connection(), *m_campaign, m_position, index, run, ref, store::SourceKind::Virtual,
                {{QStringLiteral("kind"), QStringLiteral("virtual reference accelerometer")}, {QStringLiteral("seed"), QString::number(seed)}},
                &error);
            if (id)
                note(kReferenceKey, index, *id);
            else
                say(tr("Run %1: the reference accelerometer's record could not be stored: %2").arg(index + 1).arg(error), true);
        }
    }
    const bool measured = measure(index, recordingId);
    if (measured)
        storeResult(index, recordingId);
    Q_EMIT recorded(recordingId);
    fillTable();
    const int next = nextPending();
    m_table->selectRow(measured && next >= 0 ? next : index);
    showRun(index);
    if (measured) {
        const auto &f = m_figures.at(index);
        say(tr("Run %1 recorded (recording %2): %3 g, %4 against the commanded %5 g%6.%7")
                .arg(index + 1)
                .arg(recordingId)
                .arg(f.fit.amplitude / kG, 0, 'f', 4)
                .arg(QStringLiteral("%1 %").arg(f.amplitudeErrorPercent, 0, 'f', 2))
                .arg(run.amplitude / kG, 0, 'g', 4)
                .arg(f.reference ? tr(", %1 against the reference").arg(QStringLiteral("%1 %").arg(f.reference->amplitudeErrorPercent, 0, 'f', 2))
                                 : QString())
                .arg(next >= 0 ? tr(" Next: run %1.").arg(next + 1)
                               : tr(" All runs are recorded: mark step %1 done in the Campaign tab.").arg(m_position)));
    }
    updateActions();
}

void SignalTestPage::forgetReference(int index)
{
    QString error;
    QJsonObject state = m_campaign->step(m_position)->state;
    QJsonObject refs = state.value(QLatin1String(kReferenceKey)).toObject();
    if (!refs.contains(QString::number(index)))
        return;
    refs.remove(QString::number(index));
    state.insert(QLatin1String(kReferenceKey), refs);
    if (!m_campaign->setState(m_position, state, &error))
        say(tr("Run %1: the step could not forget its earlier reference: %2").arg(index + 1).arg(error), true);
}

void SignalTestPage::storeResult(int index, qint64 recordingId, const QString &reason)
{
    QString error;
    const QJsonObject plan = m_campaign->step(m_position)->parameters.value(QStringLiteral("runs")).toArray().at(index).toObject();
    const QJsonValue ref = runReferences().value(QString::number(index));
    const std::optional<qint64> referenceId = ref.isDouble() ? std::optional<qint64>(qint64(ref.toDouble())) : std::nullopt;
    if (!procedure::saveSignalTestResult(*m_database->connection(), *m_campaign, m_position, recordingId, plan, m_runs[std::size_t(index)],
                                         m_figures.at(index), &error, referenceId, reason))
        say(tr("Run %1's figures could not be stored: %2").arg(index + 1).arg(error), true);
    m_campaign->reload(&error);
}

bool SignalTestPage::attachReferenceFile(int index, const QString &path, io::ReferenceFileOptions options)
{
    const QJsonValue recording = runRecordings().value(QString::number(index));
    if (!m_campaign || index < 0 || index >= int(m_runs.size()) || !recording.isDouble()) {
        say(tr("Record the run before its reference is attached."), true);
        return false;
    }
    const qint64 recordingId = qint64(recording.toDouble());
    QString error, source;
    const auto rec = store::RecordingRepository(*m_database->connection(), store::defaultActor()).byId(recordingId, &error);
    if (rec && rec->tFirst) { // the DAQ's clock is its own: its start is given from the run's first sample
        options.wavStartS += *rec->tFirst;
        options.tableOffsetS += *rec->tFirst;
    }
    const auto series = io::readReferenceFile(path, options, &source, &error);
    const auto &run = m_runs[std::size_t(index)];
    // Measured against it before anything is stored: a reference that does not fit the run is
    // refused, not linked to it.
    auto block = series ? store::readRecording(*m_database->connection(), recordingId, &error, nullptr, kAccChannels | kTimeChannel)
                        : std::nullopt;
    auto f = block ? procedure::analyseSignalRun(run, *block, &error, &*series) : std::nullopt;
    const auto id = f ? procedure::storeReferenceRecording(
                            *m_database->connection(), *m_campaign, m_position, index, run, *series, store::SourceKind::Import,
                            {{QStringLiteral("file"), QFileInfo(path).absoluteFilePath()},
                             {QStringLiteral("sha256"), sha256Of(path)},
                             {QStringLiteral("read_as"), source},
                             {QStringLiteral("sensitivity_mv_per_g"), options.mvPerG ? QJsonValue(*options.mvPerG) : QJsonValue()},
                             {QStringLiteral("full_scale_v"), options.fullScaleV ? QJsonValue(*options.fullScaleV) : QJsonValue()}},
                            &error)
                      : std::nullopt;
    if (!id) {
        say(tr("Run %1: the reference cannot be attached: %2").arg(index + 1).arg(error), true);
        return false;
    }
    note(kReferenceKey, index, *id);
    m_figures[index] = std::move(*f);
    m_samples[index] = std::move(*block);
    m_failures.erase(index);
    storeResult(index, recordingId, tr("run '%1' measured against the reference file %2 (recording %3)").arg(run.name, QFileInfo(path).fileName()).arg(*id));
    fillTable();
    showRun(index);
    say(tr("Run %1 against its reference (%2, recording %3): the unit reads %4 against it, lagging %5 ms.")
                .arg(index + 1)
                .arg(source)
                .arg(*id)
                .arg(QStringLiteral("%1 %").arg(figures(index)->reference->amplitudeErrorPercent, 0, 'f', 2))
                .arg(figures(index)->reference->delayS * 1000, 0, 'f', 2));
    updateActions();
    return true;
}

void SignalTestPage::chooseReferenceFile()
{
    const int index = m_table->currentRow();
    if (index < 0 || index >= int(m_runs.size()))
        return;
    ReferenceFileDialog dialog(m_runs[std::size_t(index)].name, this);
    if (dialog.exec() == QDialog::Accepted)
        attachReferenceFile(index, dialog.path(), dialog.options());
}

bool SignalTestPage::measure(int index, qint64 recordingId)
{
    if (index < 0 || index >= int(m_runs.size()))
        return false;
    QString error;
    auto block = store::readRecording(*m_database->connection(), recordingId, &error, nullptr, kAccChannels | kTimeChannel);
    std::optional<TimeSeries> reference;
    const QJsonValue ref = runReferences().value(QString::number(index));
    if (block && ref.isDouble()) {
        reference = procedure::readReferenceRecording(*m_database->connection(), qint64(ref.toDouble()), m_runs[std::size_t(index)].axis, &error);
        if (!reference)
            block.reset();
    }
    std::optional<procedure::SignalRunFigures> f;
    if (block)
        f = procedure::analyseSignalRun(m_runs[std::size_t(index)], *block, &error, reference ? &*reference : nullptr);
    m_figures.erase(index);
    m_failures.erase(index);
    if (!f) {
        m_failures[index] = error;
        say(tr("Run %1 (recording %2) gives no figures: %3").arg(index + 1).arg(recordingId).arg(error), true);
        return false;
    }
    m_figures[index] = std::move(*f);
    m_samples[index] = std::move(*block);
    return true;
}

void SignalTestPage::showRun(int index)
{
    if (index < 0 || index >= int(m_runs.size())) {
        m_instruction->clear();
        m_figuresText->clear();
        m_plots->clear();
        return;
    }
    const auto &run = m_runs[std::size_t(index)];
    m_instruction->setText(tr("Run %1 of %2 — %3").arg(index + 1).arg(m_runs.size()).arg(run.instruction()));
    const auto *f = figures(index);
    if (!f) {
        m_figuresText->setText(m_failures.count(index) ? tr("<b>No figures</b><br>%1").arg(m_failures.at(index).toHtmlEscaped())
                                                       : tr("Not recorded yet."));
        m_plots->clear();
        return;
    }
    m_figuresText->setText(figuresHtml(index));
    const auto b = m_before.find(run.name);
    m_plots->show(run, *f, m_samples.at(index), b == m_before.end() ? QJsonObject{} : b->second);
}

QString SignalTestPage::figuresHtml(int index) const
{
    const auto &run = m_runs[std::size_t(index)];
    const auto *f = figures(index);
    const char *axes[] = {"x", "y", "z"};
    QString html = tr("<table>"
                      "<tr><td>Amplitude</td><td align=right>%1 g</td></tr>"
                      "<tr><td>Commanded</td><td align=right>%2 g</td></tr>"
                      "<tr><td>Error</td><td align=right>%3 %</td></tr>"
                      "<tr><td>Frequency</td><td align=right>%4 Hz</td></tr>")
                       .arg(f->fit.amplitude / kG, 0, 'f', 5)
                       .arg(run.amplitude / kG, 0, 'g', 4)
                       .arg(f->amplitudeErrorPercent, 0, 'f', 3)
                       .arg(f->fit.frequencyHz, 0, 'f', 4);
    if (run.kind == procedure::SignalRun::Kind::Sine)
        html += tr("<tr><td>Frequency error</td><td align=right>%1 ppm</td></tr>"
                   "<tr><td>THD</td><td align=right>%2 %</td></tr>"
                   "<tr><td>THD+N</td><td align=right>%3 %</td></tr>"
                   "<tr><td>Peak residual</td><td align=right>%4 mg</td></tr>")
                    .arg(f->frequencyErrorPpm, 0, 'f', 0)
                    .arg(f->thd * 100, 0, 'f', 3)
                    .arg(f->residual.thdPlusNoise * 100, 0, 'f', 3)
                    .arg(f->residual.peak / kG * 1000, 0, 'f', 3);
    else
        html += tr("<tr><td>Flatness</td><td align=right>%1 dB</td></tr>").arg(f->flatnessDb, 0, 'f', 2);
    html += tr("<tr><td>SINAD</td><td align=right>%1 dB</td></tr>").arg(f->sinadDb, 0, 'f', 1);
    if (run.kind == procedure::SignalRun::Kind::Sine) // a sweep's amplitude follows the response, not time
        html += tr("<tr><td>Amplitude CV</td><td align=right>%1 %</td></tr>"
                   "<tr><td>Peak-to-peak</td><td align=right>%2 mg</td></tr>"
                   "<tr><td>Drift</td><td align=right>%3 %/min</td></tr>")
                    .arg(f->stability.cv * 100, 0, 'f', 3)
                    .arg(f->stability.peakToPeak / kG * 1000, 0, 'f', 3)
                    .arg(f->stability.driftPercentPerMin, 0, 'f', 3);
    if (const auto &r = f->reference)
        html += tr("<tr><td colspan=2><b>Reference accelerometer</b></td></tr>"
                   "<tr><td>Amplitude</td><td align=right>%1 g</td></tr>"
                   "<tr><td>Unit vs reference</td><td align=right>%2 %</td></tr>"
                   "<tr><td>Phase difference</td><td align=right>%3°</td></tr>"
                   "<tr><td>Unit lags by</td><td align=right>%4 ms</td></tr>")
                    .arg(r->amplitude / kG, 0, 'f', 5)
                    .arg(r->amplitudeErrorPercent, 0, 'f', 3)
                    .arg(r->phaseDiffRad * 180 / units::kPi, 0, 'f', 2)
                    .arg(r->delayS * 1000, 0, 'f', 2);
    for (int k = 0; k < 3; ++k)
        if (k != run.axis)
            html += tr("<tr><td>Cross-axis %1</td><td align=right>%2 %</td></tr>").arg(QLatin1String(axes[k])).arg(f->crossAxis[std::size_t(k)] * 100, 0, 'f', 3);
    if (const auto b = m_before.find(run.name); b != m_before.end()) {
        const QJsonObject &o = b->second;
        html += tr("<tr><td colspan=2><b>Before the vibration</b></td></tr>"
                   "<tr><td>Amplitude</td><td align=right>%1 g</td></tr>")
                    .arg(o.value(QStringLiteral("amplitude")).toDouble() / kG, 0, 'f', 5);
        if (run.kind == procedure::SignalRun::Kind::Sine)
            html += tr("<tr><td>THD</td><td align=right>%1 %</td></tr>"
                       "<tr><td>Amplitude CV</td><td align=right>%2 %</td></tr>")
                        .arg(o.value(QStringLiteral("thd")).toDouble() * 100, 0, 'f', 3)
                        .arg(o.value(QStringLiteral("stability")).toObject().value(QStringLiteral("cv")).toDouble() * 100, 0, 'f', 3);
        else
            html += tr("<tr><td>Flatness</td><td align=right>%1 dB</td></tr>")
                        .arg(o.value(QStringLiteral("flatness_db")).toDouble(), 0, 'f', 2);
    }
    return html + QStringLiteral("</table>");
}

void SignalTestPage::updateActions()
{
    const store::Step *s = m_campaign ? m_campaign->step(m_position) : nullptr;
    const bool connected = m_recorder->hasBench() && m_recorder->deviceConnected();
    const int row = m_table->currentRow();
    m_start->setEnabled(s && s->status == store::StepStatus::Running && connected && !isRecording() && row >= 0);
    m_stop->setEnabled(isRecording());
    m_reference->setEnabled(s && s->status == store::StepStatus::Running && !isRecording() && row >= 0 &&
                            runRecordings().contains(QString::number(row)) && !m_database->isReadOnly());
    const bool again = row >= 0 && runRecordings().contains(QString::number(row));
    m_start->setText(row < 0 ? tr("Start run") : again ? tr("Record run %1 again").arg(row + 1) : tr("Start run %1").arg(row + 1));
    if (s && !connected)
        m_start->setToolTip(tr("Connect the unit in the Live tab first"));
}

void SignalTestPage::say(const QString &message, bool isProblem)
{
    m_lastMessage = message;
    m_status->setText(message);
    m_status->setStyleSheet(isProblem ? QStringLiteral("color: #b00020;") : QString());
    if (isProblem) {
        qCWarning(lcSignalTests) << message;
        Q_EMIT problem(message);
    } else {
        qCInfo(lcSignalTests) << message;
    }
}

} // namespace imulab::ui
