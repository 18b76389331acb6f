#pragma once

#include "analysis/allan/AllanCurve.h"

#include <QWidget>

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QCheckBox;
class QHBoxLayout;

namespace imulab::procedure {
class AllanJob;
} // namespace imulab::procedure

namespace imulab::ui {

class AllanPlot;

/// The Allan deviation screen: pick a recording and its channels, compute in the background (progress,
/// cancel), overlay results (before/after vibration, axis against axis), read the IEEE 952
/// coefficients with their units, export the plot.
class AllanView : public QWidget
{
    Q_OBJECT
public:
    explicit AllanView(QWidget *parent = nullptr);

    /// Loads the channel list of a recording file (the simulate CSV format). Returns false with a message
    /// in the status line when the file cannot be used.
    bool openRecording(const QString &path);
    /// Takes a stored recording (or the span [t0, t1] s of it) instead of a file: its six channels are
    /// offered, the samples are read by the background job. `label` names the curves.
    void openStoredRecording(const QString &databasePath, qint64 recordingId, double t0, double t1, const QString &label);
    void setSelectedChannels(const QStringList &channels);
    [[nodiscard]] QStringList selectedChannels() const;
    void compute();
    void cancel();
    void clearCurves();
    /// Shows a stored Allan result of the open recording's unit as it was saved (not recomputed).
    bool openStoredResult(qint64 resultId);
    /// The id the last computation from a stored recording was saved under (0: none).
    [[nodiscard]] qint64 lastSavedResult() const { return m_lastSaved; }
    /// Off while the lab database is read-only: curves of stored recordings are shown, not saved.
    void setStoresResults(bool stores) { m_storesResults = stores; }

    [[nodiscard]] AllanPlot *plot() const { return m_plot; }
    [[nodiscard]] QTableWidget *coefficientTable() const { return m_table; }
    [[nodiscard]] QString statusText() const;
    /// The curves and their table as a one- or two-page PDF, with where they came from; false with
    /// why (in the status line too). The button asks for the path first.
    bool writeReport(const QString &path);

Q_SIGNALS:
    void computed();
    void computeFailed(const QString &reason);

private:
    void browse();
    void exportPlot();
    void showCurves(const QVector<allan::AllanCurve> &curves);
    void fillTable();
    void setBusy(bool busy);

    procedure::AllanJob *m_job;
    AllanPlot *m_plot;
    QTableWidget *m_table;
    QLabel *m_file;
    QLabel *m_status;
    QLineEdit *m_label;
    QHBoxLayout *m_channelBox;
    QList<QCheckBox *> m_channels;
    QPushButton *m_compute, *m_cancel, *m_clear, *m_export, *m_report;
    QProgressBar *m_progress;
    QString m_path;
    QString m_databasePath;
    qint64 m_recordingId = 0;
    double m_t0 = 0, m_t1 = 0;
    /// What the running computation reads, so its result is saved against the right recording.
    struct Source
    {
        QString databasePath;
        qint64 recordingId = 0;
        double t0 = 0, t1 = 0;
    } m_computing;
    qint64 m_lastSaved = 0;
    QStringList m_shownSources; ///< where each set of curves on the plot came from, for the report
    bool m_storesResults = true;
    QPushButton *m_stored = nullptr;
    void showStoredResultsMenu();
};

/// "5.11e-03 ± 8.8e-06 m/s/√h": a value, its 1σ and its unit, for people.
QString formatWithUnit(double value, double sigma, const QString &asciiUnit);
/// ASCII unit spellings of files ("m/s^2/sqrt(Hz)", "deg/h", "ug") as people write them.
QString displayUnit(const QString &asciiUnit);

} // namespace imulab::ui
