#include "review/ReviewView.h"
#include "DisplayUnits.h"
#include "lab/DisplayNames.h"

#include "Theme.h"
#include "io/CsvSampleWriter.h"
#include "lab/LabDatabase.h"
#include "imulab/version.h"
#include "report/AnalysisReport.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/UnitRepository.h"
#include "units/Units.h"

#include <qcustomplot.h>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>

Q_LOGGING_CATEGORY(lcReview, "imulab.ui.review", QtInfoMsg)

namespace imulab::ui {

namespace {
const QColor kColors[6] = {QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0x1f, 0x77, 0xb4),
                           QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0x1f, 0x77, 0xb4)};
const char *kNames[6] = {"acc_x", "acc_y", "acc_z", "gyro_x", "gyro_y", "gyro_z"};
/// Display scale and unit of a channel: the application's display units.
double displayScale(int c) { return c < 3 ? DisplayUnits::instance().accelScale() : DisplayUnits::instance().rateScale(); }
QString displayUnit(int c) { return c < 3 ? DisplayUnits::instance().accelName() : DisplayUnits::instance().rateName(); }
/// A never-shown plot has no paint buffer yet: replotting it only draws warnings. showEvent() catches up.
void replotIfShown(QCustomPlot *p)
{
    if (!p->viewport().isEmpty())
        p->replot(QCustomPlot::rpQueuedReplot);
}
const std::vector<double> &channelOf(const SampleBlock &b, int c)
{
    return c < 3 ? b.acc[std::size_t(c)] : b.gyro[std::size_t(c - 3)];
}
} // namespace

std::optional<std::array<SpanStats, 6>> spanStatistics(const store::Connection &db, qint64 recordingId, double t0, double t1,
                                                       QString *error)
{
    std::array<SpanStats, 6> out{};
    std::array<double, 6> sum{}, sum2{}, ref{};
    bool first = true;
    store::RecordingReader reader(db);
    const double piece = 600;
    for (double a = t0; a <= t1; a += piece) {
        const double b = std::min(t1, a + piece);
        auto block = reader.read(recordingId, a, b, error);
        if (!block)
            return std::nullopt;
        for (std::size_t i = 0; i < block->size(); ++i) {
            if (block->t[i] >= b && b < t1)
                continue; // the next piece takes it
            for (int c = 0; c < 6; ++c) {
                if (channelOf(*block, c).size() != block->size())
                    continue; // a channel the recording does not have: no statistics, shown as such
                const double v = channelOf(*block, c)[i];
                if (first)
                    ref[std::size_t(c)] = v, out[std::size_t(c)].min = v, out[std::size_t(c)].max = v;
                const double d = v - ref[std::size_t(c)]; // shifted sums: no cancellation near g
                sum[std::size_t(c)] += d;
                sum2[std::size_t(c)] += d * d;
                out[std::size_t(c)].min = std::min(out[std::size_t(c)].min, v);
                out[std::size_t(c)].max = std::max(out[std::size_t(c)].max, v);
                ++out[std::size_t(c)].count;
            }
            first = false;
        }
        if (b >= t1)
            break;
    }
    for (int c = 0; c < 6; ++c) {
        auto &s = out[std::size_t(c)];
        if (s.count == 0)
            continue;
        const double n = double(s.count);
        const double m = sum[std::size_t(c)] / n;
        s.mean = ref[std::size_t(c)] + m;
        s.stddev = s.count > 1 ? std::sqrt(std::max(0.0, (sum2[std::size_t(c)] - n * m * m) / (n - 1))) : 0.0;
    }
    return out;
}

/// Lives on the review thread: its own connection to the lab database.
struct ReviewView::Worker
{
    std::unique_ptr<store::Connection> connection;
    QString path;
    std::atomic<int> latest{0};
    bool ensure(const QString &p, QString *error)
    {
        if (connection && path == p)
            return true;
        connection.reset();
        store::OpenOptions o;
        o.create = false;
        o.migrate = false;
        o.recover = false;
        o.readOnly = true; // it only reads, and so works on a read-only lab database too
        connection = store::Connection::open(p, o, error);
        path = p;
        return connection != nullptr;
    }
};

