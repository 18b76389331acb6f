// A signal-test step at the bench with the virtual device: each run recorded for its planned time
// while the virtual unit is shaken as it commands, measured at once (the amplitude its 5 Hz front end
// lets through, a sweep's windows), remembered in the step so a new page resumes with the figures
// read back from the store; the virtual reference accelerometer recorded beside each run and the unit
// judged against it, then the DAQ's WAV file attached instead; nothing records before the step runs
// or without a device.
#include "devices/DevicePanel.h"
#include "devices/DeviceSettings.h"
#include "devices/RecordPanel.h"
#include "lab/LabDatabase.h"
#include "procedure/Campaign.h"
#include "procedure/CampaignTemplate.h"
#include "procedure/SignalResults.h"
#include "procedure/SignalRunPlots.h"
#include "procedure/SignalTestPage.h"
#include "io/WavFile.h"
#include "procedure/ReferenceRecording.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingRepository.h"
#include "store/UnitRepository.h"
#include "units/Units.h"

#include <QFile>
#include <QJsonArray>
#include <qcustomplot.h>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;

namespace {

QJsonObject shortPlan()
{
    return {{"runs", QJsonArray{QJsonObject{{"name", "sine z 0.3 g 2 Hz"}, {"kind", "sine"}, {"axis", "z"}, {"amplitude_g", 0.3},
                                            {"frequency_hz", 2.0}, {"duration_s", 5.0}},
                                QJsonObject{{"name", "sweep y 0.3 g 5-8 Hz"}, {"kind", "sweep"}, {"axis", "y"}, {"amplitude_g", 0.3},
                                            {"f1_hz", 5.0}, {"f2_hz", 8.0}, {"rate_hz_per_s", 1.0}, {"duration_s", 3.0}}}}};
}

} // namespace

