// The plan of a campaign edited in the GUI before its steps start: the step editor's form and
// table (durations as people write them, a sweep's duration following its law, rows added,
// removed, moved, what is wrong listed and OK held back) and the Campaign tab's plan row (a step's
// parameters stored, a step added, removed and moved; a started step changes no more).
#include "lab/LabDatabase.h"
#include "procedure/Campaign.h"
#include "procedure/CampaignPage.h"
#include "procedure/CampaignTimeline.h"
#include "procedure/CampaignTemplate.h"
#include "procedure/PlanEditBar.h"
#include "procedure/StepEditorDialog.h"
#include "store/Keywords.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace imulab;
using store::StepKind;

namespace {

QPushButton *okOf(const QDialog &d) { return d.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok); }

int column(const QTableWidget &t, const QString &header)
{
    for (int c = 0; c < t.columnCount(); ++c)
        if (t.horizontalHeaderItem(c)->text() == header)
            return c;
    return -1;
}

int firstRowOfKind(const QTableWidget &t, const QString &kind)
{
    for (int r = 0; r < t.rowCount(); ++r)
        if (qobject_cast<QComboBox *>(t.cellWidget(r, column(t, QStringLiteral("Kind"))))->currentText() == kind)
            return r;
    return -1;
}

QStringList kinds(const procedure::Campaign &c)
{
    QStringList out;
    for (const auto &s : c.steps())
        out << store::keyword(s.kind);
    return out;
}

} // namespace

class TestStepEditor : public QObject
{
    Q_OBJECT
    QTemporaryDir m_dir;

private Q_SLOTS:
    void initTestCase() { QSettings().clear(); }

    void durationsAreTypedAsPeopleWriteThemAndAMistakeHoldsOk()
    {
        ui::StepEditorDialog d(1, StepKind::SixPosition, procedure::defaultParameters(StepKind::SixPosition), QStringLiteral("paper"));
        QCOMPARE(d.findChild<QLineEdit *>(QStringLiteral("param_dwell_s"))->text(), QStringLiteral("20 min"));
        QVERIFY(d.problems().isEmpty());
        QVERIFY(okOf(d)->isEnabled());
        QVERIFY(d.setFieldText(QStringLiteral("dwell_s"), QStringLiteral("1 h 30 s")));
        QCOMPARE(d.parameters().value(QStringLiteral("dwell_s")).toDouble(), 3630.0);
        QVERIFY(d.findChild<QLabel *>(QStringLiteral("stepEditorPlanned"))->text().contains(QStringLiteral("6 h")));
        QVERIFY(d.setFieldText(QStringLiteral("dwell_s"), QStringLiteral("twenty")));
        QVERIFY(!okOf(d)->isEnabled());
        QVERIFY2(d.findChild<QLabel *>(QStringLiteral("stepEditorProblems"))->text().contains(QStringLiteral("not 'twenty'")),
                 qPrintable(d.problems().join(QLatin1Char('\n'))));
        QVERIFY(d.setFieldText(QStringLiteral("faces"), QStringLiteral("+x, -x, +y, -y, +z")));
        QVERIFY(d.problems().join(QLatin1Char(' ')).contains(QStringLiteral("six faces")));
        d.resetToDefaults();
        QVERIFY(d.problems().isEmpty());
        QCOMPARE(d.parameters(), procedure::defaultParameters(StepKind::SixPosition));
    }

    void theVerdictsCriteriaAreEditedOneByOne()
    {
        ui::StepEditorDialog d(8, StepKind::Comparison, procedure::defaultParameters(StepKind::Comparison), QStringLiteral("paper"));
        QVERIFY(d.problems().isEmpty());
        QCOMPARE(d.parameters(), procedure::defaultParameters(StepKind::Comparison)); // nothing lost on the way
        QVERIFY(d.setFieldText(QStringLiteral("criteria_bias_spread_ratio"), QStringLiteral("5")));
        QCOMPARE(d.parameters().value(QStringLiteral("criteria")).toObject().value(QStringLiteral("bias_spread_ratio")).toDouble(), 5.0);
        QVERIFY(d.problems().isEmpty());
        QVERIFY(d.setFieldText(QStringLiteral("criteria_region_change"), QStringLiteral("-1")));
        QVERIFY2(d.problems().join(QLatin1Char(' ')).contains(QStringLiteral("region_change")), qPrintable(d.problems().join(QLatin1Char(' '))));
        QVERIFY(!okOf(d)->isEnabled());
    }

