#include "live/LiveView.h"

#include "Theme.h"
#include "units/Units.h"

#include <qcustomplot.h>

#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSettings>
#include <QSignalBlocker>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace imulab::ui {

using live::Channel;

namespace {

const QColor kColors[live::ChannelCount] = {QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0x1f, 0x77, 0xb4),
                                            QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0x1f, 0x77, 0xb4),
                                            QColor(0x44, 0x44, 0x44), QColor(0xff, 0x7f, 0x0e)};

QString channelName(Channel c)
{
    static const char *names[] = {"a_x", "a_y", "a_z", "ω_x", "ω_y", "ω_z", "|a|", "T"};
    return QString::fromUtf8(names[c]);
}

QCustomPlot *makePlot(QWidget *parent, const QString &yLabel)
{
    auto *p = new QCustomPlot(parent);
    p->setNotAntialiasedElements(QCP::aeAll);
    p->setPlottingHint(QCP::phFastPolylines, true);
    p->xAxis->setLabel(LiveView::tr("time [s] (0 = now)"));
    p->yAxis->setLabel(yLabel);
    p->setMinimumHeight(150);
    return p;
}

} // namespace

LiveView::LiveView(QWidget *parent)
    : QWidget(parent),
      m_acc(makePlot(this, tr("specific force [m/s²]"))),
      m_gyro(makePlot(this, tr("angular rate [°/s]"))),
      m_temp(makePlot(this, tr("temperature [°C]"))),
      m_timer(new QTimer(this)),
      m_windowBox(new QComboBox(this)),
      m_accUnitBox(new QComboBox(this)),
      m_rateUnitBox(new QComboBox(this)),
      m_pause(new QToolButton(this))
{
    setObjectName(QStringLiteral("LiveView"));
    for (int c = 0; c < live::ChannelCount; ++c) {
        QCustomPlot *p = c <= Channel::AccZ || c == Channel::AccNorm ? m_acc : c == Channel::Temperature ? m_temp : m_gyro;
        QCPGraph *g = p->addGraph();
        g->setPen(QPen(kColors[c], 1));
        g->setName(channelName(Channel(c)));
        g->setAdaptiveSampling(false); // the buffer already gives min/max per pixel
    }
    m_acc->legend->setVisible(true);
    m_gyro->legend->setVisible(true);
    auto restyle = [this] {
        for (QCustomPlot *p : {m_acc, m_gyro, m_temp})
            Theme::instance().style(p);
    };
    restyle();
    connect(&Theme::instance(), &Theme::changed, this, restyle);

    for (const auto &[label, seconds] : {std::pair{tr("10 s"), 10.0}, {tr("30 s"), 30.0}, {tr("1 min"), 60.0},
                                         {tr("5 min"), 300.0}, {tr("10 min"), 600.0}})
        m_windowBox->addItem(label, seconds);
    m_windowBox->setToolTip(tr("How much history the plots show"));
    m_accUnitBox->addItems({tr("m/s²"), tr("g"), tr("mg")});
    m_rateUnitBox->addItems({tr("°/s"), tr("rad/s")});
    m_pause->setText(tr("Pause"));
    m_pause->setCheckable(true);
    m_pause->setShortcut(QKeySequence(Qt::Key_Space));
    m_pause->setToolTip(tr("Freeze the plots (Space); acquisition and recording go on"));
    m_autoscale = new QToolButton(this);
    m_autoscale->setObjectName(QStringLiteral("autoscaleButton"));
    m_autoscale->setText(tr("Autoscale"));
    m_autoscale->setCheckable(true);
    m_autoscale->setChecked(QSettings().value(QStringLiteral("live/autoscale"), true).toBool());
    m_autoscale->setShortcut(QKeySequence(Qt::Key_A));
    m_autoscale->setToolTip(tr("Fit the vertical axes to the window's data (A). Off, they stay put: the wheel zooms "
                               "and a drag moves them, to watch a small change on a fixed scale."));
    connect(m_autoscale, &QToolButton::toggled, this, [](bool on) { QSettings().setValue(QStringLiteral("live/autoscale"), on); });
    m_accUnitBox->setToolTip(tr("Unit of the specific force: in the plots, the readout and every other view"));
    m_rateUnitBox->setToolTip(tr("Unit of the angular rate: in the plots, the readout and every other view"));
    for (QCustomPlot *p : {m_acc, m_gyro, m_temp}) {
        // The vertical axis by hand; touching it turns autoscale off, so the hand's choice stays.
        p->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
        p->axisRect()->setRangeDrag(Qt::Vertical);
        p->axisRect()->setRangeZoom(Qt::Vertical);
        connect(p, &QCustomPlot::mousePress, this, [this] { m_autoscale->setChecked(false); });
        connect(p, &QCustomPlot::mouseWheel, this, [this] { m_autoscale->setChecked(false); });
    }

    auto *controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("Window:"), this));
    controls->addWidget(m_windowBox);
    controls->addWidget(new QLabel(tr("Acceleration in:"), this));
    controls->addWidget(m_accUnitBox);
    controls->addWidget(new QLabel(tr("Rate in:"), this));
    controls->addWidget(m_rateUnitBox);
    controls->addWidget(m_pause);
    controls->addWidget(m_autoscale);
    controls->addStretch(1);
    // The channel toggles on a row of their own: the bench page stays narrow enough for a 1280 px screen.
    auto *toggles = new QHBoxLayout;
    toggles->addWidget(new QLabel(tr("Show:"), this));
    for (int c = 0; c < live::ChannelCount; ++c) {
        m_show[c] = new QCheckBox(channelName(Channel(c)), this);
        m_show[c]->setChecked(c != Channel::AccNorm);
        m_show[c]->setStyleSheet(QStringLiteral("color: %1").arg(kColors[c].name()));
        connect(m_show[c], &QCheckBox::toggled, this, [this, c](bool on) { setChannelVisible(Channel(c), on); });
        toggles->addWidget(m_show[c]);
        setChannelVisible(Channel(c), m_show[c]->isChecked()); // the graphs were made visible
    }
    toggles->addStretch(1);

    auto *readout = new QGroupBox(tr("Last 2 s: mean ± standard deviation"), this);
    auto *grid = new QGridLayout(readout);
    for (int c = 0; c < live::ChannelCount; ++c) {
        m_readout[c] = new QLabel(QStringLiteral("—"), readout);
        m_readout[c]->setTextInteractionFlags(Qt::TextSelectableByMouse);
        auto *name = new QLabel(QStringLiteral("<b>%1</b>").arg(channelName(Channel(c))), readout);
        grid->addWidget(name, c / 4 * 2, c % 4);
        grid->addWidget(m_readout[c], c / 4 * 2 + 1, c % 4);
    }

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(controls);
    layout->addLayout(toggles);
    layout->addWidget(m_acc, 3);
    layout->addWidget(m_gyro, 3);
    layout->addWidget(m_temp, 1);
    layout->addWidget(readout);

    // The window survives a restart (QSettings "live/window"); the units are the application's.
    {
        QSettings settings;
        const double window = settings.value(QStringLiteral("live/window"), 10.0).toDouble();
        if (m_windowBox->findData(window) >= 0)
            setWindowSeconds(window);
    }
    showUnits();
    connect(&DisplayUnits::instance(), &DisplayUnits::changed, this, &LiveView::showUnits);
    connect(m_windowBox, &QComboBox::currentIndexChanged, this, [this](int i) {
        setWindowSeconds(m_windowBox->itemData(i).toDouble());
        QSettings().setValue(QStringLiteral("live/window"), m_window);
    });
    connect(m_accUnitBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { setUnits(DisplayUnits::Accel(i), DisplayUnits::instance().rate()); });
    connect(m_rateUnitBox, &QComboBox::currentIndexChanged, this,
            [this](int i) { setUnits(DisplayUnits::instance().accel(), DisplayUnits::Rate(i)); });
    connect(m_pause, &QToolButton::toggled, this, &LiveView::setPaused);
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (isVisible()) // a hidden tab costs nothing
            refresh();
    });
    m_timer->start(33);
}

