#include "allan/AllanView.h"

#include "procedure/AllanJob.h"
#include "allan/AllanPlot.h"
#include "procedure/AllanResults.h"
#include "report/AnalysisReport.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/Database.h"
#include "text/TextTable.h"
#include "imulab/version.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace imulab::ui {

QString displayUnit(const QString &ascii)
{
    QString u = ascii;
    u.replace(QLatin1String("sqrt(Hz)"), QStringLiteral("√Hz"));
    u.replace(QLatin1String("sqrt(h)"), QStringLiteral("√h"));
    u.replace(QLatin1String("sqrt(s)"), QStringLiteral("√s"));
    u.replace(QLatin1String("^2"), QStringLiteral("²"));
    u.replace(QLatin1String("^3"), QStringLiteral("³"));
    u.replace(QLatin1String("deg"), QStringLiteral("°"));
    if (u == QLatin1String("ug"))
        u = QStringLiteral("µg");
    return u;
}

QString formatWithUnit(double value, double sigma, const QString &asciiUnit)
{
    const QString unit = displayUnit(asciiUnit);
    if (!std::isfinite(value))
        return QStringLiteral("—");
    if (std::isfinite(sigma) && sigma > 0)
        return QStringLiteral("%1 ± %2 %3").arg(value, 0, 'g', 4).arg(sigma, 0, 'g', 2).arg(unit);
    return QStringLiteral("%1 %2").arg(value, 0, 'g', 4).arg(unit);
}

