// The Allan deviation screen from the UI path: open a recording, compute in the background,
// read the coefficients with their units, overlay, export, cancel, and a bad file.
#include "TestSupport.h"
#include "allan/AllanPlot.h"
#include "allan/AllanView.h"
#include "io/CsvSampleWriter.h"
#include "sim/Presets.h"
#include "sim/VirtualImu.h"

#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <qcustomplot.h>

#include <cstdio>

using namespace imulab;

class TestAllanView : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;
    QString m_recording;

private Q_SLOTS:
    void initTestCase()
    {
        m_recording = m_dir.filePath(QStringLiteral("static_1h.csv"));
        std::FILE *f = std::fopen(m_recording.toLocal8Bit().constData(), "wb");
        QVERIFY(f);
        sim::VirtualImu imu(*sim::preset(QStringLiteral("paper")), sim::Environment::torino(), 3);
        io::CsvSampleWriter w(f, false);
        for (int s = 0; s < 3600; ++s)
            QVERIFY(w.write(imu.generate(100)));
        QVERIFY(w.flush());
        std::fclose(f);
    }

    void computesCurvesWithUnitsInTheBackground()
    {
        ui::AllanView view;
        QVERIFY(view.openRecording(m_recording));
        view.setSelectedChannels({QStringLiteral("acc_x"), QStringLiteral("acc_y")});
        QSignalSpy done(&view, &ui::AllanView::computed);
        view.compute();
        QVERIFY(done.wait(120000));
        QCOMPARE(view.plot()->curves().size(), 2);
        QTableWidget *t = view.coefficientTable();
        QCOMPARE(t->rowCount(), 2);
        QVERIFY2(t->item(0, 1)->text().endsWith(QStringLiteral("m/s/√h")), qPrintable(t->item(0, 1)->text()));
        QVERIFY(t->item(0, 2)->text().endsWith(QStringLiteral("µg")));
        QVERIFY(t->item(0, 3)->text().endsWith(QStringLiteral(" s")));
        QVERIFY(t->item(0, 1)->toolTip().contains(QLatin1String("velocity random walk")));
        // Curve + band + region level per curve, plus the five slope guides.
        QVERIFY(view.plot()->plot()->graphCount() >= 2 * 4 + 5);
        // One shaded region (the highlighted curve's); five guide labels, each inside the axes.
        const auto items = [&] {
            int rects = 0, labelsInside = 0;
            QCustomPlot *p = view.plot()->plot();
            for (int i = 0; i < p->itemCount(); ++i) {
                if (auto *r = qobject_cast<QCPItemRect *>(p->item(i)))
                    rects += r != nullptr;
                if (auto *text = qobject_cast<QCPItemText *>(p->item(i))) {
                    const QPointF c = text->position->coords();
                    labelsInside += p->xAxis->range().contains(c.x()) && p->yAxis->range().contains(c.y());
                }
            }
            return std::pair<int, int>(rects, labelsInside);
        };
        QCOMPARE(items(), std::make_pair(1, 5));
        QVERIFY(view.plot()->curves()[0].region && view.plot()->curves()[1].region);
        const auto regionStart = [&] {
            for (int i = 0; i < view.plot()->plot()->itemCount(); ++i)
                if (auto *r = qobject_cast<QCPItemRect *>(view.plot()->plot()->item(i)))
                    return r->topLeft->coords().x();
            return -1.0;
        };
        QCOMPARE(regionStart(), view.plot()->curves()[0].region->tauLo);
        t->setCurrentCell(1, 0); // choosing a curve in the table highlights it
        QCOMPARE(view.plot()->highlighted(), 1);
        QCOMPARE(regionStart(), view.plot()->curves()[1].region->tauLo);
        QCOMPARE(items(), std::make_pair(1, 5));
        QCOMPARE(view.plot()->plot()->yAxis->label(), QStringLiteral("Allan deviation σ(τ) [m/s²]"));

        // A second result is overlaid, not replacing the first.
        view.setSelectedChannels({QStringLiteral("acc_z")});
        view.compute();
        QVERIFY(done.wait(120000));
        QCOMPARE(view.plot()->curves().size(), 3);

        for (const char *name : {"allan.png", "allan.pdf"}) {
            QString error;
            const QString path = m_dir.filePath(QLatin1String(name));
            QVERIFY2(view.plot()->exportTo(path, &error), qPrintable(error));
            QVERIFY(QFileInfo(path).size() > 1000);
        }
        QString error;
        QVERIFY(!view.plot()->exportTo(m_dir.filePath(QStringLiteral("allan.bmpx")), &error));
        QVERIFY(error.contains(QLatin1String(".png")));
    }

    void cancelStopsTheComputation()
    {
        ui::AllanView view;
        QVERIFY(view.openRecording(m_recording));
        view.setSelectedChannels({QStringLiteral("acc_x"), QStringLiteral("acc_y"), QStringLiteral("acc_z"),
                                  QStringLiteral("gyro_x"), QStringLiteral("gyro_y"), QStringLiteral("gyro_z")});
        QSignalSpy done(&view, &ui::AllanView::computed);
        view.compute();
        view.cancel();
        QTRY_COMPARE_WITH_TIMEOUT(view.statusText(), QStringLiteral("Cancelled"), 60000);
        QCOMPARE(done.count(), 0);
        QVERIFY(view.plot()->curves().isEmpty());
    }

    void aFileWithoutTimeSaysSo()
    {
        const QString path = m_dir.filePath(QStringLiteral("no_time.csv"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("acc_x,acc_y\n1,2\n3,4\n");
        f.close();
        ui::AllanView view;
        QVERIFY(view.openRecording(path));
        view.setSelectedChannels({QStringLiteral("acc_x")});
        QSignalSpy failed(&view, &ui::AllanView::computeFailed);
        view.compute();
        QVERIFY(failed.wait(30000));
        QVERIFY(failed.first().first().toString().contains(QLatin1String("no t or time column")));
        QVERIFY(!view.openRecording(m_dir.filePath(QStringLiteral("missing.csv"))));
        QVERIFY(view.statusText().contains(QLatin1String("missing.csv")));
    }

    void resultsFromStoredRecordingsAreSavedAndReopenedNotRecomputed()
    {
        const QString db = m_dir.filePath(QStringLiteral("lab.sqlite"));
        const auto sim = test::runCli({QStringLiteral("simulate"), QStringLiteral("--db"), db, QStringLiteral("--unit"),
                                       QStringLiteral("AIS-7"), QStringLiteral("--duration"), QStringLiteral("20min")});
        QVERIFY2(sim.code == 0, qPrintable(sim.err));
        const qint64 recording = sim.lastLine().toLongLong();

        ui::AllanView first;
        first.openStoredRecording(db, recording, 0, 1e9, QStringLiteral("before"));
        first.setSelectedChannels({QStringLiteral("acc_x"), QStringLiteral("gyro_z")});
        QSignalSpy done(&first, &ui::AllanView::computed);
        first.compute();
        QVERIFY(done.wait(120000));
        QVERIFY2(first.lastSavedResult() > 0, qPrintable(first.statusText()));
        QVERIFY(first.statusText().contains(QLatin1String("saved as result")));

        // Another session, another view: the stored result comes back bit for bit, with its fit.
        ui::AllanView second;
        second.openStoredRecording(db, recording, 0, 1e9, QString());
        QVERIFY(second.openStoredResult(first.lastSavedResult()));
        const auto &a = first.plot()->curves(), &b = second.plot()->curves();
        QCOMPARE(b.size(), a.size());
        for (int i = 0; i < a.size(); ++i) {
            QCOMPARE(b[i].label, a[i].label);
            QCOMPARE(b[i].rows.size(), a[i].rows.size());
            for (std::size_t k = 0; k < a[i].rows.size(); ++k) {
                QCOMPARE(b[i].rows[k].dev, a[i].rows[k].dev);
                QCOMPARE(b[i].rows[k].n, a[i].rows[k].n);
                QCOMPARE(b[i].rows[k].alpha, a[i].rows[k].alpha);
                QCOMPARE(b[i].rows[k].hi, a[i].rows[k].hi);
            }
            QVERIFY(b[i].fit && a[i].fit);
            QCOMPARE(b[i].fit->N.value, a[i].fit->N.value);
            QCOMPARE(b[i].fit->B.sigma, a[i].fit->B.sigma);
            QVERIFY(b[i].region && b[i].region->tauHi == a[i].region->tauHi);
        }
        QCOMPARE(second.coefficientTable()->item(0, 1)->text(), first.coefficientTable()->item(0, 1)->text());
        QVERIFY(second.statusText().contains(QLatin1String("not recomputed")) ||
                second.statusText().contains(QLatin1String("as it was computed")));
        QVERIFY(!second.openStoredResult(999999));
        // What is on screen as a PDF: the plot, the table, the recording with its hash and the result.
        const QString pdf = m_dir.filePath(QStringLiteral("allan-report.pdf"));
        QVERIFY2(second.writeReport(pdf), qPrintable(second.statusText()));
        const QString text = test::pdfText(pdf);
        QVERIFY2(text.contains(QStringLiteral("Allan deviation Recording %1 of").arg(recording)), qPrintable(text.left(400)));
        // A table cell may wrap, and pdftotext then interleaves it with its neighbours: its value, whole.
        const QString value = second.coefficientTable()->item(0, 1)->text().section(QLatin1Char(' '), 0, 0);
        QVERIFY2(value.size() > 3 && text.contains(value), qPrintable(value));
        QVERIFY(text.contains(QStringLiteral("Content hash (SHA-256)")));
        QVERIFY(text.contains(b[0].label));
        QCOMPARE(test::runTool(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf}).out.trimmed().count(QLatin1Char('\n')), 1);
        QVERIFY(!second.writeReport(m_dir.filePath(QStringLiteral("no-such-folder/r.pdf"))));
        QVERIFY(second.statusText().startsWith(QStringLiteral("No report: ")));

        // A CSV file is not the lab's data: nothing is saved for it.
        ui::AllanView csv;
        QVERIFY(csv.openRecording(m_recording));
        csv.setSelectedChannels({QStringLiteral("acc_y")});
        QSignalSpy csvDone(&csv, &ui::AllanView::computed);
        csv.compute();
        QVERIFY(csvDone.wait(120000));
        QCOMPARE(csv.lastSavedResult(), qint64(0));
    }

    void unitsAreWrittenAsPeopleWriteThem()
    {
        QCOMPARE(ui::displayUnit(QStringLiteral("m/s^2/sqrt(Hz)")), QStringLiteral("m/s²/√Hz"));
        QCOMPARE(ui::displayUnit(QStringLiteral("deg/h/sqrt(h)")), QStringLiteral("°/h/√h"));
        QCOMPARE(ui::displayUnit(QStringLiteral("ug")), QStringLiteral("µg"));
        QCOMPARE(ui::formatWithUnit(1.5e-3, 2e-5, QStringLiteral("deg/h")), QStringLiteral("0.0015 ± 2e-05 °/h"));
    }
};

QTEST_MAIN(TestAllanView)
#include "tst_allanview.moc"
