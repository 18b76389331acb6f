#include "live/LiveView.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "units/Units.h"

#include <QCheckBox>
#include <QComboBox>
#include <QSettings>
#include <QTest>
#include <qcustomplot.h>

using namespace imulab;

namespace {
std::shared_ptr<live::LiveBuffer> fed(double seconds, double rate)
{
    auto buf = std::make_shared<live::LiveBuffer>(600, 2000);
    sim::ImuModel m = *sim::preset(QStringLiteral("consumer"));
    m.sampleRate = rate;
    sim::VirtualImu imu(m, sim::Environment::torino(), 1);
    imu.setPose(sim::Pose{sim::Face::ZUp});
    for (int i = 0; i < int(seconds * rate / 40); ++i)
        buf->append(imu.generate(40));
    return buf;
}

double maxValue(QCPGraph *g)
{
    double m = -1e300;
    for (auto it = g->data()->constBegin(); it != g->data()->constEnd(); ++it)
        m = std::max(m, it->value);
    return m;
}
} // namespace

class TestLiveView : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void init() // each test starts from the defaults
    {
        QSettings().remove(QStringLiteral("live"));
        ui::DisplayUnits::instance().set(ui::DisplayUnits::Accel::MetresPerSecond2, ui::DisplayUnits::Rate::DegreesPerSecond);
    }

    void drawsAtMostTwoPointsPerPixelColumnAt2kHz()
    {
        ui::LiveView view;
        view.resize(1000, 800);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setBuffer(fed(30, 2000));
        view.setWindowSeconds(10);
        view.refresh();
        QCPGraph *az = view.accelPlot()->graph(live::AccZ);
        const int columns = view.accelPlot()->axisRect()->width();
        QVERIFY(az->dataCount() > columns); // something drawn…
        QVERIFY(az->dataCount() <= 2 * std::max(100, columns) + 2); // …but never the 20 000 raw samples
        // +z up: a_z near +g.
        QVERIFY(std::abs(maxValue(az) - 9.8) < 0.5);
    }

    void autoscaleOffKeepsTheVerticalRange()
    {
        ui::LiveView view;
        view.resize(900, 700);
        view.setBuffer(fed(5, 200));
        QVERIFY(view.autoscales()); // on by default: the data fill the axes
        view.refresh();
        const QCPRange fitted = view.accelPlot()->yAxis->range();
        QVERIFY(fitted.upper > 9 && fitted.upper < 12);
        view.setAutoscale(false);
        view.accelPlot()->yAxis->setRange(9.7, 9.9); // a close look at a_z
        view.setBuffer(fed(5, 200));
        view.refresh();
        QCOMPARE(view.accelPlot()->yAxis->range().lower, 9.7);
        QCOMPARE(view.accelPlot()->yAxis->range().upper, 9.9);
        ui::LiveView again; // remembered
        QVERIFY(!again.autoscales());
        view.setAutoscale(true);
        view.refresh();
        QVERIFY(view.accelPlot()->yAxis->range().upper > 9.9);
    }

    void unitsChangeTheNumbersNotTheData()
    {
        ui::LiveView view;
        view.resize(900, 700);
        view.setBuffer(fed(5, 200));
        view.refresh();
        const double inSi = maxValue(view.accelPlot()->graph(live::AccZ));
        view.setUnits(ui::DisplayUnits::Accel::G, ui::DisplayUnits::Rate::RadiansPerSecond);
        view.refresh();
        const double inG = maxValue(view.accelPlot()->graph(live::AccZ));
        QVERIFY(std::abs(inSi / inG - units::kG) < 1e-9);
        QVERIFY(view.accelPlot()->yAxis->label().contains(QLatin1String("[g]")));
        QVERIFY(view.ratePlot()->yAxis->label().contains(QLatin1String("rad/s")));
        for (int i = 0; i < 6; ++i)
            view.refresh(); // the readout updates every few frames
        QVERIFY2(view.readoutText(live::AccZ).endsWith(QLatin1String(" g")), qPrintable(view.readoutText(live::AccZ)));
    }

    void displayChoicesSurviveARestart()
    {
        {
            ui::LiveView view;
            view.findChildren<QComboBox *>()[1]->setCurrentIndex(2); // acceleration in mg
            view.findChildren<QComboBox *>()[0]->setCurrentIndex(3); // 5 min window
        }
        ui::LiveView again;
        QCOMPARE(again.windowSeconds(), 300.0);
        QVERIFY(again.accelPlot()->yAxis->label().contains(QLatin1String("[mg]")));
        // The units are the application's, kept where the next start reads them.
        QCOMPARE(QSettings().value(QStringLiteral("display/accelUnit")).toInt(), int(ui::DisplayUnits::Accel::MilliG));
        QCOMPARE(ui::DisplayUnits::instance().accelName(), QStringLiteral("mg"));
    }

    void channelTogglesShowAndHideTheirCurves()
    {
        ui::LiveView view;
        const auto graphOf = [&](const char *name) -> QCPGraph * {
            for (int i = 0; i < view.accelPlot()->graphCount(); ++i)
                if (view.accelPlot()->graph(i)->name() == QLatin1String(name))
                    return view.accelPlot()->graph(i);
            return nullptr;
        };
        QCPGraph *norm = graphOf("|a|");
        QVERIFY(norm && view.accelPlot()->graph(live::AccX)->visible());
        QCheckBox *box = nullptr;
        for (auto *b : view.findChildren<QCheckBox *>())
            if (b->text() == QLatin1String("|a|"))
                box = b;
        QVERIFY(box);
        QCOMPARE(norm->visible(), box->isChecked()); // off at the start: the box and the curve agree
        box->setChecked(!box->isChecked());
        QCOMPARE(norm->visible(), box->isChecked());
    }

    void pauseFreezesThePictureWhileDataArrives()
    {
        ui::LiveView view;
        auto buf = fed(5, 200);
        view.setBuffer(buf);
        view.refresh();
        const double before = view.accelPlot()->graph(live::AccX)->data()->constEnd()[-1].key;
        view.setPaused(true);
        sim::VirtualImu imu(*sim::preset(QStringLiteral("consumer")), sim::Environment::torino(), 9);
        view.refresh();
        QCOMPARE(view.accelPlot()->graph(live::AccX)->data()->constEnd()[-1].key, before);
        QVERIFY(view.isPaused());
        view.setChannelVisible(live::AccX, false);
        QVERIFY(!view.accelPlot()->graph(live::AccX)->visible());
    }
};

QTEST_MAIN(TestLiveView)
#include "tst_liveview.moc"
