#pragma once

#include "DisplayUnits.h"
#include "live/LiveBuffer.h"

#include <QWidget>

#include <memory>

class QCheckBox;
class QComboBox;
class QCustomPlot;
class QGridLayout;
class QLabel;
class QTimer;
class QToolButton;

namespace imulab::ui {

/// Acceleration and angular rate per axis, |a| and temperature, scrolling over 10 s … 10 min.
/// Redraws on a fixed ~30 Hz timer from a LiveBuffer filled by the acquisition thread, min/max per
/// pixel column, so 2 kHz input costs the GUI the same as 100 Hz. Pause freezes the picture while
/// data keeps arriving; units are switchable; a readout gives mean and standard deviation.
class LiveView : public QWidget
{
    Q_OBJECT
public:
    explicit LiveView(QWidget *parent = nullptr);

    void setBuffer(std::shared_ptr<const live::LiveBuffer> buffer);
    void setWindowSeconds(double seconds);
    [[nodiscard]] double windowSeconds() const { return m_window; }
    void setPaused(bool paused);
    [[nodiscard]] bool isPaused() const { return m_paused; }
    [[nodiscard]] bool autoscales() const;
    void setAutoscale(bool on);
    void setChannelVisible(live::Channel c, bool visible);

    /// The application's display units (DisplayUnits): the boxes here change them for every view.
    void setUnits(DisplayUnits::Accel a, DisplayUnits::Rate r);

    /// Prepares one frame now (the timer calls it): decimation and plot data, replot queued.
    /// Returns the time it took, ms; lastFrameMs() keeps the timer's last one.
    double refresh();
    [[nodiscard]] double lastFrameMs() const { return m_lastFrameMs; }
    [[nodiscard]] QCustomPlot *accelPlot() const { return m_acc; }
    [[nodiscard]] QCustomPlot *ratePlot() const { return m_gyro; }
    [[nodiscard]] QString readoutText(live::Channel c) const;

private:
    void updateReadout();
    void showUnits();
    [[nodiscard]] double scale(live::Channel c) const;
    [[nodiscard]] QString unit(live::Channel c) const;

    std::shared_ptr<const live::LiveBuffer> m_buffer;
    QCustomPlot *m_acc, *m_gyro, *m_temp;
    QTimer *m_timer;
    QComboBox *m_windowBox, *m_accUnitBox, *m_rateUnitBox;
    QToolButton *m_pause;
    QToolButton *m_autoscale;
    std::array<QCheckBox *, live::ChannelCount> m_show{};
    std::array<QLabel *, live::ChannelCount> m_readout{};
    double m_window = 10;
    bool m_paused = false;
    int m_frame = 0;
    double m_lastFrameMs = 0;
};

} // namespace imulab::ui