AllanView::AllanView(QWidget *parent)
    : QWidget(parent),
      m_job(new procedure::AllanJob(this)),
      m_plot(new AllanPlot(this)),
      m_table(new QTableWidget(this)),
      m_file(new QLabel(tr("No recording open"), this)),
      m_status(new QLabel(this)),
      m_label(new QLineEdit(this)),
      m_channelBox(new QHBoxLayout),
      m_compute(new QPushButton(tr("&Compute"), this)),
      m_cancel(new QPushButton(tr("Cancel"), this)),
      m_clear(new QPushButton(tr("Clear"), this)),
      m_export(new QPushButton(tr("Export plot…"), this)),
      m_report(new QPushButton(tr("Report (PDF)…"), this)),
      m_progress(new QProgressBar(this))
{
    setObjectName(QStringLiteral("AllanView"));
    auto *open = new QPushButton(tr("&Open recording…"), this);
    open->setToolTip(tr("A recording as CSV: t,acc_x,…,gyro_z in s, m/s² and rad/s (imulab-cli simulate writes them)"));
    m_label->setPlaceholderText(tr("label, e.g. before vibration"));
    m_label->setToolTip(tr("Added to the curve names so results can be told apart when overlaid"));
    m_compute->setToolTip(tr("Overlapping Allan deviation at 20 τ per decade, with 68.3 % confidence "
                             "intervals, the IEEE 952 noise fit and the bias-instability region (c = √2)"));
    m_compute->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
    m_progress->setRange(0, 100);
    m_progress->setMaximumWidth(220);

    auto *top = new QHBoxLayout;
    top->addWidget(open);
    top->addWidget(m_file, 1);
    top->addWidget(m_label);
    top->addWidget(m_compute);
    top->addWidget(m_progress);
    top->addWidget(m_cancel);
    top->addWidget(m_clear);
    top->addWidget(m_export);
    m_report->setObjectName(QStringLiteral("allanReport"));
    m_report->setToolTip(tr("The curves and their table as a PDF report with their parameters and provenance"));
    m_report->setEnabled(false);
    top->addWidget(m_report);
    m_stored = new QPushButton(tr("Stored results…"), this);
    m_stored->setToolTip(tr("Allan results saved for this unit: reopened as they were computed, not recomputed"));
    top->addWidget(m_stored);
    auto *channels = new QHBoxLayout;
    channels->addWidget(new QLabel(tr("Channels:"), this));
    channels->addLayout(m_channelBox);
    channels->addStretch(1);
    channels->addWidget(m_status);

    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setToolTip(tr("Choose a curve to shade its bias-instability region and draw the slope guides through its minimum"));
    connect(m_table, &QTableWidget::currentCellChanged, this, [this](int row) {
        if (row >= 0)
            m_plot->setHighlighted(row);
    });
    auto *split = new QSplitter(Qt::Vertical, this);
    split->setObjectName(QStringLiteral("allanSplit")); // its sizes are restored on restart
    split->addWidget(m_plot);
    split->addWidget(m_table);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 1);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(channels);
    layout->addWidget(split, 1);

    connect(open, &QPushButton::clicked, this, &AllanView::browse);
    connect(m_compute, &QPushButton::clicked, this, &AllanView::compute);
    connect(m_cancel, &QPushButton::clicked, this, &AllanView::cancel);
    connect(m_clear, &QPushButton::clicked, this, &AllanView::clearCurves);
    connect(m_export, &QPushButton::clicked, this, &AllanView::exportPlot);
    connect(m_report, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the Allan deviation report"), QStringLiteral("allan-report.pdf"),
                                                          tr("PDF (*.pdf)"));
        if (!path.isEmpty())
            writeReport(path);
    });
    connect(m_stored, &QPushButton::clicked, this, &AllanView::showStoredResultsMenu);
    connect(m_job, &procedure::AllanJob::progress, this, [this](int percent, const QString &channel) {
        m_progress->setValue(percent);
        m_status->setText(tr("Computing %1…").arg(channel));
    });
    connect(m_job, &procedure::AllanJob::finished, this, [this](const procedure::AllanCurves &result) {
        setBusy(false);
        const auto &curves = result.curves;
        showCurves(curves);
        QString status = tr("%n curve(s) computed", nullptr, int(curves.size()));
        if (!m_computing.databasePath.isEmpty() && !m_storesResults) {
            status += tr(", not saved: the lab database is read-only");
        } else if (!m_computing.databasePath.isEmpty()) {
            // Results from the lab's data are kept with what produced them.
            QString error;
            if (const auto id = procedure::saveAllanResult(m_computing.databasePath, m_computing.recordingId, m_computing.t0,
                                                m_computing.t1, result, &error)) {
                m_lastSaved = *id;
                status += tr(", saved as result %1").arg(*id);
                m_shownSources << tr("result %1, computed now from recording %2 of %3").arg(*id).arg(m_computing.recordingId).arg(m_computing.databasePath);
            } else {
                status += tr(", NOT saved: %1").arg(error);
                m_shownSources << tr("computed now from recording %1 of %2, not stored").arg(m_computing.recordingId).arg(m_computing.databasePath);
            }
        } else {
            m_shownSources << tr("computed now from the file %1").arg(m_path);
        }
        if (!result.warning.isEmpty()) // the same note imulab-cli allan prints
            status += QStringLiteral(". ") + tr("Warning: %1").arg(result.warning);
        m_status->setText(status);
        Q_EMIT computed();
    });
    connect(m_job, &procedure::AllanJob::failed, this, [this](const QString &reason) {
        setBusy(false);
        m_status->setText(reason);
        Q_EMIT computeFailed(reason);
    });
    connect(m_job, &procedure::AllanJob::cancelled, this, [this] {
        setBusy(false);
        m_status->setText(tr("Cancelled"));
    });
    setBusy(false);
    fillTable();
}

QString AllanView::statusText() const { return m_status->text(); }

void AllanView::browse()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open recording"), QString(),
                                                      tr("Recordings (*.csv *.txt);;All files (*)"));
    if (!path.isEmpty())
        openRecording(path);
}

bool AllanView::openRecording(const QString &path)
{
    text::TextTableOptions probe;
    probe.maxRows = 2;
    QString error;
    const auto head = text::readTextTable(path, probe, &error);
    if (!head) {
        m_status->setText(error);
        return false;
    }
    qDeleteAll(m_channels);
    m_channels.clear();
    for (const auto &c : head->columns) {
        if (!c.numeric || c.name == QLatin1String("t") || c.name == QLatin1String("time") || c.name == QLatin1String("temp"))
            continue;
        auto *box = new QCheckBox(c.name, this);
        box->setChecked(c.name.startsWith(QLatin1String("acc")));
        m_channelBox->addWidget(box);
        m_channels << box;
    }
    m_path = path;
    if (!m_databasePath.isEmpty())
        m_label->clear(); // the stored recording's label does not belong to the file
    m_databasePath.clear();
    m_recordingId = 0;
    m_file->setText(QFileInfo(path).fileName());
    m_file->setToolTip(path);
    m_status->setText(tr("%n channel(s)", nullptr, int(m_channels.size())));
    setBusy(false);
    return true;
}