ReviewView::ReviewView(LabDatabase *database, QWidget *parent)
    : QWidget(parent), m_database(database), m_thread(new QThread(this)), m_context(new QObject),
      m_worker(std::make_shared<Worker>()), m_debounce(new QTimer(this))
{
    setObjectName(QStringLiteral("reviewView"));
    m_thread->setObjectName(QStringLiteral("imulab-review"));
    m_context->moveToThread(m_thread);
    m_thread->start(QThread::LowPriority);
    m_debounce->setSingleShot(true);
    m_debounce->setInterval(60);
    connect(m_debounce, &QTimer::timeout, this, &ReviewView::load);

    m_list = new QComboBox(this);
    m_list->setObjectName(QStringLiteral("reviewRecording"));
    m_list->setMinimumContentsLength(40);
    m_list->setToolTip(tr("The recording to review"));
    // Any change of the selector, by the user or by a reload, shows what it now names.
    connect(m_list, &QComboBox::currentIndexChanged, this, &ReviewView::showSelected);
    m_info = new QLabel(this);
    m_info->setObjectName(QStringLiteral("reviewInfo"));
    auto *top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Recording:"), this));
    top->addWidget(m_list);
    top->addWidget(m_info, 1);

    auto *channels = new QHBoxLayout;
    for (int c = 0; c < 6; ++c) {
        auto *box = new QCheckBox(QLatin1String(kNames[c]), this);
        box->setChecked(true);
        box->setToolTip(tr("Show %1 (%2)").arg(QLatin1String(kNames[c]), displayUnit(c)));
        QPalette p = box->palette();
        p.setColor(QPalette::WindowText, kColors[c]);
        box->setPalette(p);
        connect(box, &QCheckBox::toggled, this, [this, c](bool on) { setChannelVisible(c, on); });
        m_channel[std::size_t(c)] = box;
        channels->addWidget(box);
    }
    channels->addStretch(1);
    m_span = new QLabel(this);
    m_span->setObjectName(QStringLiteral("reviewSpan"));
    m_span->setToolTip(tr("The span in view: start and end in seconds from the start of the recording, its length and sample count"));
    channels->addWidget(m_span);
    m_whole = new QPushButton(tr("Whole recording"), this);
    m_whole->setToolTip(tr("Show the whole recording (Home); zoom with the wheel or +/−, pan by dragging or with the arrow keys"));
    connect(m_whole, &QPushButton::clicked, this, &ReviewView::showWhole);
    m_export = new QPushButton(tr("Export span…"), this);
    m_export->setObjectName(QStringLiteral("reviewExport"));
    m_export->setToolTip(tr("Write the samples of the span in view to a CSV file (SI units, C locale) (Ctrl+E)"));
    m_export->setShortcut(QKeySequence(tr("Ctrl+E")));
    connect(m_export, &QPushButton::clicked, this, &ReviewView::browseExport);
    m_allan = new QPushButton(tr("Allan deviation of this span"), this);
    m_allan->setObjectName(QStringLiteral("reviewAllan"));
    m_allan->setToolTip(tr("Compute the Allan deviation of the span in view in the Allan tab (Ctrl+L)"));
    m_allan->setShortcut(QKeySequence(tr("Ctrl+L")));
    connect(m_allan, &QPushButton::clicked, this, &ReviewView::requestAllan);
    m_report = new QPushButton(tr("Report (PDF)…"), this);
    m_report->setEnabled(false); // until a recording is open
    m_report->setObjectName(QStringLiteral("reviewReport"));
    m_report->setToolTip(tr("The span in view, its statistics and the recording's provenance as a PDF report"));
    connect(m_report, &QPushButton::clicked, this, [this] {
        if (m_recording.id <= 0)
            return;
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the review report"),
                                                          QStringLiteral("recording-%1.pdf").arg(m_recording.id), tr("PDF (*.pdf)"));
        if (!path.isEmpty())
            writeReport(path);
    });
    channels->addWidget(m_whole);
    channels->addWidget(m_export);
    channels->addWidget(m_allan);
    channels->addWidget(m_report);

    auto makePlot = [this](const QString &name) {
        auto *p = new QCustomPlot(this);
        p->setObjectName(name);
        p->setNoAntialiasingOnDrag(true);
        Theme::instance().style(p);
        return p;
    };
    m_overview = makePlot(QStringLiteral("reviewOverview"));
    m_overview->setMinimumHeight(110);
    m_overview->setMaximumHeight(160);
    m_overview->yAxis2->setVisible(true);
    m_overview->xAxis->setLabel(tr("whole recording, s"));
    m_acc = makePlot(QStringLiteral("reviewAccel"));
    m_gyro = makePlot(QStringLiteral("reviewRate"));
    m_gyro->xAxis->setLabel(tr("time (s)"));
    labelAxes();
    connect(&DisplayUnits::instance(), &DisplayUnits::changed, this, [this] {
        labelAxes();
        if (m_recording.id > 0) { // drawn again in the new units, on the same span
            const double t0 = m_t0, t1 = m_t1;
            if (openRecording(m_recording.id))
                setSpan(t0, t1);
        }
    });
    for (int c = 0; c < 6; ++c) {
        QCustomPlot *p = c < 3 ? m_acc : m_gyro;
        QCPGraph *hi = p->addGraph();
        QCPGraph *lo = p->addGraph();
        hi->setName(QLatin1String(kNames[c]));
        hi->setPen(QPen(kColors[c], 1));
        lo->setPen(QPen(kColors[c], 1));
        QColor fill = kColors[c];
        fill.setAlpha(70);
        hi->setBrush(fill);
        hi->setChannelFillGraph(lo);
        QCPGraph *ohi = m_overview->addGraph(m_overview->xAxis, c < 3 ? m_overview->yAxis : m_overview->yAxis2);
        QCPGraph *olo = m_overview->addGraph(m_overview->xAxis, c < 3 ? m_overview->yAxis : m_overview->yAxis2);
        ohi->setPen(QPen(kColors[c], 1));
        olo->setPen(QPen(kColors[c], 1));
        QColor faint = kColors[c];
        faint.setAlpha(35);
        ohi->setBrush(faint);
        ohi->setChannelFillGraph(olo);
    }
    for (QCustomPlot *p : {m_acc, m_gyro}) {
        p->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
        p->axisRect()->setRangeDrag(Qt::Horizontal);
        p->axisRect()->setRangeZoom(Qt::Horizontal);
        connect(p->xAxis, qOverload<const QCPRange &>(&QCPAxis::rangeChanged), this, [this](const QCPRange &r) {
            if (!m_settingRange)
                setSpan(r.lower, r.upper);
        });
    }
    m_spanRect = new QCPItemRect(m_overview);
    m_spanRect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_spanRect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
    m_spanRect->setPen(QPen(QColor(0x80, 0x80, 0x80), 1));
    m_spanRect->setBrush(QColor(0x80, 0x80, 0x80, 50));
    m_spanRect->setVisible(false);
    connect(m_overview, &QCustomPlot::mousePress, this, [this](QMouseEvent *e) {
        // click on the overview: centre the span there
        const double t = m_overview->xAxis->pixelToCoord(e->position().x());
        const double half = (m_t1 - m_t0) / 2;
        setSpan(t - half, t + half);
    });

    m_stats = new QTableWidget(6, 5, this);
    m_stats->setObjectName(QStringLiteral("reviewStats"));
    m_stats->setHorizontalHeaderLabels({tr("Mean"), tr("Std. dev."), tr("Min"), tr("Max"), tr("Samples")});
    QStringList rows;
    for (const char *n : kNames)
        rows << QLatin1String(n);
    m_stats->setVerticalHeaderLabels(rows);
    m_stats->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_stats->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_stats->horizontalHeaderItem(0)->setToolTip(tr("Mean of the span in view"));
    m_stats->horizontalHeaderItem(1)->setToolTip(tr("Sample standard deviation of the span in view (noise plus any motion)"));
    m_stats->setMaximumHeight(250);

    auto *plots = new QSplitter(Qt::Vertical, this);
    plots->setObjectName(QStringLiteral("reviewPlots")); // its sizes are restored on restart
    plots->addWidget(m_overview);
    plots->addWidget(m_acc);
    plots->addWidget(m_gyro);
    plots->setStretchFactor(1, 1);
    plots->setStretchFactor(2, 1);
    auto *column = new QVBoxLayout(this);
    column->addLayout(top);
    column->addLayout(channels);
    column->addWidget(plots, 1);
    column->addWidget(m_stats);

    auto shortcut = [this](const QKeySequence &k, std::function<void()> f) {
        auto *a = new QAction(this);
        a->setShortcut(k);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        connect(a, &QAction::triggered, this, f);
        addAction(a);
    };
    shortcut(QKeySequence(Qt::Key_Home), [this] { showWhole(); });
    shortcut(QKeySequence(Qt::Key_Plus), [this] { zoom(0.5); });
    shortcut(QKeySequence(Qt::Key_Equal), [this] { zoom(0.5); });
    shortcut(QKeySequence(Qt::Key_Minus), [this] { zoom(2); });
    shortcut(QKeySequence(Qt::Key_Left), [this] { pan(-0.25); });
    shortcut(QKeySequence(Qt::Key_Right), [this] { pan(0.25); });

    connect(&Theme::instance(), &Theme::changed, this, &ReviewView::restyle);
    if (m_database)
        connect(m_database, &LabDatabase::changed, this, &ReviewView::reloadList);
    reloadList();
    for (QPushButton *b : {m_whole, m_export, m_allan})
        b->setEnabled(false);
}