class TestSignalTestPage : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase() { QSettings().clear(); }

    void eachRunIsRecordedShakenAndMeasuredAndThePageResumes()
    {
        const QString path = m_dir.filePath(QStringLiteral("signal.sqlite"));
        ui::LabDatabase db;
        QVERIFY(db.open(path));
        QString error;
        QVERIFY2(store::UnitRepository(*db.connection(), QStringLiteral("t")).findOrAdd(QStringLiteral("SIG-1"), &error), qPrintable(error));
        auto plan = *procedure::campaignTemplate(QStringLiteral("quick"));
        const auto session = procedure::Campaign::create(*db.connection(), QStringLiteral("SIG-1"), plan, QStringLiteral("t"), &error);
        QVERIFY2(session, qPrintable(error));
        auto c = procedure::Campaign::open(*db.connection(), *session, QStringLiteral("t"), &error);
        QVERIFY2(c && c->setParameters(3, shortPlan(), &error), qPrintable(error));

        ui::DevicePanel device(&db);
        ui::RecordPanel record(&db, &device);
        ui::SignalTestPage page(&db);
        page.setBench(&record, &device);
        QVERIFY(page.openStep(*session, 3));
        QCOMPARE(page.runTable()->rowCount(), 2);
        QVERIFY(page.runTable()->item(0, 2)->text().contains(QStringLiteral("0.3 g peak (2.942 m/s²) at 2 Hz")));
        // Not before the step runs, and not without a device.
        QVERIFY(!page.startRun(0));
        QVERIFY2(page.lastMessage().contains(QStringLiteral("start it from the Campaign tab")), qPrintable(page.lastMessage()));
        QVERIFY2(c->start(3, QStringLiteral("signal tests first, for the test"), &error), qPrintable(error));
        QVERIFY(page.openStep(*session, 3));
        QVERIFY(!page.startRun(0));
        QVERIFY2(page.lastMessage().contains(QStringLiteral("connect the unit")), qPrintable(page.lastMessage()));

        ui::DeviceSettings s;
        s.kind = ui::DeviceSettings::Kind::Virtual;
        device.setSettings(s);
        QVERIFY(device.connectDevice());
        QTRY_VERIFY(page.findChild<QPushButton *>(QStringLiteral("signalStart"))->isEnabled());
        QVERIFY(page.startRun(0));
        QVERIFY(page.isRecording());
        QTRY_VERIFY_WITH_TIMEOUT(!page.isRecording(), 20000);
        const auto *sine = page.figures(0);
        QVERIFY2(sine, qPrintable(page.lastMessage()));
        // The virtual unit's front end at 2 Hz, its scale factor on z: what the shaker's 0.3 g becomes.
        const auto model = *sim::preset(QStringLiteral("paper"));
        const double expected = 0.3 * units::kStandardGravity * sim::VirtualImu(model, sim::Environment::torino(), 1).motionResponse(2).first *
                                model.accel.sensitivity(2, 2);
        QVERIFY2(std::fabs(sine->fit.amplitude / expected - 1) < 5e-3,
                 qPrintable(QStringLiteral("%1 vs %2 m/s²").arg(sine->fit.amplitude).arg(expected)));
        QVERIFY(std::fabs(sine->frequencyErrorPpm) < 1000);
        QCOMPARE(page.runTable()->currentRow(), 1); // the next run is selected
        // The virtual reference accelerometer beside it read the shaker's motion itself: the unit
        // reads its front end's gain (and scale factor) of it, late by the front end's phase.
        QVERIFY2(sine->reference, qPrintable(page.lastMessage()));
        const auto [gain, lag] = sim::VirtualImu(model, sim::Environment::torino(), 1).motionResponse(2);
        QVERIFY2(std::fabs(sine->reference->amplitude / (0.3 * units::kStandardGravity) - 1) < 2e-3, qPrintable(QString::number(sine->reference->amplitude)));
        QVERIFY2(std::fabs(sine->reference->amplitudeErrorPercent - (gain * model.accel.sensitivity(2, 2) - 1) * 100) < 0.3,
                 qPrintable(QString::number(sine->reference->amplitudeErrorPercent)));
        QVERIFY2(std::fabs(sine->reference->delayS - lag / (2 * units::kPi * 2)) < 1e-3, qPrintable(QString::number(sine->reference->delayS)));
        QVERIFY(page.runTable()->item(0, 7)->text().endsWith(QStringLiteral(" %")));
        // Its plots: the waveform, and the amplitude window by window against the commanded and reference levels.
        page.runTable()->selectRow(0);
        QStringList levels;
        for (int g = 0; g < page.plots()->amplitudePlot()->graphCount(); ++g)
            levels << page.plots()->amplitudePlot()->graph(g)->name();
        QVERIFY2(levels.contains(QStringLiteral("commanded")) && levels.contains(QStringLiteral("reference accelerometer")),
                 qPrintable(levels.join(QLatin1Char(','))));
        QVERIFY(page.plots()->amplitudePlot()->graph(0)->dataCount() >= 2); // 5 s of 2.5 s windows
        QVERIFY(page.plots()->waveformPlot()->graphCount() >= 3);
        page.runTable()->selectRow(1);
        QVERIFY(page.runTable()->item(0, 3)->text().startsWith(QStringLiteral("recording ")));

        QVERIFY(page.startRun());
        QTRY_VERIFY_WITH_TIMEOUT(!page.isRecording(), 20000);
        const auto *sweep = page.figures(1);
        QVERIFY2(sweep, qPrintable(page.lastMessage()));
        QVERIFY(sweep->windows.size() >= 3);
        QVERIFY(page.lastMessage().contains(QStringLiteral("All runs are recorded")));

        // Each run's figures are the step's results; a run recorded again supersedes its own.
        const auto signalResults = [&] {
            std::vector<store::Result> out;
            for (const auto &r : c->results(3, &error))
                if (r.kind == store::ResultKind::SignalTest)
                    out.push_back(r);
            return out;
        };
        QVERIFY(c->reload(&error));
        auto stored = signalResults();
        QCOMPARE(stored.size(), std::size_t(2));
        QCOMPARE(stored[0].coefficients.value(QStringLiteral("amplitude")).toDouble(), sine->fit.amplitude);
        QCOMPARE(stored[1].parameters.value(QStringLiteral("run")).toObject().value(QStringLiteral("kind")).toString(),
                 QStringLiteral("sweep"));
        QVERIFY(page.startRun(0));
        QTRY_VERIFY_WITH_TIMEOUT(!page.isRecording(), 20000);
        QVERIFY(c->reload(&error));
        stored = signalResults();
        QCOMPARE(stored.size(), std::size_t(3));
        QCOMPARE(stored[2].supersedes, std::optional<qint64>(stored[0].id));
        QVERIFY(procedure::currentSignalTestResult(*c, 3, QStringLiteral("sine z 0.3 g 2 Hz"))->id == stored[2].id);
        const double amplitude = page.figures(0)->fit.amplitude;
        QCOMPARE(stored[2].coefficients.value(QStringLiteral("amplitude")).toDouble(), amplitude);
        device.disconnectDevice();

        // Each recording is the step's, linked to its run, and each reference to its run; a new page reads them back.
        c->reload(&error);
        std::vector<store::Recording> runs, references;
        for (const auto &r : c->recordings(3, &error))
            (r.source.contains(QStringLiteral("reference_for")) ? references : runs).push_back(r);
        QCOMPARE(runs.size(), std::size_t(3));
        QCOMPARE(references.size(), std::size_t(3));
        QCOMPARE(runs[1].source.value(QStringLiteral("signal_test")).toObject().value(QStringLiteral("run")).toInt(), 2);
        QCOMPARE(references[0].channelList(), QStringLiteral("acc_z"));
        QCOMPARE(qint64(stored[2].parameters.value(QStringLiteral("reference_recording")).toDouble()), references[2].id);
        QCOMPARE(stored[2].inputs.size(), std::size_t(2));

        // A real bench's reference comes as the DAQ's WAV file (no clock: its start is given from the
        // run's first sample); the same record read that way gives the same comparison.
        const auto virtualRef = procedure::readReferenceRecording(*db.connection(), references[2].id, 2, &error);
        QVERIFY2(virtualRef, qPrintable(error));
        io::WavRecord wav{1000, 32, true, {{}}};
        for (double a : virtualRef->y)
            wav.channels[0].push_back(a / units::kStandardGravity * 100 / 10000); // 100 mV/g on ±10 V
        const QString wavPath = m_dir.filePath(QStringLiteral("daq.wav"));
        QFile out(wavPath);
        QVERIFY(out.open(QIODevice::WriteOnly) && out.write(io::encodeWavFloat(wav)) > 0);
        out.close();
        io::ReferenceFileOptions o;
        o.mvPerG = 100;
        io::ReferenceFileOptions missingScale = o;
        QVERIFY(!page.attachReferenceFile(0, wavPath, missingScale));
        QVERIFY2(page.lastMessage().contains(QStringLiteral("full scale")), qPrintable(page.lastMessage()));
        o.fullScaleV = 10;
        o.wavStartS = virtualRef->t.front() - *runs[2].tFirst;
        const auto virtualFigures = *page.figures(0)->reference;
        QVERIFY2(page.attachReferenceFile(0, wavPath, o), qPrintable(page.lastMessage()));
        QVERIFY(std::fabs(page.figures(0)->reference->amplitude / virtualFigures.amplitude - 1) < 1e-6);
        QVERIFY(std::fabs(page.figures(0)->reference->delayS - virtualFigures.delayS) < 1e-6);
        QVERIFY2(page.lastMessage().contains(QStringLiteral("daq.wav")), qPrintable(page.lastMessage()));
        QVERIFY(c->reload(&error));
        QCOMPARE(signalResults().size(), std::size_t(4)); // the run measured again, against its file
        ui::SignalTestPage again(&db);
        QVERIFY(again.openStep(*session, 3));
        QVERIFY(again.figures(0) && again.figures(1));
        QCOMPARE(again.figures(0)->fit.amplitude, amplitude); // the run's latest recording
        QVERIFY(again.lastMessage().contains(QStringLiteral("All 2 runs are recorded")));
    }
};

QTEST_MAIN(TestSignalTestPage)
#include "tst_signaltestpage.moc"