void AllanView::openStoredRecording(const QString &databasePath, qint64 recordingId, double t0, double t1, const QString &label)
{
    qDeleteAll(m_channels);
    m_channels.clear();
    for (const char *name : {"acc_x", "acc_y", "acc_z", "gyro_x", "gyro_y", "gyro_z"}) {
        auto *box = new QCheckBox(QLatin1String(name), this);
        box->setChecked(QLatin1String(name).startsWith(QLatin1String("acc")));
        m_channelBox->addWidget(box);
        m_channels << box;
    }
    m_path.clear();
    m_databasePath = databasePath;
    m_recordingId = recordingId;
    m_t0 = t0;
    m_t1 = t1;
    m_label->setText(label);
    m_file->setText(tr("Recording %1, %2 … %3 s").arg(recordingId).arg(t0, 0, 'f', 1).arg(t1, 0, 'f', 1));
    m_file->setToolTip(tr("Stored recording %1 in %2, span from %3 s to %4 s").arg(recordingId).arg(databasePath).arg(t0).arg(t1));
    m_status->setText(tr("%n channel(s)", nullptr, int(m_channels.size())));
    setBusy(false);
}

void AllanView::setSelectedChannels(const QStringList &channels)
{
    for (auto *box : m_channels)
        box->setChecked(channels.contains(box->text()));
}

QStringList AllanView::selectedChannels() const
{
    QStringList out;
    for (auto *box : m_channels)
        if (box->isChecked())
            out << box->text();
    return out;
}

void AllanView::compute()
{
    const QStringList channels = selectedChannels();
    if ((m_path.isEmpty() && m_databasePath.isEmpty()) || channels.isEmpty()) {
        m_status->setText(tr("Open a recording and choose at least one channel"));
        return;
    }
    procedure::AllanJob::Request r;
    r.path = m_path;
    r.databasePath = m_databasePath;
    r.recordingId = m_recordingId;
    r.t0 = m_t0;
    r.t1 = m_t1;
    r.columns = channels;
    const QString fallback = m_databasePath.isEmpty() ? QFileInfo(m_path).completeBaseName() : tr("recording %1").arg(m_recordingId);
    r.label = m_label->text().trimmed().isEmpty() ? fallback : m_label->text().trimmed();
    m_computing = {m_databasePath, m_recordingId, m_t0, m_t1};
    if (!m_job->start(r)) {
        m_status->setText(tr("A computation is still running: wait or cancel it"));
        return;
    }
    setBusy(true);
}

void AllanView::cancel() { m_job->cancel(); }

void AllanView::clearCurves()
{
    m_plot->setCurves({});
    m_shownSources.clear();
    fillTable();
    m_status->setText(tr("Cleared"));
}

void AllanView::showCurves(const QVector<allan::AllanCurve> &curves)
{
    QVector<allan::AllanCurve> all = m_plot->curves();
    // One physical quantity per plot: a different one starts a new overlay instead of mixing units.
    if (!all.isEmpty() && !curves.isEmpty() && all.front().quantity != curves.front().quantity)
        all.clear();
    all += curves;
    m_plot->setCurves(all);
    fillTable();
}