    void theFaceAndTheMappingAreChosenNotTyped()
    {
        ui::StepEditorDialog s(2, StepKind::StaticAllan, procedure::defaultParameters(StepKind::StaticAllan), QStringLiteral("paper"));
        QVERIFY(s.setFieldText(QStringLiteral("face"), QStringLiteral("-z")));
        QVERIFY(!s.setFieldText(QStringLiteral("face"), QStringLiteral("up"))); // not among the choices
        QCOMPARE(s.parameters().value(QStringLiteral("face")).toString(), QStringLiteral("-z"));
        QCOMPARE(s.parameters().value(QStringLiteral("duration_s")).toDouble(), 43200.0);
        ui::StepEditorDialog v(4, StepKind::Vibration, procedure::defaultParameters(StepKind::Vibration), QStringLiteral("paper"));
        v.findChild<QComboBox *>(QStringLiteral("param_axis_mapping_x"))->setCurrentText(QStringLiteral("-y"));
        QCOMPARE(v.parameters().value(QStringLiteral("axis_mapping")).toObject().value(QStringLiteral("x")).toString(), QStringLiteral("-y"));
        QCOMPARE(v.table()->rowCount(), 9);
        QVERIFY(v.problems().isEmpty());
    }

    void aSweepsDurationFollowsItsRateAndRowsComeAndGo()
    {
        const QJsonObject plan = procedure::defaultParameters(StepKind::SignalTests);
        ui::StepEditorDialog d(3, StepKind::SignalTests, plan, QStringLiteral("paper"));
        QTableWidget *t = d.table();
        QVERIFY(t);
        QCOMPARE(t->rowCount(), int(plan.value(QStringLiteral("runs")).toArray().size()));
        const int sweep = firstRowOfKind(*t, QStringLiteral("sweep"));
        QVERIFY(sweep >= 0);
        const int rate = column(*t, QStringLiteral("Sweep rate (Hz/s)")), duration = column(*t, QStringLiteral("Duration"));
        QCOMPARE(t->item(sweep, duration)->text(), QStringLiteral("10 s"));
        QCOMPARE(t->item(sweep, rate)->text(), QLocale().toString(0.5)); // a rate, not a duration
        QVERIFY(!(t->item(sweep, duration)->flags() & Qt::ItemIsEditable)); // it follows the law
        t->item(sweep, rate)->setText(QStringLiteral("1"));
        QCOMPARE(t->item(sweep, duration)->text(), QStringLiteral("5 s"));
        QVERIFY2(d.problems().isEmpty(), qPrintable(d.problems().join(QLatin1Char('\n'))));
        QCOMPARE(d.parameters().value(QStringLiteral("runs")).toArray().at(sweep).toObject().value(QStringLiteral("duration_s")).toDouble(), 5.0);

        // A sine run too short to tell its stability, then a copy with a name of its own.
        const int sine = firstRowOfKind(*t, QStringLiteral("sine"));
        t->item(sine, duration)->setText(QStringLiteral("1 s"));
        QVERIFY(!okOf(d)->isEnabled());
        t->item(sine, duration)->setText(QStringLiteral("30 s"));
        QVERIFY(okOf(d)->isEnabled());
        const int before = t->rowCount();
        t->selectRow(sine);
        d.addRow();
        QCOMPARE(t->rowCount(), before + 1);
        const QJsonArray runs = d.parameters().value(QStringLiteral("runs")).toArray();
        QCOMPARE(runs.at(sine + 1).toObject().value(QStringLiteral("name")).toString(),
                 runs.at(sine).toObject().value(QStringLiteral("name")).toString() + QStringLiteral(" (2)"));
        QVERIFY(d.problems().isEmpty());
        d.moveSelectedRow(1);
        QCOMPARE(t->currentRow(), sine + 2);
        d.removeSelectedRow();
        QCOMPARE(t->rowCount(), before);

        // A sine made a sweep gets a sweep's cells, and its duration from the law.
        qobject_cast<QComboBox *>(t->cellWidget(sine, column(*t, QStringLiteral("Kind"))))->setCurrentText(QStringLiteral("sweep"));
        QTRY_COMPARE(t->item(sine, duration)->text(), QStringLiteral("10 s"));
        const QJsonObject made = d.parameters().value(QStringLiteral("runs")).toArray().at(sine).toObject();
        QCOMPARE(made.value(QStringLiteral("f1_hz")).toDouble(), 5.0);
        QVERIFY(!made.contains(QStringLiteral("frequency_hz")));
        QVERIFY(d.problems().isEmpty());
    }