bool LiveView::autoscales() const { return m_autoscale->isChecked(); }

void LiveView::setAutoscale(bool on) { m_autoscale->setChecked(on); }

void LiveView::setBuffer(std::shared_ptr<const live::LiveBuffer> buffer) { m_buffer = std::move(buffer); }

void LiveView::setWindowSeconds(double seconds)
{
    m_window = seconds;
    const int i = m_windowBox->findData(seconds);
    if (i >= 0 && i != m_windowBox->currentIndex())
        m_windowBox->setCurrentIndex(i);
}

void LiveView::setPaused(bool paused)
{
    m_paused = paused;
    if (m_pause->isChecked() != paused)
        m_pause->setChecked(paused);
    m_pause->setText(paused ? tr("Resume") : tr("Pause"));
}

void LiveView::setChannelVisible(Channel c, bool visible)
{
    QCustomPlot *p = c <= Channel::AccZ || c == Channel::AccNorm ? m_acc : c == Channel::Temperature ? m_temp : m_gyro;
    for (int i = 0; i < p->graphCount(); ++i)
        if (p->graph(i)->name() == channelName(c))
            p->graph(i)->setVisible(visible);
    if (m_show[c]->isChecked() != visible)
        m_show[c]->setChecked(visible);
}

void LiveView::setUnits(DisplayUnits::Accel a, DisplayUnits::Rate r) { DisplayUnits::instance().set(a, r); }