void AllanView::fillTable()
{
    const QStringList headers{tr("Curve"), tr("White noise (N)"), tr("Bias instability (B)"), tr("τ at σ_min"),
                              tr("Random walk (K)"), tr("Quantization (Q)"), tr("Ramp (R)"),
                              tr("Bias-instability region (c = √2)")};
    m_table->setColumnCount(int(headers.size()));
    m_table->setHorizontalHeaderLabels(headers);
    const auto &curves = m_plot->curves();
    m_table->setRowCount(int(curves.size()));
    for (int row = 0; row < curves.size(); ++row) {
        const allan::AllanCurve &c = curves[row];
        QStringList cells{c.label};
        QStringList tips{c.label};
        if (c.fit) {
            const auto sheet = allan::datasheetValues(*c.fit, c.quantity);
            auto find = [&](const QStringList &keys) { // first key in order of preference
                for (const auto &key : keys)
                    for (const auto &d : sheet)
                        if (d.key == key)
                            return d;
                return allan::DatasheetValue{};
            };
            const auto n = find({QStringLiteral("VRW"), QStringLiteral("ARW"), QStringLiteral("N")});
            const auto b = find({QStringLiteral("bias_instability_ug"), QStringLiteral("bias_instability"), QStringLiteral("B")});
            const auto k = find({QStringLiteral("acceleration_random_walk"), QStringLiteral("RRW"), QStringLiteral("K")});
            const auto q = find({QStringLiteral("velocity_quantization"), QStringLiteral("angle_quantization"), QStringLiteral("Q")});
            const auto r = find({QStringLiteral("acceleration_ramp"), QStringLiteral("rate_ramp"), QStringLiteral("R")});
            auto cell = [&](const allan::DatasheetValue &d) {
                if (d.upperLimit) {
                    cells << tr("< %1 %2 (not resolved)").arg(d.sigma, 0, 'g', 2).arg(displayUnit(d.unit));
                    tips << tr("%1: the curve does not support this term (it did not lower χ² enough to be kept); the value "
                               "is its 95 % upper bound").arg(d.name);
                } else {
                    cells << formatWithUnit(d.value, d.sigma, d.unit);
                    tips << d.name;
                }
            };
            cell(n);
            cell(b);
            cells << formatWithUnit(c.fit->tauMin, 0, QStringLiteral("s"));
            tips << tr("averaging time of the curve's minimum, where bias instability is read");
            cell(k);
            cell(q);
            cell(r);
        } else {
            for (int i = 0; i < 6; ++i)
                cells << tr("—"), tips << tr("too few points for the noise fit");
        }
        if (c.region) {
            cells << tr("%1 s (%2 – %3 s)%4")
                         .arg(c.region->width, 0, 'f', 0)
                         .arg(c.region->tauLo, 0, 'g', 3)
                         .arg(c.region->tauHi, 0, 'g', 3)
                         .arg(c.region->openLo || c.region->openHi ? tr(", open: the curve ends inside it") : QString());
            tips << tr("τ interval where σ(τ) < √2·σ_min (De Pasquale & Somà §6)");
        } else {
            cells << tr("—");
            tips << QString();
        }
        for (int col = 0; col < cells.size(); ++col) {
            auto *item = new QTableWidgetItem(cells[col]);
            item->setToolTip(tips.value(col));
            m_table->setItem(row, col, item);
        }
    }
    m_table->resizeColumnsToContents();
    m_export->setEnabled(!curves.isEmpty());
    m_report->setEnabled(!curves.isEmpty());
    m_clear->setEnabled(!curves.isEmpty());
}

void AllanView::setBusy(bool busy)
{
    m_compute->setEnabled(!busy && !(m_path.isEmpty() && m_databasePath.isEmpty()));
    m_cancel->setEnabled(busy);
    m_progress->setVisible(busy);
    if (busy)
        m_progress->setValue(0);
}

void AllanView::exportPlot()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export plot"), QStringLiteral("allan.pdf"),
                                                      tr("PDF (vector) (*.pdf);;PNG (*.png)"));
    if (path.isEmpty())
        return;
    QString error;
    m_status->setText(m_plot->exportTo(path, &error) ? tr("Plot written to %1").arg(path) : error);
}