    void theCampaignTabsPlanRowEditsOnlyStepsNotStarted()
    {
        ui::LabDatabase db;
        QVERIFY(db.open(m_dir.filePath(QStringLiteral("plan.sqlite"))));
        ui::CampaignPage page(&db);
        const auto session = page.createCampaign(QStringLiteral("PLAN-1"), QStringLiteral("quick"));
        QVERIFY(session);
        ui::PlanEditBar *bar = page.planEditor();
        QVERIFY(bar);
        QStringList problems;
        connect(bar, &ui::PlanEditBar::problem, this, [&](const QString &m) { problems << m; });
        bar->setParameterEditor([](const store::Step &s, const QString &templateName) -> std::optional<QJsonObject> {
            if (templateName != QLatin1String("quick"))
                return std::nullopt;
            QJsonObject p = s.parameters;
            p.insert(QStringLiteral("duration_s"), 7200.0);
            return p;
        });
        QVERIFY(bar->editParameters(2));
        QCOMPARE(page.campaign()->step(2)->parameters.value(QStringLiteral("duration_s")).toDouble(), 7200.0);
        QVERIFY(page.lastMessage().contains(QStringLiteral("2 h 1 min")));

        bar->setKindPicker([] { return std::optional(StepKind::StaticAllanAfter); });
        QVERIFY(bar->addAfter(6));
        QCOMPARE(kinds(*page.campaign()),
                 (QStringList{"six_position", "static_allan", "signal_tests", "vibration", "six_position_after",
                              "static_allan_after", "static_allan_after", "signal_tests_after", "comparison"}));
        QVERIFY(bar->move(7, 1));
        QCOMPARE(store::keyword(page.campaign()->step(8)->kind), QStringLiteral("static_allan_after"));
        QCOMPARE(page.timeline()->selectedPosition(), 8);
        QVERIFY(bar->remove(8));
        QCOMPARE(page.campaign()->steps().size(), std::size_t(8));
        QVERIFY(problems.isEmpty());

        // Once step 1 has started, it stays as it ran; the buttons say so before a click does.
        QString error;
        auto c = procedure::Campaign::open(*db.connection(), *session, QStringLiteral("t"), &error);
        QVERIFY2(c && c->start(1, {}, &error), qPrintable(error));
        page.reload();
        page.timeline()->selectRow(0);
        QVERIFY(!page.findChild<QPushButton *>(QStringLiteral("campaignEditStep"))->isEnabled());
        QVERIFY(!page.findChild<QPushButton *>(QStringLiteral("campaignRemoveStep"))->isEnabled());
        QVERIFY(!bar->remove(1));
        QCOMPARE(problems.size(), 1);
        QVERIFY2(problems.first().contains(QStringLiteral("started")), qPrintable(problems.first()));
        page.timeline()->selectRow(2);
        QVERIFY(page.findChild<QPushButton *>(QStringLiteral("campaignEditStep"))->isEnabled());
    }
};

QTEST_MAIN(TestStepEditor)
#include "tst_stepeditor.moc"