ReviewView::~ReviewView()
{
    auto worker = m_worker;
    worker->latest = -1; // queued span loads skip themselves
    // The connection belongs to the review thread: close it there, after what is queued.
    QMetaObject::invokeMethod(m_context, [worker] { worker->connection.reset(); }, Qt::BlockingQueuedConnection);
    m_thread->quit();
    m_thread->wait();
    delete m_context;
}

void ReviewView::labelAxes()
{
    // Named, not only the unit: rotated, the right axis' "°/s" reads upwards as "s/°".
    m_overview->yAxis->setLabel(tr("acc, %1").arg(displayUnit(0)));
    m_overview->yAxis2->setLabel(tr("gyro, %1").arg(displayUnit(3)));
    m_acc->yAxis->setLabel(tr("specific force (%1)").arg(displayUnit(0)));
    m_gyro->yAxis->setLabel(tr("angular rate (%1)").arg(displayUnit(3)));
    replotIfShown(m_overview);
}

void ReviewView::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    for (QCustomPlot *p : {m_overview, m_acc, m_gyro})
        p->replot(QCustomPlot::rpQueuedReplot);
    showSelected();
}

void ReviewView::showSelected()
{
    const qint64 id = m_list->currentData().toLongLong();
    if (id > 0 && id != m_recording.id && isVisible())
        open(id, false);
}