bool AllanView::writeReport(const QString &path)
{
    report::AnalysisReport r;
    r.title = tr("Allan deviation");
    std::vector<std::pair<allan::AllanCurve, QColor>> curves;
    for (int i = 0; i < m_plot->curves().size(); ++i)
        curves.push_back({m_plot->curves()[i], curveColor(i)});
    r.plots.push_back(report::allanPlot(QString(), curves));
    r.plots.back().heightPt = 330;
    r.tables.push_back(report::tableFromWidget(m_table));
    r.notes << tr("Overlapping Allan deviation with 68.3 % confidence bands; the shaded span of each curve is its region below "
                  "√2·σ_min (De Pasquale & Somà §6); the coefficients are the IEEE 952 five-term fit with their 1σ.");
    r.provenance = report::provenanceTable();
    // Where each set of curves came from, in the order they were drawn (they may overlay several).
    for (const auto &source : m_shownSources)
        r.provenance.add({tr("Curves from"), source});
    if (!m_databasePath.isEmpty() && m_recordingId > 0) {
        r.subject = tr("Recording %1 of %2").arg(m_recordingId).arg(m_databasePath);
        QString why;
        const auto c = store::openForReading(m_databasePath, &why);
        const auto rec = c ? store::RecordingRepository(*c, store::defaultActor()).byId(m_recordingId, &why) : std::nullopt;
        if (!rec) {
            m_status->setText(tr("No report: recording %1 cannot be read: %2").arg(m_recordingId).arg(why));
            return false;
        }
        r.provenance.add({tr("Recording"), tr("%1, %2 Hz, %3 samples, %4 to %5").arg(rec->id).arg(rec->sampleRate).arg(rec->sampleCount).arg(rec->startedAt, rec->endedAt)});
        r.provenance.add({tr("Content hash (SHA-256)"), rec->contentHash});
        if (m_t1 > m_t0 && m_t1 < 1e9)
            r.provenance.add({tr("Span opened"), tr("%1 s to %2 s of the recording's clock").arg(m_t0, 0, 'f', 3).arg(m_t1, 0, 'f', 3)});
    } else {
        r.subject = m_path.isEmpty() ? tr("Curves shown") : tr("File %1").arg(m_path);
    }
    r.provenance.add({tr("Curves"), [&] {
                          QStringList labels;
                          for (const auto &c : m_plot->curves())
                              labels << c.label;
                          return labels.join(QStringLiteral(", "));
                      }()});
    r.provenance.add({tr("Computation"), m_compute->toolTip()});
    r.provenance.add({tr("Software"), QStringLiteral("imulab %1").arg(QLatin1String(kVersion))});
    QString error;
    const bool ok = report::writeAnalysisReport(r, report::Paper::A4, path, &error);
    m_status->setText(ok ? tr("Report written to %1").arg(path) : tr("No report: %1").arg(error));
    return ok;
}

bool AllanView::openStoredResult(qint64 resultId)
{
    if (m_databasePath.isEmpty()) {
        m_status->setText(tr("Open a stored recording first: results belong to the lab database"));
        return false;
    }
    QString error;
    const auto curves = procedure::loadAllanResult(m_databasePath, resultId, &error);
    if (!curves) {
        m_status->setText(error);
        return false;
    }
    showCurves(*curves);
    m_shownSources << tr("result %1 of %2, as stored").arg(resultId).arg(m_databasePath);
    m_status->setText(tr("Result %1 reopened as it was computed (%n curve(s))", nullptr, int(curves->size())).arg(resultId));
    return true;
}

void AllanView::showStoredResultsMenu()
{
    QMenu menu(this);
    QString error;
    const auto results = m_databasePath.isEmpty() ? std::vector<procedure::StoredAllanResult>{}
                                                  : procedure::allanResultsForRecording(m_databasePath, m_recordingId, &error);
    for (const auto &r : results)
        menu.addAction(tr("Result %1 · %2 · %3").arg(r.id).arg(r.createdAt, r.summary), this,
                       [this, id = r.id] { openStoredResult(id); });
    if (results.empty())
        menu.addAction(m_databasePath.isEmpty() ? tr("Open a stored recording first") : error.isEmpty() ? tr("No Allan results for this unit yet") : error)
            ->setEnabled(false);
    menu.exec(m_stored->mapToGlobal(QPoint(0, m_stored->height())));
}

} // namespace imulab::ui
