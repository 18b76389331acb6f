// The Review tab: overview of the whole recording, zoom down to single samples, statistics of the span,
// CSV export of the span, and an Allan deviation produced from the UI path (Units → Review → Allan).
#include "DisplayUnits.h"
#include "TestSupport.h"
#include "MainWindow.h"
#include "allan/AllanPlot.h"
#include "allan/AllanView.h"
#include "procedure/DemoBuilder.h"
#include "lab/LabDatabase.h"
#include "review/ReviewView.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"
#include "store/Database.h"
#include "store/RecordingReader.h"
#include "store/RecordingRepository.h"
#include "store/RecordingWriter.h"
#include "store/Sql.h"
#include "store/UnitRepository.h"
#include "units/BrowserModels.h"
#include "units/UnitsBrowser.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QFile>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QLabel>
#include <QTest>

#include <cmath>

using namespace imulab;

class TestReviewView : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_path;
    qint64 m_static = 0;

private Q_SLOTS:
    void initTestCase()
    {
        QSettings().clear();
        m_path = m_dir.filePath(QStringLiteral("lab.sqlite"));
        procedure::DemoContents small;
        small.dwellSeconds = 5;
        small.transitionSeconds = 2;
        small.staticSeconds = 600; // 60 000 samples at 100 Hz
        QString error;
        QVERIFY2(procedure::buildDemo(m_path, small, {}, &error), qPrintable(error));
        ui::LabDatabase db;
        QVERIFY(db.open(m_path));
        for (const auto &r : store::RecordingRepository(*db.connection(), {}).list({}))
            if (r.sampleCount == 60000 && !m_static)
                m_static = r.id;
        QVERIFY(m_static > 0);
    }

    void theWholeRecordingIsAnOverviewAndZoomReachesSingleSamples()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(m_path));
        ui::ReviewView v(&db);
        v.resize(1200, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QSignalSpy loaded(&v, &ui::ReviewView::spanLoaded);
        QVERIFY(v.openRecording(m_static));
        QVERIFY(loaded.wait(10000));
        QCOMPARE(v.spanStart(), 0.0);
        QCOMPARE(v.spanEnd(), 599.99);
        QVERIFY(!v.showsSamples());
        QVERIFY(v.detailPoints() > 50 && v.detailPoints() <= 2000);
        QVERIFY(v.overviewPlot()->graph(0)->dataCount() > 50);
        QVERIFY(v.statsTable()->item(0, 4)->text() == QLocale().toString(60000));
        // one second: the samples themselves
        loaded.clear();
        v.setSpan(100, 101);
        QVERIFY(loaded.wait(10000));
        QVERIFY(v.showsSamples());
        QCOMPARE(v.detailPoints(), 101);
        QCOMPARE(v.statsTable()->item(2, 4)->text(), QLocale().toString(101));
        QVERIFY(v.statsTable()->item(2, 0)->text().endsWith(QStringLiteral("m/s²")));
        QVERIFY(v.statsTable()->item(3, 1)->text().endsWith(QStringLiteral("°/s")));
        // Mean, min and max with the same decimals, the last digit finer than the mean's standard
        // error σ/√n but not a hundred times finer (no digits the span cannot resolve).
        for (int c = 0; c < 6; ++c) {
            const auto decimals = [&](int col) {
                const QString t = v.statsTable()->item(c, col)->text().section(QLatin1Char(' '), 0, 0);
                const int dot = t.indexOf(QLocale().decimalPoint());
                return dot < 0 ? 0 : int(t.size() - dot - 1);
            };
            const int d = decimals(0);
            QCOMPARE(decimals(2), d);
            QCOMPARE(decimals(3), d);
            const double sigma = QLocale().toDouble(v.statsTable()->item(c, 1)->text().section(QLatin1Char(' '), 0, 0));
            const double se = sigma / std::sqrt(101.0);
            QVERIFY2(std::pow(10.0, -d) <= se && std::pow(10.0, -d) > se / 100,
                     qPrintable(QStringLiteral("channel %1: %2 decimals for a standard error of %3").arg(c).arg(d).arg(se)));
        }
        // zooming stops at ten samples; panning stays inside the recording
        v.zoom(1e-6);
        QVERIFY(std::abs((v.spanEnd() - v.spanStart()) - 0.1) < 1e-9);
        v.setSpan(-50, -40);
        QCOMPARE(v.spanStart(), 0.0);
        v.showWhole();
        QCOMPARE(v.spanEnd(), 599.99);
    }

    void theReviewShowsTheRecordingItsSelectorShows()
    {
        // Straight to the Review tab, no "Review recording" in Units: what the selector names is drawn.
        QSettings().clear();
        ui::MainWindow w;
        QVERIFY(w.openDatabase(m_path));
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        ui::ReviewView *v = w.reviewView();
        auto *selector = v->findChild<QComboBox *>(QStringLiteral("reviewRecording"));
        QVERIFY(selector && selector->count() >= 2);
        QSignalSpy loaded(v, &ui::ReviewView::spanLoaded);
        w.findChild<QTabWidget *>(QStringLiteral("mainTabs"))->setCurrentWidget(v);
        QCOMPARE(v->recordingId(), selector->currentData().toLongLong());
        QVERIFY(loaded.wait(10000));
        QTRY_VERIFY(!v->isLoading());
        QVERIFY(v->overviewPlot()->graph(0)->dataCount() > 0);
        QVERIFY(v->detailPoints() > 0);
        // Another recording chosen in the selector (here by the program, as a reload does): it follows.
        const int other = (selector->currentIndex() + 1) % selector->count();
        loaded.clear();
        selector->setCurrentIndex(other);
        QCOMPARE(v->recordingId(), selector->itemData(other).toLongLong());
        QVERIFY(loaded.wait(10000));
        QCOMPARE(v->spanEnd(), *v->recording().tLast);
    }

    void aDamagedRecordingIsShownAsDamaged()
    {
        // A copy of the lab with one chunk's stored samples altered (the trigger that forbids it is
        // dropped in the copy only): the overview still comes from the summaries, the review says damaged.
        const QString copy = m_dir.filePath(QStringLiteral("damaged.sqlite"));
        QFile::remove(copy);
        QVERIFY(QFile::copy(m_path, copy));
        {
            QString error;
            store::OpenOptions o;
            o.create = false;
            auto c = store::Connection::open(copy, o, &error);
            QVERIFY2(c, qPrintable(error));
            store::Statement drop(c->db(), QStringLiteral("DROP TRIGGER chunks_immutable"));
            QVERIFY(drop.exec());
            store::Statement flip(c->db(), QStringLiteral("UPDATE chunks SET data = zeroblob(length(data)) "
                                                           "WHERE recording_id = ? AND seq = 300"));
            QVERIFY(flip.exec({m_static}));
        }
        ui::LabDatabase db;
        QVERIFY(db.open(copy));
        ui::ReviewView v(&db);
        v.resize(1200, 700);
        v.show();
        QVERIFY(v.openRecording(m_static));
        auto *info = v.findChild<QLabel *>(QStringLiteral("reviewInfo"));
        QVERIFY(info);
        QTRY_VERIFY_WITH_TIMEOUT(info->text().startsWith(QLatin1String("Damaged")), 10000);
        QVERIFY2(info->text().contains(QLatin1String("300.000 s")), qPrintable(info->text()));
        QTRY_VERIFY(!v.isLoading());
    }

    void theDisplayUnitsApplyToTheReview()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(m_path));
        ui::ReviewView v(&db);
        v.resize(1200, 800);
        v.show();
        QSignalSpy loaded(&v, &ui::ReviewView::spanLoaded);
        QVERIFY(v.openRecording(m_static));
        QVERIFY(loaded.wait(10000));
        v.setSpan(100, 110);
        QVERIFY(loaded.wait(10000));
        const double siMean = QLocale().toDouble(v.statsTable()->item(2, 0)->text().section(QLatin1Char(' '), 0, 0));
        loaded.clear();
        ui::DisplayUnits::instance().set(ui::DisplayUnits::Accel::MilliG, ui::DisplayUnits::Rate::RadiansPerSecond);
        QVERIFY(loaded.wait(10000));
        QTRY_VERIFY(v.statsTable()->item(2, 0)->text().endsWith(QStringLiteral(" mg")));
        QVERIFY(v.statsTable()->item(3, 1)->text().endsWith(QStringLiteral(" rad/s")));
        QCOMPARE(v.spanStart(), 100.0); // the same span, in the new units
        const double mg = QLocale().toDouble(v.statsTable()->item(2, 0)->text().section(QLatin1Char(' '), 0, 0));
        QVERIFY2(std::abs(mg - siMean / 9.80665e-3) < 0.01 * std::abs(siMean / 9.80665e-3), qPrintable(QString::number(mg)));
        QVERIFY(v.findChild<QCustomPlot *>(QStringLiteral("reviewAccel"))->yAxis->label().contains(QStringLiteral("mg")));
        ui::DisplayUnits::instance().set(ui::DisplayUnits::Accel::MetresPerSecond2, ui::DisplayUnits::Rate::DegreesPerSecond);
    }

    void spanStatisticsMatchADirectComputation()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(m_path));
        QString error;
        const auto s = ui::spanStatistics(*db.connection(), m_static, 10, 590, &error);
        QVERIFY2(s, qPrintable(error));
        const auto block = store::RecordingReader(*db.connection()).read(m_static, 10, 590, &error);
        QVERIFY(block);
        double sum = 0;
        for (double v : block->acc[2])
            sum += v;
        const double mean = sum / double(block->size());
        double ss = 0;
        for (double v : block->acc[2])
            ss += (v - mean) * (v - mean);
        QCOMPARE((*s)[2].count, qint64(block->size()));
        QVERIFY(std::abs((*s)[2].mean - mean) < 1e-9);
        QVERIFY(std::abs((*s)[2].stddev - std::sqrt(ss / double(block->size() - 1))) < 1e-9);
        QVERIFY(std::abs((*s)[2].mean) > 9.7 && std::abs((*s)[2].mean) < 9.9); // z up: about g
    }

    void theSpanExportsToCsv()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(m_path));
        ui::ReviewView v(&db);
        QVERIFY(v.openRecording(m_static));
        v.setSpan(20, 30);
        QSignalSpy done(&v, &ui::ReviewView::exported);
        const QString csv = m_dir.filePath(QStringLiteral("span.csv"));
        v.exportSpan(csv);
        QVERIFY(done.wait(10000));
        QVERIFY2(done.first().at(0).toBool(), qPrintable(done.first().at(1).toString()));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + 1001); // header + 10 s at 100 Hz, both ends included
        QVERIFY(lines.first().startsWith("t,acc_x"));
    }

    void theSpanInViewIsAReport()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(m_path));
        ui::ReviewView v(&db);
        QVERIFY(v.openRecording(m_static));
        v.setSpan(20, 30);
        QTRY_VERIFY_WITH_TIMEOUT(v.detailPoints() > 0, 10000);
        QSignalSpy done(&v, &ui::ReviewView::exported);
        const QString pdf = m_dir.filePath(QStringLiteral("review.pdf"));
        QVERIFY(v.writeReport(pdf));
        QVERIFY2(done.size() == 1 && done.first().at(0).toBool(), qPrintable(done.first().at(1).toString()));
        const QString text = test::pdfText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Recording %1, 20.000 to 30.000 s").arg(v.recordingId())), qPrintable(text.left(300)));
        QVERIFY(text.contains(v.recording().contentHash));
        QVERIFY(text.contains(QStringLiteral("Accelerometers")) && text.contains(QStringLiteral("Gyroscopes")));
        QCOMPARE(test::runTool(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf}).out.trimmed().count(QLatin1Char('\n')), 1);
    }

    void anAccelerometerOnlyRecordingIsShownAsItIs()
    {
        // Rates the unit does not have: no curve, "not recorded" in the statistics, no gyro columns
        // in the export, and no crash anywhere on the way.
        qint64 id = 0;
        const QString path = m_dir.filePath(QStringLiteral("acc-only.sqlite"));
        {
            QString error;
            auto c = store::Connection::open(path, {}, &error);
            QVERIFY2(c, qPrintable(error));
            store::Recording r;
            r.unitId = store::UnitRepository(c->db(), QStringLiteral("t")).findOrAdd(QStringLiteral("ACC-ONLY"), &error)->id;
            r.sampleRate = 100;
            r.channels = store::Recording::channelsFor(kAccChannels);
            QVERIFY(store::RecordingRepository(c->db(), QStringLiteral("t")).create(r, &error));
            id = r.id;
            store::RecordingWriter w(path, id, {});
            QVERIFY(w.start(&error));
            auto model = *sim::preset(QStringLiteral("paper"));
            sim::VirtualImu imu(model, sim::Environment::torino(), 4);
            QVERIFY(w.append(imu.generate(3000)));
            QVERIFY2(w.finish(&error), qPrintable(error));
        }
        ui::LabDatabase db;
        QVERIFY(db.open(path));
        ui::ReviewView v(&db);
        v.resize(1200, 800);
        v.show();
        QVERIFY(QTest::qWaitForWindowExposed(&v));
        QSignalSpy loaded(&v, &ui::ReviewView::spanLoaded);
        QVERIFY(v.openRecording(id));
        QVERIFY(loaded.wait(10000));
        QCOMPARE(v.statsTable()->item(0, 4)->text(), QLocale().toString(3000));
        QVERIFY(v.statsTable()->item(2, 0)->text().endsWith(QStringLiteral("m/s²")));
        for (int row = 3; row < 6; ++row)
            QCOMPARE(v.statsTable()->item(row, 0)->text(), QStringLiteral("not recorded"));
        loaded.clear();
        v.setSpan(10, 11); // single samples
        QVERIFY(loaded.wait(10000));
        QVERIFY(v.showsSamples());
        QSignalSpy done(&v, &ui::ReviewView::exported);
        const QString csv = m_dir.filePath(QStringLiteral("acc-only.csv"));
        v.exportSpan(csv);
        QVERIFY(done.wait(10000));
        QVERIFY2(done.first().at(0).toBool(), qPrintable(done.first().at(1).toString()));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readLine().trimmed(), QByteArray("t,acc_x,acc_y,acc_z"));
    }

    void anAllanResultComesFromTheUiPath()
    {
        ui::MainWindow w;
        w.resize(1400, 900);
        QVERIFY(w.openDatabase(m_path));
        w.show();
        auto *tabs = w.findChild<QTabWidget *>(QStringLiteral("mainTabs"));
        // Units tab → review the static recording
        ui::UnitsBrowser *units = w.unitsBrowser();
        int row = -1;
        for (int r = 0; r < units->recordingsModel()->rowCount(); ++r)
            if (units->recordingsModel()->recording(r).id == m_static)
                row = r;
        QVERIFY(row >= 0);
        units->selectRecordingRow(row);
        QSignalSpy loaded(w.reviewView(), &ui::ReviewView::spanLoaded);
        units->findChild<QPushButton *>(QStringLiteral("reviewButton"))->click();
        QCOMPARE(tabs->currentWidget(), w.reviewView());
        QCOMPARE(w.reviewView()->recordingId(), m_static);
        QVERIFY(loaded.wait(10000));
        // "Allan deviation of this span" → the Allan tab computes from the stored samples
        QSignalSpy computed(w.allanView(), &ui::AllanView::computed);
        QSignalSpy failed(w.allanView(), &ui::AllanView::computeFailed);
        w.reviewView()->findChild<QPushButton *>(QStringLiteral("reviewAllan"))->click();
        QCOMPARE(tabs->currentWidget(), w.allanView());
        QVERIFY(computed.wait(60000) || failed.count());
        QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().at(0).toString()));
        QCOMPARE(w.allanView()->selectedChannels(), QStringList({"acc_x", "acc_y", "acc_z"}));
        QVERIFY(w.allanView()->coefficientTable()->rowCount() >= 3);
        QCOMPARE(w.allanView()->plot()->curves().size(), 3);
        // the CSV path still works after a stored one
        QVERIFY(!w.allanView()->openRecording(m_dir.filePath(QStringLiteral("missing.csv"))));
    }
};

QTEST_MAIN(TestReviewView)
#include "tst_reviewview.moc"