void LiveView::showUnits()
{
    const auto &d = DisplayUnits::instance();
    const QSignalBlocker blockAcc(m_accUnitBox), blockRate(m_rateUnitBox);
    m_accUnitBox->setCurrentIndex(int(d.accel()));
    m_rateUnitBox->setCurrentIndex(int(d.rate()));
    m_acc->yAxis->setLabel(tr("specific force [%1]").arg(unit(Channel::AccX)));
    m_gyro->yAxis->setLabel(tr("angular rate [%1]").arg(unit(Channel::GyroX)));
}

double LiveView::scale(Channel c) const
{
    if (c <= Channel::AccZ || c == Channel::AccNorm)
        return DisplayUnits::instance().accelScale();
    if (c <= Channel::GyroZ)
        return DisplayUnits::instance().rateScale();
    return 1.0;
}

QString LiveView::unit(Channel c) const
{
    if (c <= Channel::AccZ || c == Channel::AccNorm)
        return DisplayUnits::instance().accelName();
    if (c <= Channel::GyroZ)
        return DisplayUnits::instance().rateName();
    return tr("°C");
}

double LiveView::refresh()
{
    QElapsedTimer timer;
    timer.start();
    if (!m_buffer || m_paused)
        return 0;
    const int columns = std::max(100, m_acc->axisRect()->width());
    const live::Decimated d = m_buffer->decimate(m_window, columns);
    // No temperature channel (the paper preset, most serial units): no empty plot with a made-up scale.
    const bool temperature = m_buffer->hasTemperature();
    if (m_temp->isVisibleTo(this) != temperature)
        m_temp->setVisible(temperature);
    m_show[Channel::Temperature]->setEnabled(temperature);
    const double halfColumn = m_window / columns / 4;
    for (QCustomPlot *p : {m_acc, m_gyro, m_temp}) {
        for (int i = 0; i < p->graphCount(); ++i) {
            QCPGraph *g = p->graph(i);
            int c = 0;
            while (c < live::ChannelCount && channelName(Channel(c)) != g->name())
                ++c;
            // Each column as a short min→max stroke: the envelope a fast signal really spans.
            QVector<double> keys, values;
            keys.reserve(int(2 * d.t.size()));
            values.reserve(int(2 * d.t.size()));
            const double k = scale(Channel(c));
            for (std::size_t j = 0; j < d.t.size(); ++j) {
                if (std::isnan(d.min[c][j]))
                    continue;
                keys << d.t[j] - d.tEnd - halfColumn << d.t[j] - d.tEnd + halfColumn;
                values << d.min[c][j] * k << d.max[c][j] * k;
            }
            g->setData(keys, values, true);
        }
        p->xAxis->setRange(-m_window, 0);
        if (m_autoscale->isChecked()) {
            p->rescaleAxes(true);
            p->xAxis->setRange(-m_window, 0);
            p->yAxis->scaleRange(1.1);
        }
        p->replot(QCustomPlot::rpQueuedReplot);
    }
    if (++m_frame % 6 == 0)
        updateReadout();
    m_lastFrameMs = double(timer.nsecsElapsed()) / 1e6;
    return m_lastFrameMs;
}

QString LiveView::readoutText(Channel c) const { return m_readout[c]->text(); }

void LiveView::updateReadout()
{
    const auto s = m_buffer->stats(2.0);
    for (int c = 0; c < live::ChannelCount; ++c) {
        if (s[c].count == 0) {
            m_readout[c]->setText(QStringLiteral("—"));
            continue;
        }
        const double k = scale(Channel(c));
        m_readout[c]->setText(QStringLiteral("%1 ± %2 %3").arg(s[c].mean * k, 0, 'f', 5).arg(s[c].stddev * k, 0, 'g', 3).arg(unit(Channel(c))));
    }
}

} // namespace imulab::ui