void ReviewView::restyle()
{
    for (QCustomPlot *p : {m_overview, m_acc, m_gyro}) {
        Theme::instance().style(p);
        replotIfShown(p);
    }
}

void ReviewView::post(std::function<void(Worker &)> job)
{
    auto worker = m_worker;
    ++m_pending;
    QMetaObject::invokeMethod(m_context, [worker, job] { job(*worker); }, Qt::QueuedConnection);
}

void ReviewView::reloadList()
{
    const qint64 current = m_recording.id;
    const QSignalBlocker quiet(m_list); // filling moves the index through every item; only the last counts
    m_list->clear();
    if (!m_database || !m_database->isOpen())
        return;
    std::map<qint64, QString> serials;
    for (const auto &u : store::UnitRepository(*m_database->connection(), {}).all())
        serials[u.id] = u.serial;
    for (const auto &r : store::RecordingRepository(*m_database->connection(), {}).list({})) {
        const double minutes = (r.tLast.value_or(0) - r.tFirst.value_or(0)) / 60.0;
        m_list->addItem(tr("#%1 %2 — %3 min, %4 · %5").arg(r.id).arg(serials[r.unitId]).arg(minutes, 0, 'f', 1).arg(statusName(r.status), r.notes), r.id);
    }
    const int i = m_list->findData(current);
    if (i >= 0)
        m_list->setCurrentIndex(i);
    else if (current > 0) { // deleted meanwhile
        m_recording = {};
        m_info->clear();
    }
    showSelected();
}

bool ReviewView::openRecording(qint64 id) { return open(id, true); }

