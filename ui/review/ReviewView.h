#pragma once

#include "model/SampleBlock.h"
#include "store/Entities.h"
#include "store/RecordingReader.h"

#include <QLoggingCategory>
#include <QWidget>

#include <array>
#include <memory>

Q_DECLARE_LOGGING_CATEGORY(lcReview)

class QCheckBox;
class QComboBox;
class QCPItemRect;
class QCustomPlot;
class QLabel;
class QPushButton;
class QTableWidget;
class QThread;
class QTimer;

namespace imulab::store {
class Connection;
}

namespace imulab::ui {

class LabDatabase;

/// Mean, standard deviation and extremes of one channel over a span, SI units.
struct SpanStats
{
    double mean = 0, stddev = 0, min = 0, max = 0;
    qint64 count = 0;
};

/// Statistics of acc x,y,z and gyro x,y,z over [t0, t1] of a recording, read in pieces of ten minutes
/// so a 12-hour span never sits in memory whole.
std::optional<std::array<SpanStats, 6>> spanStatistics(const store::Connection &db, qint64 recordingId, double t0, double t1,
                                                       QString *error);

/// The Review tab: a stored recording's whole duration as an overview (the store's min/max pyramid,
/// one bucket per pixel, so 12 h open at once), a detail view that zooms and pans (wheel, drag, +/−,
/// arrows, Home) down to single samples (range reads), channel selection, statistics of the span in
/// view, its export to CSV, and "Allan deviation of this span" handed to the Allan tab. Every read
/// happens on a worker thread with a connection of its own; the GUI only draws what comes back.
class ReviewView : public QWidget
{
    Q_OBJECT
public:
    explicit ReviewView(LabDatabase *database, QWidget *parent = nullptr);
    ~ReviewView() override;

    /// Opens recording `id` of the open database, showing all of it.
    bool openRecording(qint64 id);
    [[nodiscard]] qint64 recordingId() const { return m_recording.id; }
    [[nodiscard]] const store::Recording &recording() const { return m_recording; }
    /// The span in view, s (source time).
    void setSpan(double t0, double t1);
    [[nodiscard]] double spanStart() const { return m_t0; }
    [[nodiscard]] double spanEnd() const { return m_t1; }
    void showWhole();
    void zoom(double factor);
    void pan(double fractionOfSpan);
    /// 0..5: acc x,y,z, gyro x,y,z.
    void setChannelVisible(int channel, bool visible);
    /// True when the detail view shows the samples themselves (not min/max buckets).
    [[nodiscard]] bool showsSamples() const { return m_showsSamples; }
    /// Points drawn per channel in the detail view (samples or buckets).
    [[nodiscard]] int detailPoints() const { return m_detailPoints; }
    [[nodiscard]] bool isLoading() const { return m_pending > 0; }
    [[nodiscard]] QTableWidget *statsTable() const { return m_stats; }
    [[nodiscard]] QCustomPlot *overviewPlot() const { return m_overview; }
    [[nodiscard]] QCustomPlot *accelPlot() const { return m_acc; }
    [[nodiscard]] QCustomPlot *ratePlot() const { return m_gyro; }
    /// Exports the span in view (simulate CSV format, SI units) in the background; exported() follows.
    void exportSpan(const QString &path);
    /// The span in view (its plots and statistics) and the recording's provenance as a PDF; false with why.
    bool writeReport(const QString &path);

public Q_SLOTS:
    void reloadList();
    void requestAllan();

Q_SIGNALS:
    /// The detail view shows the span in view (the statistics follow).
    void detailDrawn();
    /// The detail view and the statistics are up to date for the span in view.
    void spanLoaded();
    void exported(bool ok, const QString &message);
    /// "Allan deviation of this span": the Allan tab takes it from here.
    void allanRequested(const QString &databasePath, qint64 recordingId, double t0, double t1, const QString &label);
    void problem(const QString &message);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void labelAxes();
    /// Shows the recording the selector names, once the view is on screen (a hidden plot cannot draw).
    void showSelected();
    bool open(qint64 id, bool reportProblems);
    struct Worker;
    void post(std::function<void(Worker &)> job);
    void scheduleLoad();
    void load();
    void drawOverview(const store::Overview &o);
    void drawDetail(const store::Overview *o, const SampleBlock *samples);
    void fillStats(const std::array<SpanStats, 6> &stats);
    void updateSpanItems();
    void browseExport();
    void restyle();

    LabDatabase *m_database;
    store::Recording m_recording;
    double m_t0 = 0, m_t1 = 0;
    bool m_showsSamples = false;
    int m_detailPoints = 0;
    int m_generation = 0;
    int m_pending = 0;
    bool m_settingRange = false;
    std::array<bool, 6> m_visible{{true, true, true, true, true, true}};

    QThread *m_thread;
    QObject *m_context;
    std::shared_ptr<Worker> m_worker;
    QTimer *m_debounce;

    QComboBox *m_list;
    QLabel *m_info, *m_span;
    QPushButton *m_report = nullptr;
    std::array<QCheckBox *, 6> m_channel{};
    QCustomPlot *m_overview, *m_acc, *m_gyro;
    QCPItemRect *m_spanRect = nullptr;
    QTableWidget *m_stats;
    QPushButton *m_whole, *m_export, *m_allan;
};

} // namespace imulab::ui
