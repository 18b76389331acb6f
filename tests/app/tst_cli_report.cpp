// imulab-cli report, as the real binary, read back with poppler's tools: a virtual campaign's report
// carries the unit serial, the Table 6 figures as stored, the verdict and every recording's hash,
// opens without errors, has the pages the store recorded, draws its plots as vectors (no image in
// the file), and is recorded as issued (--verify); a campaign with steps missing says what is
// missing; Letter paper; wrong command lines refused.
#include "TestSupport.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using Run = imulab::test::CliRun;

class TestCliReport : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

    [[nodiscard]] QString lab() const { return m_dir.filePath(QStringLiteral("lab.sqlite")); }
    Run cli(QStringList args)
    {
        QProcessEnvironment env;
        env.insert(QStringLiteral("XDG_DATA_HOME"), m_dir.filePath(QStringLiteral("home")));
        args << QStringLiteral("--db") << lab();
        return imulab::test::runCli(args, env);
    }
    static Run tool(const QString &name, const QStringList &args) { return imulab::test::runTool(name, args); }
    static QString text(const QString &pdf)
    {
        const QString t = imulab::test::pdfText(pdf);
        if (t.isEmpty())
            qFatal("no text from %s", qPrintable(pdf));
        return t;
    }
    QString campaign(const QString &serial, bool run, const QStringList &skips = {})
    {
        Run r = cli({"campaign", "new", "--unit", serial, "--template", "quick"});
        if (r.code != 0)
            qFatal("%s", qPrintable(r.err));
        const QString id = r.lastLine();
        for (const auto &step : skips)
            if (cli({"campaign", "step", id, step, "skip", "--reason", "the fixture was needed elsewhere"}).code != 0)
                qFatal("skip %s failed", qPrintable(step));
        if (run) {
            r = cli({"campaign", "run", id, "--sim", "paper", "--seed", "4", "--time-factor", "0"});
            if (r.code != 0)
                qFatal("%s", qPrintable(r.err));
        }
        return id;
    }