bool ReviewView::open(qint64 id, bool reportProblems)
{
    if (!m_database || !m_database->isOpen())
        return false;
    QString error;
    const auto r = store::RecordingRepository(*m_database->connection(), {}).byId(id, &error);
    if (!r || !r->tFirst || !r->tLast) {
        const QString why = tr("Recording %1 cannot be reviewed: %2").arg(id).arg(error.isEmpty() ? tr("it has no samples") : error);
        // Asked for, it is a notice; merely selected (a recording still starting), the info line says it.
        if (reportProblems)
            Q_EMIT problem(why);
        else
            m_info->setText(why);
        return false;
    }
    m_recording = *r;
    if (const int i = m_list->findData(id); i >= 0)
        m_list->setCurrentIndex(i);
    const double seconds = *r->tLast - *r->tFirst;
    m_info->setStyleSheet(QString());
    m_info->setToolTip(QString());
    m_info->setText(tr("%1 samples at %2 Hz over %3 — %4").arg(QLocale().toString(r->sampleCount))
                        .arg(r->sampleRate)
                        .arg(seconds >= 3600 ? tr("%1 h").arg(seconds / 3600, 0, 'f', 2) : tr("%1 min").arg(seconds / 60, 0, 'f', 1))
                        .arg(statusName(r->status)));
    for (QPushButton *b : {m_whole, m_export, m_allan})
        b->setEnabled(true);
    // The overview of the whole recording, once.
    const QString path = m_database->path();
    const int buckets = std::clamp(m_overview->width(), 200, 2000);
    const double t0 = *r->tFirst, t1 = *r->tLast;
    post([this, path, id, t0, t1, buckets](Worker &w) {
        QString e;
        std::optional<store::Overview> o;
        if (w.ensure(path, &e))
            o = store::RecordingReader(*w.connection).overview(id, t0, t1, buckets, &e);
        QMetaObject::invokeMethod(this, [this, o, e, id] {
            --m_pending;
            if (id != m_recording.id)
                return;
            if (o)
                drawOverview(*o);
            else
                Q_EMIT problem(e);
        });
    });
    // Then every chunk against its digest: the overview comes from summaries written beside the
    // samples, so a damaged recording would otherwise look whole here.
    post([this, path, id](Worker &w) {
        QString e;
        const bool intact = w.ensure(path, &e) && store::RecordingReader(*w.connection).verify(id, &e);
        QMetaObject::invokeMethod(this, [this, intact, e, id] {
            --m_pending;
            if (id != m_recording.id || intact)
                return;
            m_info->setText(tr("Damaged — %1").arg(e));
            m_info->setToolTip(tr("The stored samples do not match their SHA-256 digests or are missing: "
                                  "no analysis or export of this recording is made from them."));
            m_info->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
            for (QPushButton *b : {m_export, m_allan})
                b->setEnabled(false);
        });
    });
    m_spanRect->setVisible(true);
    showWhole();
    return true;
}

bool ReviewView::writeReport(const QString &path)
{
    const store::Recording &rec = m_recording;
    report::AnalysisReport r;
    r.title = tr("Recording review");
    r.subject = tr("Recording %1, %2 to %3 s of %4 s").arg(rec.id).arg(m_t0, 0, 'f', 3).arg(m_t1, 0, 'f', 3)
                    .arg(rec.tLast && rec.tFirst ? *rec.tLast - *rec.tFirst : 0.0, 0, 'f', 3);
    r.plots.push_back(report::plotFromCustomPlot(m_acc, tr("Accelerometers")));
    r.plots.push_back(report::plotFromCustomPlot(m_gyro, tr("Gyroscopes")));
    r.tables.push_back(report::tableFromWidget(m_stats));
    r.notes << m_info->text() << m_span->text()
            << tr("Where a span holds more samples than the plot has room for, each point is the minimum and maximum of its "
                  "samples (the band).");
    r.provenance = report::provenanceTable();
    r.provenance.add({tr("Lab database"), m_database ? m_database->path() : QString()});
    r.provenance.add({tr("Recording"), tr("%1: %2 Hz nominal, %3 samples, %4 gaps, %5 missing samples, %6")
                                           .arg(rec.id)
                                           .arg(rec.sampleRate)
                                           .arg(rec.sampleCount)
                                           .arg(qulonglong(rec.counters.gaps))
                                           .arg(qulonglong(rec.counters.missingSamples))
                                           .arg(rec.channelList())});
    r.provenance.add({tr("Recorded"), tr("%1 to %2").arg(rec.startedAt, rec.endedAt)});
    r.provenance.add({tr("Source"), QString::fromUtf8(QJsonDocument(rec.source).toJson(QJsonDocument::Compact))});
    r.provenance.add({tr("Content hash (SHA-256)"), rec.contentHash});
    r.provenance.add({tr("Software"), QStringLiteral("imulab %1").arg(QLatin1String(kVersion))});
    QString error;
    const bool ok = report::writeAnalysisReport(r, report::Paper::A4, path, &error);
    Q_EMIT exported(ok, ok ? tr("Report written to %1").arg(path) : tr("No report: %1").arg(error));
    return ok;
}

void ReviewView::showWhole()
{
    if (m_recording.id > 0)
        setSpan(*m_recording.tFirst, *m_recording.tLast);
}

