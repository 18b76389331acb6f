#pragma once

#include "model/SampleBlock.h"
#include "procedure/SignalRun.h"

#include <QJsonObject>
#include <QWidget>

class QCustomPlot;

namespace imulab::ui {

/// The plots of one signal-test run (paper Figs. 9–12), one above the other: a sine's waveform with
/// the fitted sine and the residual, or a sweep's amplitude against instantaneous frequency with the
/// commanded level; below, the amplitude window by window against time with the levels it is judged
/// by (the paper's horizontal lines): the commanded one, the reference accelerometer's when it was
/// recorded, and in an after step the same run's before the vibration, whose waveform envelope or
/// sweep is overlaid above as well.
class SignalRunPlots : public QWidget
{
    Q_OBJECT
public:
    explicit SignalRunPlots(QWidget *parent = nullptr);

    /// Draws `run` from its figures and samples; `before` is the same run's stored figures before
    /// the vibration (empty when there are none).
    void show(const procedure::SignalRun &run, const procedure::SignalRunFigures &f, const SampleBlock &b, const QJsonObject &before);
    void clear();

    [[nodiscard]] QCustomPlot *waveformPlot() const { return m_waveform; }
    [[nodiscard]] QCustomPlot *amplitudePlot() const { return m_amplitude; }

private:
    void showSine(const procedure::SignalRun &run, const procedure::SignalRunFigures &f, const SampleBlock &b, const QJsonObject &before);
    void showSweep(const procedure::SignalRun &run, const procedure::SignalRunFigures &f, const QJsonObject &before);
    void showAmplitudeOverTime(const procedure::SignalRun &run, const procedure::SignalRunFigures &f, double t0, const QJsonObject &before);

    QCustomPlot *m_waveform, *m_amplitude;
};

} // namespace imulab::ui