private Q_SLOTS:
    void aVirtualCampaignsReportCarriesItsEvidence()
    {
        const QString id = campaign(QStringLiteral("AIS-0042"), true);
        const QString pdf = m_dir.filePath(QStringLiteral("report.pdf"));
        const Run made = cli({"report", "--session", id, "-o", pdf, "--lab", "Vibration lab", "--bench", "B2"});
        QVERIFY2(made.code == 0, qPrintable(made.err));
        // It opens without errors, and has the pages the command said and the store recorded.
        const Run info = tool(QStringLiteral("pdfinfo"), {pdf});
        QVERIFY2(info.code == 0 && info.err.isEmpty(), qPrintable(info.err));
        const auto pages = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info.out);
        QVERIFY(pages.hasMatch());
        const int n = pages.captured(1).toInt();
        QVERIFY2(n >= 10, qPrintable(info.out));
        QVERIFY2(made.err.contains(QStringLiteral(": %1 pages, SHA-256 ").arg(n)), qPrintable(made.err));
        QVERIFY(info.out.contains(QStringLiteral("595 x 842 pts (A4)")));
        // Vector plots: the file holds no image at all (pdfimages lists its two header lines only).
        const Run images = tool(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf});
        QCOMPARE(images.code, 0);
        QCOMPARE(images.out.trimmed().split(QLatin1Char('\n')).size(), 2);

        // Every font is embedded.
        const Run fonts = tool(QStringLiteral("pdffonts"), {pdf});
        QVERIFY(fonts.code == 0 && fonts.out.count(QLatin1Char('\n')) >= 3);
        for (const auto &line : fonts.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts).mid(2)) {
            const QStringList columns = line.simplified().split(QLatin1Char(' ')); // ... emb sub uni object ID
            QVERIFY2(columns.size() >= 6 && columns[columns.size() - 5] == QLatin1String("yes"), qPrintable(line));
        }

        const QString t = text(pdf);
        // Each sine run's first cycles with its stored fit, and the sweeps against frequency.
        QVERIFY(t.contains(QStringLiteral("sine x 0.3 g 6 Hz: the first cycles and the fit")));
        QVERIFY(t.contains(QStringLiteral("recorded before")) && t.contains(QStringLiteral("fit after")));
        QVERIFY(t.contains(QStringLiteral("Unit serial AIS-0042")));
        QVERIFY(t.contains(QStringLiteral("Vibration lab")));
        // Text as written: no ligature glyph stands for "fi" (a reader searches and copies it).
        QVERIFY(t.contains(QStringLiteral("Qualification of a MEMS")));
        QVERIFY(t.contains(QStringLiteral("page 1 of %1").arg(n)) && t.contains(QStringLiteral("page %1 of %1").arg(n)));
        // The verdict and the Table 6 figures, as the stored comparison has them.
        const QJsonObject o = QJsonDocument::fromJson(cli({"compare", "--session", id}).out.toUtf8()).object();
        const QString verdict = o.value(QStringLiteral("verdict")).toString();
        QVERIFY(verdict.startsWith(QLatin1String("degraded")));
        QVERIFY2(t.contains(QStringLiteral("Verdict: ") + verdict.simplified()), qPrintable(verdict));
        const QJsonObject cal = o.value(QStringLiteral("calibration")).toObject();
        const auto mg = [](const QJsonValue &v) { return QString::number(v.toDouble() / 9.80665e-3, 'f', 3); };
        const auto pc = [](const QJsonValue &v) { return QString::number(v.toDouble() * 100, 'f', 3); };
        for (const auto &v : cal.value(QStringLiteral("axes")).toArray()) {
            const QJsonObject a = v.toObject();
            const QString row = QStringLiteral("%1 %2 %3 %4").arg(a.value(QStringLiteral("axis")).toString(), mg(a.value(QStringLiteral("bias_before"))),
                                                                 mg(a.value(QStringLiteral("bias_after"))), mg(a.value(QStringLiteral("bias_change"))));
            QVERIFY2(t.contains(row), qPrintable(row));
            // The whole Table 6 row: the bias's 1σ, then S before, after and the change, in %.
            const QString whole = QStringLiteral("%1 %2 %3 %4 %5").arg(row, mg(a.value(QStringLiteral("bias_change_sigma"))),
                                                                      pc(a.value(QStringLiteral("scale_before"))), pc(a.value(QStringLiteral("scale_after"))),
                                                                      pc(a.value(QStringLiteral("scale_change"))));
            QVERIFY2(t.contains(whole), qPrintable(whole));
        }
        const QString spread = QStringLiteral("spread (n − 1) %1 %2").arg(mg(cal.value(QStringLiteral("bias_spread_before"))),
                                                                        mg(cal.value(QStringLiteral("bias_spread_after"))));
        QVERIFY2(t.contains(spread), qPrintable(spread));
        // Every recording of the campaign with its content hash, each whole.
        const QJsonArray recordings = QJsonDocument::fromJson(cli({"recordings", "--session", id, "--format", "json"}).out.toUtf8()).array();
        QVERIFY(recordings.size() >= 20);
        for (const auto &v : recordings) {
            const QString hash = v.toObject().value(QStringLiteral("content_hash")).toString();
            QCOMPARE(hash.size(), 64);
            QVERIFY2(t.contains(hash), qPrintable(hash));
        }
        // Recorded as issued: the file is recognised, a changed copy is not.
        const Run verified = cli({"report", "--verify", pdf});
        QVERIFY2(verified.code == 0 && verified.err.contains(QStringLiteral("is report 1 of session %1").arg(id)), qPrintable(verified.err));
        QFile f(pdf);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray bytes = f.readAll();
        bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 1);
        const QString changed = imulab::test::writeFile(m_dir, QStringLiteral("changed.pdf"), bytes);
        const Run refused = cli({"report", "--verify", changed});
        QCOMPARE(refused.code, 1);
        QVERIFY(refused.err.contains(QLatin1String("is not a report issued")));
    }

    void aCampaignWithStepsMissingSaysWhatIsMissing()
    {
        // Nothing run at all: the report is still made, and names each missing part.
        const QString none = campaign(QStringLiteral("AIS-0043"), false);
        const QString empty = m_dir.filePath(QStringLiteral("empty.pdf"));
        const Run made = cli({"report", "--session", none, "-o", empty});
        QVERIFY2(made.code == 0, qPrintable(made.err));
        const QString t = text(empty);
        QVERIFY(t.contains(QStringLiteral("Verdict: none.")));
        QVERIFY(t.contains(QStringLiteral("Missing: step 1, Six-position test, before, is pending; it stored no result.")));
        QVERIFY(t.contains(QStringLiteral("No recording is linked to this campaign.")));
        // One step skipped, the rest run: the skip and its reason are where its figures would be.
        const QString partial = campaign(QStringLiteral("AIS-0044"), true, {QStringLiteral("6")});
        const QString part = m_dir.filePath(QStringLiteral("partial.pdf"));
        QVERIFY(cli({"report", "--session", partial, "-o", part}).code == 0);
        const QString p = text(part);
        QVERIFY2(p.contains(QStringLiteral("is skipped (the fixture was needed elsewhere); it stored no result.")), qPrintable(p.left(3000)));
        QVERIFY(p.contains(QStringLiteral("Unit serial AIS-0044")));
    }

    void letterPaperAndWrongCommandLines()
    {
        const QString id = campaign(QStringLiteral("AIS-0045"), false);
        const QString pdf = m_dir.filePath(QStringLiteral("letter.pdf"));
        QCOMPARE(cli({"report", "--session", id, "-o", pdf, "--paper", "letter"}).code, 0);
        QVERIFY(tool(QStringLiteral("pdfinfo"), {pdf}).out.contains(QStringLiteral("612 x 792 pts (letter)")));
        QCOMPARE(cli({"report", "-o", pdf}).code, 2);
        QCOMPARE(cli({"report", "--session", id}).code, 2);
        QCOMPARE(cli({"report", "--session", id, "-o", pdf, "--paper", "a5"}).code, 2);
        QCOMPARE(cli({"report", "--session", "999", "-o", pdf}).code, 1);
        // imulab-cli hands `report` to imulab-report beside it; without one it says so.
        const QString lone = m_dir.filePath(QStringLiteral("lone/imulab-cli"));
        QVERIFY(QDir().mkpath(QFileInfo(lone).path()) && QFile::copy(QStringLiteral(IMULAB_CLI_PATH), lone));
        QProcess p;
        p.start(lone, {QStringLiteral("report"), QStringLiteral("--session"), id, QStringLiteral("-o"), pdf, QStringLiteral("--db"), lab()});
        QVERIFY(p.waitForFinished(20000));
        QCOMPARE(p.exitCode(), 1);
        QVERIFY2(QString::fromUtf8(p.readAllStandardError()).contains(QLatin1String("imulab-report, which draws the reports, is not installed")),
                 "the missing helper is named");
        // Never onto the lab database.
        const Run onto = cli({"report", "--session", id, "-o", lab()});
        QVERIFY(onto.code != 0);
        QCOMPARE(cli({"db", "check"}).code, 0);
    }
};

QTEST_GUILESS_MAIN(TestCliReport)
#include "tst_cli_report.moc"