void ReviewView::zoom(double factor)
{
    const double mid = (m_t0 + m_t1) / 2, half = (m_t1 - m_t0) / 2 * factor;
    setSpan(mid - half, mid + half);
}

void ReviewView::pan(double fraction)
{
    const double d = (m_t1 - m_t0) * fraction;
    setSpan(m_t0 + d, m_t1 + d);
}

void ReviewView::setSpan(double t0, double t1)
{
    if (m_recording.id <= 0)
        return;
    const double lo = *m_recording.tFirst, hi = *m_recording.tLast;
    const double minSpan = std::min(hi - lo, 10.0 / std::max(m_recording.sampleRate, 1e-9)); // ten samples
    double span = std::clamp(t1 - t0, minSpan, hi - lo);
    t0 = std::clamp(t0, lo, hi - span);
    t1 = t0 + span;
    m_t0 = t0;
    m_t1 = t1;
    m_settingRange = true;
    for (QCustomPlot *p : {m_acc, m_gyro})
        p->xAxis->setRange(t0, t1);
    m_settingRange = false;
    updateSpanItems();
    scheduleLoad();
}

void ReviewView::setChannelVisible(int c, bool visible)
{
    m_visible[std::size_t(c)] = visible;
    if (m_channel[std::size_t(c)]->isChecked() != visible)
        m_channel[std::size_t(c)]->setChecked(visible);
    QCustomPlot *p = c < 3 ? m_acc : m_gyro;
    const int g = (c % 3) * 2;
    p->graph(g)->setVisible(visible);
    p->graph(g + 1)->setVisible(visible);
    m_overview->graph(2 * c)->setVisible(visible);
    m_overview->graph(2 * c + 1)->setVisible(visible);
    for (QCustomPlot *q : {m_overview, m_acc, m_gyro}) {
        q->rescaleAxes(true);
        q->xAxis->setRange(q == m_overview ? q->xAxis->range() : QCPRange(m_t0, m_t1));
        replotIfShown(q);
    }
}

void ReviewView::updateSpanItems()
{
    m_spanRect->topLeft->setCoords(m_t0, 0);
    m_spanRect->bottomRight->setCoords(m_t1, 1);
    const double rate = m_recording.sampleRate;
    const double t = m_t1 - m_t0;
    m_span->setText(tr("%1 s … %2 s (%3 s, ≈ %4 samples)")
                        .arg(QLocale().toString(m_t0, 'f', 2), QLocale().toString(m_t1, 'f', 2), QLocale().toString(t, 'g', 4),
                             QLocale().toString(qint64(std::llround(t * rate)) + 1)));
    replotIfShown(m_overview);
}

void ReviewView::scheduleLoad()
{
    ++m_pending; // counts the debounce as work in progress, so isLoading() is true at once
    if (m_debounce->isActive())
        --m_pending;
    m_debounce->start();
}

void ReviewView::load()
{
    --m_pending;
    if (!m_database || !m_database->isOpen() || m_recording.id <= 0)
        return;
    const int gen = ++m_generation;
    m_worker->latest = gen;
    const QString path = m_database->path();
    const qint64 id = m_recording.id;
    const double t0 = m_t0, t1 = m_t1;
    const int columns = std::clamp(m_acc->axisRect()->width(), 100, 2000);
    // The samples themselves when they fit two to a pixel, else min/max per pixel.
    const bool samples = (t1 - t0) * m_recording.sampleRate <= 2.0 * columns;
    post([this, path, id, t0, t1, columns, samples, gen](Worker &w) {
        if (w.latest != gen) { // a newer span is queued: skip this one
            QMetaObject::invokeMethod(this, [this] { --m_pending; });
            return;
        }
        QString e;
        std::optional<SampleBlock> block;
        std::optional<store::Overview> o;
        if (w.ensure(path, &e)) {
            store::RecordingReader reader(*w.connection);
            if (samples)
                block = reader.read(id, t0, t1, &e);
            else
                o = reader.overview(id, t0, t1, columns, &e);
        }
        // The picture first (the pyramid answers at once even for 12 h) ...
        QMetaObject::invokeMethod(this, [this, block, o, e, gen] {
            if (gen != m_generation)
                return;
            if (!e.isEmpty()) {
                Q_EMIT problem(e);
                return;
            }
            drawDetail(o ? &*o : nullptr, block ? &*block : nullptr);
            Q_EMIT detailDrawn();
        });
        // ... then the statistics, which read every sample of the span.
        std::optional<std::array<SpanStats, 6>> stats;
        QString se;
        if (e.isEmpty() && w.latest == gen)
            stats = spanStatistics(*w.connection, id, t0, t1, &se);
        QMetaObject::invokeMethod(this, [this, stats, e = se, gen] {
            --m_pending;
            if (gen != m_generation)
                return;
            if (!e.isEmpty()) {
                Q_EMIT problem(e);
                return;
            }
            if (stats)
                fillStats(*stats);
            if (m_pending == 0)
                Q_EMIT spanLoaded();
        });
    });
}

void ReviewView::drawOverview(const store::Overview &o)
{
    const double w = (o.t1 - o.t0) / std::max(1, o.buckets);
    for (int c = 0; c < 6 && c < o.channels; ++c) {
        QVector<double> t, lo, hi;
        for (int b = 0; b < o.buckets; ++b) {
            if (o.count[std::size_t(b)] == 0)
                continue;
            t << o.t0 + (b + 0.5) * w;
            lo << o.minAt(c, b) * displayScale(c);
            hi << o.maxAt(c, b) * displayScale(c);
        }
        m_overview->graph(2 * c)->setData(t, hi, true);
        m_overview->graph(2 * c + 1)->setData(t, lo, true);
    }
    m_overview->rescaleAxes(true);
    for (QCPAxis *a : {m_overview->yAxis, m_overview->yAxis2}) // a margin: the extremes stay off the frame
        a->scaleRange(1.15, a->range().center());
    m_overview->xAxis->setRange(o.t0, o.t1);
    replotIfShown(m_overview);
}

void ReviewView::drawDetail(const store::Overview *o, const SampleBlock *samples)
{
    m_showsSamples = samples != nullptr;
    m_detailPoints = 0;
    for (int c = 0; c < 6; ++c) {
        QCustomPlot *p = c < 3 ? m_acc : m_gyro;
        QCPGraph *hi = p->graph((c % 3) * 2), *lo = p->graph((c % 3) * 2 + 1);
        QVector<double> t, vmin, vmax;
        if (samples && channelOf(*samples, c).size() != samples->size()) {
            hi->data()->clear(); // a channel the recording does not have
            lo->data()->clear();
        } else if (samples) {
            const auto &v = channelOf(*samples, c);
            t.reserve(int(samples->size()));
            for (std::size_t i = 0; i < samples->size(); ++i) {
                t << samples->t[i];
                vmax << v[i] * displayScale(c);
            }
            hi->setChannelFillGraph(nullptr);
            hi->setBrush(Qt::NoBrush);
            hi->setScatterStyle(samples->size() < 200 ? QCPScatterStyle(QCPScatterStyle::ssDisc, 4) : QCPScatterStyle());
            hi->setData(t, vmax, true);
            lo->data()->clear();
        } else if (o) {
            const double w = (o->t1 - o->t0) / std::max(1, o->buckets);
            for (int b = 0; b < o->buckets; ++b) {
                if (o->count[std::size_t(b)] == 0)
                    continue;
                t << o->t0 + (b + 0.5) * w;
                vmin << o->minAt(c, b) * displayScale(c);
                vmax << o->maxAt(c, b) * displayScale(c);
            }
            QColor fill = kColors[c];
            fill.setAlpha(70);
            hi->setBrush(fill);
            hi->setChannelFillGraph(lo);
            hi->setScatterStyle(QCPScatterStyle());
            hi->setData(t, vmax, true);
            lo->setData(t, vmin, true);
        }
        m_detailPoints = std::max(m_detailPoints, int(t.size()));
    }
    for (QCustomPlot *p : {m_acc, m_gyro}) {
        p->yAxis->rescale(true);
        p->yAxis->scaleRange(1.1, p->yAxis->range().center());
        m_settingRange = true;
        p->xAxis->setRange(m_t0, m_t1);
        m_settingRange = false;
        replotIfShown(p);
    }
}

void ReviewView::fillStats(const std::array<SpanStats, 6> &stats)
{
    const QLocale l;
    for (int c = 0; c < 6; ++c) {
        const auto &s = stats[std::size_t(c)];
        if (s.count == 0) { // not recorded (an accelerometer-only unit's rates, say)
            for (int col = 0; col < 5; ++col) {
                auto *item = new QTableWidgetItem(col == 0 ? tr("not recorded") : QStringLiteral("—"));
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
                m_stats->setItem(c, col, item);
            }
            continue;
        }
        const double k = displayScale(c);
        const QString u = displayUnit(c);
        // Mean, min and max to the same decimals, the last one about a tenth of the mean's standard
        // error σ/√n: the digits shown are the ones the span resolves, aligned in the column.
        const double standardError = s.count > 1 ? s.stddev * k / std::sqrt(double(s.count)) : 0;
        const int decimals = standardError > 0 ? std::clamp(int(std::ceil(-std::log10(standardError))) + 1, 0, 9) : 6;
        const auto fixed = [&](double v) { return l.toString(v * k, 'f', decimals) + QLatin1Char(' ') + u; };
        const QStringList cells{fixed(s.mean), l.toString(s.stddev * k, 'g', 4) + QLatin1Char(' ') + u, fixed(s.min),
                                fixed(s.max), l.toString(s.count)};
        for (int col = 0; col < cells.size(); ++col) {
            auto *item = new QTableWidgetItem(cells[col]);
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            m_stats->setItem(c, col, item);
        }
    }
}

void ReviewView::browseExport()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the span to CSV"),
                                                      tr("recording-%1-%2s-%3s.csv").arg(m_recording.id).arg(m_t0, 0, 'f', 0).arg(m_t1, 0, 'f', 0),
                                                      tr("CSV files (*.csv)"));
    if (!path.isEmpty())
        exportSpan(path);
}

void ReviewView::exportSpan(const QString &path)
{
    if (!m_database || !m_database->isOpen() || m_recording.id <= 0)
        return;
    const QString db = m_database->path();
    const qint64 id = m_recording.id;
    const double t0 = m_t0, t1 = m_t1;
    const ChannelMask channels = m_recording.valueChannels();
    m_export->setEnabled(false);
    m_report->setEnabled(false);
    post([this, db, id, t0, t1, channels, path](Worker &w) {
        QString e;
        qint64 rows = 0;
        bool ok = w.ensure(db, &e);
        std::FILE *f = ok ? std::fopen(QFile::encodeName(path).constData(), "wb") : nullptr;
        if (ok && !f) {
            ok = false;
            e = tr("cannot write %1").arg(path);
        }
        if (ok) {
            io::CsvSampleWriter writer(f, channels); // the recording's own channels, no empty columns
            store::RecordingReader reader(*w.connection);
            for (double a = t0; ok && a <= t1; a += 600) {
                const double b = std::min(t1, a + 600);
                auto block = reader.read(id, a, b, &e);
                if (!block) {
                    ok = false;
                    break;
                }
                SampleBlock part;
                part.reserve(block->size(), channels & kTemperatureChannel);
                for (std::size_t i = 0; i < block->size(); ++i) {
                    if (block->t[i] >= b && b < t1)
                        continue;
                    part.t.push_back(block->t[i]);
                    for (int c = 0; c < kValueChannels; ++c)
                        if (channels & valueChannelBit(c))
                            part.values(c).push_back(block->values(c)[i]);
                    part.counter.push_back(block->counter[i]);
                }
                rows += qint64(part.size());
                ok = writer.write(part);
                if (b >= t1)
                    break;
            }
            ok = writer.flush() && ok;
            if (!writer.ok())
                e = writer.errorString();
            std::fclose(f);
        }
        QMetaObject::invokeMethod(this, [this, ok, e, rows, path] {
            --m_pending;
            m_export->setEnabled(true);
            m_report->setEnabled(true);
            Q_EMIT exported(ok, ok ? tr("%1 samples written to %2").arg(rows).arg(path) : e);
            if (!ok)
                Q_EMIT problem(tr("The export failed: %1").arg(e));
        });
    });
}

void ReviewView::requestAllan()
{
    if (!m_database || m_recording.id <= 0)
        return;
    const bool whole = m_t0 <= *m_recording.tFirst && m_t1 >= *m_recording.tLast;
    QString label = whole ? tr("#%1").arg(m_recording.id)
                          : tr("#%1 %2–%3 s").arg(m_recording.id).arg(m_t0, 0, 'f', 0).arg(m_t1, 0, 'f', 0);
    if (!m_recording.notes.isEmpty())
        label += QLatin1Char(' ') + m_recording.notes;
    Q_EMIT allanRequested(m_database->path(), m_recording.id, m_t0, m_t1, label);
}

} // namespace imulab::ui
