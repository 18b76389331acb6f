// The vibration schedule as MIL-STD-810's interruption rules make it: only time at full level is
// credited; an undertest resumes where it stopped, over as many runs and days as it takes; an
// overtest or a DUT failure stops everything until a decision; events out of order are refused;
// the log is append-only and a correction replaces the event it names. Times exact to the second.
#include "procedure/vibration/Schedule.h"

#include <QJsonArray>
#include <QTest>

using namespace imulab::procedure::vibration;

namespace {

const QDateTime kT0 = QDateTime(QDate(2026, 12, 21), QTime(8, 0), Qt::UTC);

/// An event `seconds` after 08:00 UTC on 21 December 2026.
Event at(double seconds, EventType type, Axis axis = Axis::X, SectionKind section = SectionKind::Functional1)
{
    Event e;
    e.utc = kT0.addMSecs(qint64(seconds * 1000));
    e.type = type;
    e.axis = axis;
    e.section = section;
    e.operatorName = QStringLiteral("tech");
    return e;
}

Event aborted(double seconds, Reason reason, std::optional<double> levelDb = {}, SectionKind section = SectionKind::Endurance)
{
    Event e = at(seconds, EventType::Abort, Axis::X, section);
    e.reason = reason;
    e.levelDb = levelDb;
    return e;
}

Event decided(double seconds, const char *text, SectionKind section = SectionKind::Endurance)
{
    Event e = at(seconds, EventType::Decision, Axis::X, section);
    e.text = QLatin1String(text);
    return e;
}

/// Appends `e` as the store would: refused events are not stored.
QString add(const Plan &plan, std::vector<Event> &log, Event e)
{
    const QString why = refuse(plan, log, e);
    if (why.isEmpty()) {
        e.id = qint64(log.size()) + 1;
        log.push_back(e);
    }
    return why;
}

constexpr double kH = 3600, kMin = 60;

} // namespace

class TestVibrationSchedule : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void thePapersPlanIsEighteenHoursInItsOrder()
    {
        const Plan p = Plan::paper();
        QCOMPARE(p.sections.size(), std::size_t(9));
        QCOMPARE(p.plannedSeconds(), 18 * kH);
        QCOMPARE(p.sections[0].kind, SectionKind::Functional1);
        QCOMPARE(p.sections[1].plannedSeconds, 5 * kH);
        QCOMPARE(p.sections[8].axis, Axis::Z);
        QString error;
        const auto back = Plan::fromJson(p.toJson(), &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->plannedSeconds(), p.plannedSeconds());
        QCOMPARE(back->sections[4].axis, Axis::Y);
        QJsonObject twice = p.toJson();
        QJsonArray list = twice.value(QStringLiteral("sections")).toArray();
        list.append(list.first());
        twice[QStringLiteral("sections")] = list;
        QVERIFY(!Plan::fromJson(twice, &error));
        QVERIFY2(error.contains(QStringLiteral("twice")), qPrintable(error));
    }

    void aPauseIsNotCredited()
    {
        const Plan plan = Plan::paper();
        std::vector<Event> log;
        QCOMPARE(add(plan, log, at(0, EventType::Start)), QString());
        QCOMPARE(add(plan, log, at(10 * kMin, EventType::Pause)), QString());
        QVERIFY(!add(plan, log, at(11 * kMin, EventType::Pause)).isEmpty()); // paused already
        QCOMPARE(add(plan, log, at(15 * kMin, EventType::Resume)), QString());
        auto s = replay(plan, log, kT0.addSecs(20 * 60));
        QCOMPARE(s.sections[0].status, SectionStatus::Running);
        QCOMPARE(s.sections[0].creditedSeconds, 15 * kMin); // 10 before the pause, 5 since
        QCOMPARE(s.currentRunSeconds, 20 * kMin);
        QCOMPARE(s.current, std::optional<int>(0));
        QCOMPARE(s.remainingSeconds, 18 * kH - 15 * kMin);
        QCOMPARE(*s.eta, kT0.addSecs(20 * 60).addSecs(qint64(18 * kH - 15 * kMin)));
        QCOMPARE(add(plan, log, at(35 * kMin, EventType::Complete)), QString());
        s = replay(plan, log, kT0.addSecs(3600));
        QCOMPARE(s.sections[0].status, SectionStatus::Complete);
        QCOMPARE(s.sections[0].creditedSeconds, 30 * kMin);
        QVERIFY(!s.current);
        QVERIFY2(s.warnings.isEmpty(), qPrintable(s.warnings.join(QLatin1Char('\n'))));
    }

    void onlyFullLevelIsCredited()
    {
        // The controller's ramp −12, −6, −3 dB, then 0 dB; a drop to −3 dB for 2 min later on.
        const Plan plan = Plan::paper();
        std::vector<Event> log;
        Event start = at(0, EventType::Start);
        start.levelDb = -12;
        QCOMPARE(add(plan, log, start), QString());
        for (auto [t, db] : {std::pair{30.0, -6.0}, {60.0, -3.0}, {90.0, 0.0}, {600.0, -3.0}, {720.0, 0.0}}) {
            Event e = at(t, EventType::Level);
            e.levelDb = db;
            QCOMPARE(add(plan, log, e), QString());
        }
        QVERIFY(!add(plan, log, at(800, EventType::Level)).isEmpty()); // a level needs its dB
        const auto s = replay(plan, log, kT0.addSecs(1000));
        QCOMPARE(s.sections[0].creditedSeconds, (600 - 90) + (1000 - 720.0));
    }

    void anUndertestResumesWhereItStoppedOverTwoDays()
    {
        const Plan plan = Plan::paper();
        std::vector<Event> log;
        QCOMPARE(add(plan, log, at(0, EventType::Start)), QString());
        QCOMPARE(add(plan, log, at(30 * kMin, EventType::Complete)), QString());
        QCOMPARE(add(plan, log, at(40 * kMin, EventType::Start, Axis::X, SectionKind::Endurance)), QString());
        // The amplifier trips after 2 h 13 min 7 s: an undertest.
        QCOMPARE(add(plan, log, aborted(40 * kMin + 2 * kH + 13 * kMin + 7, Reason::Interlock)), QString());
        auto s = replay(plan, log, kT0.addSecs(12 * 3600));
        QCOMPARE(s.sections[1].status, SectionStatus::Interrupted);
        QCOMPARE(s.sections[1].creditedSeconds, 2 * kH + 13 * kMin + 7);
        QCOMPARE(s.sections[1].interruptions, 1);
        QVERIFY(!s.pendingDecision);
        QVERIFY(!add(plan, log, at(13 * kH, EventType::Resume, Axis::X, SectionKind::Endurance)).isEmpty()); // a new run, not a resume
        // The next morning, a new run of the same section goes on from the credited time.
        const double nextDay = 24 * kH;
        QCOMPARE(add(plan, log, at(nextDay, EventType::Start, Axis::X, SectionKind::Endurance)), QString());
        const double rest = 5 * kH - (2 * kH + 13 * kMin + 7);
        s = replay(plan, log, kT0.addSecs(qint64(nextDay + 3600)));
        QCOMPARE(s.sections[1].runs, 2);
        QCOMPARE(s.sections[1].creditedSeconds, 2 * kH + 13 * kMin + 7 + kH);
        QCOMPARE(s.sections[1].remainingSeconds(), rest - kH);
        QCOMPARE(add(plan, log, at(nextDay + rest, EventType::Complete, Axis::X, SectionKind::Endurance)), QString());
        s = replay(plan, log, kT0.addSecs(qint64(nextDay + rest + 60)));
        QCOMPARE(s.sections[1].status, SectionStatus::Complete);
        QCOMPARE(s.sections[1].creditedSeconds, 5 * kH);
        QCOMPARE(s.creditedSeconds, 5 * kH + 30 * kMin);
        QVERIFY2(s.warnings.isEmpty(), qPrintable(s.warnings.join(QLatin1Char('\n'))));
    }

    void anOvertestStopsEverythingUntilADecision()
    {
        const Plan plan = Plan::paper();
        std::vector<Event> log;
        QCOMPARE(add(plan, log, at(0, EventType::Start)), QString());
        QCOMPARE(add(plan, log, at(30 * kMin, EventType::Complete)), QString());
        QCOMPARE(add(plan, log, at(kH, EventType::Start, Axis::X, SectionKind::Endurance)), QString());
        QCOMPARE(add(plan, log, aborted(2 * kH, Reason::AbortLimit, 6.4)), QString()); // 6.4 dB over the profile at a line
        auto s = replay(plan, log, kT0.addSecs(3 * 3600));
        QCOMPARE(s.sections[1].status, SectionStatus::AwaitingDecision);
        QCOMPARE(s.pendingDecision, std::optional<int>(1));
        QCOMPARE(s.sections[1].creditedSeconds, kH);
        QVERIFY(s.warnings.join(QLatin1Char(' ')).contains(QStringLiteral("decision")));
        // Nothing may start, not even another section; a decision must say what it decides.
        const QString why = add(plan, log, at(3 * kH, EventType::Start, Axis::X, SectionKind::Endurance));
        QVERIFY2(why.contains(QStringLiteral("waits for a decision")), qPrintable(why));
        QVERIFY(!add(plan, log, at(3 * kH, EventType::Start, Axis::Y)).isEmpty());
        QVERIFY(!add(plan, log, decided(3 * kH, "looks fine")).isEmpty());
        QVERIFY(!add(plan, log, decided(3 * kH, "continue", SectionKind::Functional2)).isEmpty()); // not that one
        QCOMPARE(add(plan, log, decided(3 * kH, "continue: unit inspected, no damage; control accelerometer re-glued")), QString());
        s = replay(plan, log, kT0.addSecs(3 * 3600 + 60));
        QCOMPARE(s.sections[1].status, SectionStatus::Interrupted);
        QVERIFY(!s.pendingDecision);
        QCOMPARE(add(plan, log, at(4 * kH, EventType::Start, Axis::X, SectionKind::Endurance)), QString());
        QCOMPARE(replay(plan, log, kT0.addSecs(5 * 3600)).sections[1].creditedSeconds, 2 * kH);
    }

    void aRepeatStartsTheSectionOverAndANewUnitStopsTheSchedule()
    {
        const Plan plan = Plan::paper();
        std::vector<Event> log;
        QCOMPARE(add(plan, log, at(0, EventType::Start)), QString());
        Event failure = at(10 * kMin, EventType::DutFailure);
        failure.text = QStringLiteral("gyro z stuck at full scale");
        QCOMPARE(add(plan, log, failure), QString());
        QCOMPARE(replay(plan, log, kT0.addSecs(900)).sections[0].status, SectionStatus::AwaitingDecision);
        QCOMPARE(add(plan, log, decided(20 * kMin, "repeat after a power cycle", SectionKind::Functional1)), QString());
        auto s = replay(plan, log, kT0.addSecs(1500));
        QCOMPARE(s.sections[0].status, SectionStatus::Pending);
        QCOMPARE(s.sections[0].creditedSeconds, 0.0);
        QCOMPARE(add(plan, log, at(25 * kMin, EventType::Start)), QString());
        QCOMPARE(add(plan, log, aborted(30 * kMin, Reason::GrmsLimit, std::nullopt, SectionKind::Functional1)), QString());
        QCOMPARE(add(plan, log, decided(40 * kMin, "new-unit: bias jumped 40 mg", SectionKind::Functional1)), QString());
        s = replay(plan, log, kT0.addSecs(3600));
        QVERIFY(s.stopped);
        QVERIFY(!s.eta);
        const QString why = add(plan, log, at(kH, EventType::Start, Axis::X, SectionKind::Functional1));
        QVERIFY2(why.contains(QStringLiteral("new unit")), qPrintable(why));
        QCOMPARE(add(plan, log, at(kH, EventType::Note)), QString()); // notes still go in
    }

    void eventsOutOfOrderAreRefused()
    {
        const Plan plan = Plan::paper();
        std::vector<Event> log;
        QCOMPARE(add(plan, log, at(100, EventType::Start)), QString());
        const QString early = add(plan, log, at(50, EventType::Pause));
        QVERIFY2(early.contains(QStringLiteral("earlier than the last one")), qPrintable(early));
        const QString two = add(plan, log, at(200, EventType::Start, Axis::Y));
        QVERIFY2(two.contains(QStringLiteral("is running")), qPrintable(two));
        QVERIFY(!add(plan, log, at(200, EventType::Complete, Axis::Y)).isEmpty()); // no run there
        QVERIFY(!add(plan, log, at(200, EventType::Resume)).isEmpty());            // not paused
        Plan small;
        small.sections = {{Axis::Z, SectionKind::Endurance, 60, {}}};
        QVERIFY(refuse(small, {}, at(0, EventType::Start)).contains(QStringLiteral("no section x functional-1")));
    }

    void theOrderIsWarnedAboutAndCreditBeyondThePlanToo()
    {
        Plan plan = Plan::uniform(60, 300);
        std::vector<Event> log;
        QCOMPARE(add(plan, log, at(0, EventType::Start, Axis::X, SectionKind::Endurance)), QString()); // before functional-1
        QCOMPARE(add(plan, log, at(400, EventType::Complete, Axis::X, SectionKind::Endurance)), QString());
        const auto s = replay(plan, log, kT0.addSecs(500));
        const QString w = s.warnings.join(QLatin1Char('\n'));
        QVERIFY2(w.contains(QStringLiteral("before x functional-1 was complete")), qPrintable(w));
        QVERIFY2(w.contains(QStringLiteral("beyond its plan")), qPrintable(w));
        QCOMPARE(s.sections[1].status, SectionStatus::Complete);
        QCOMPARE(s.creditedSeconds, 300.0); // overall, a section counts up to its plan
    }

    void aCorrectionReplacesTheEventItNames()
    {
        const Plan plan = Plan::paper();
        std::vector<Event> log;
        QCOMPARE(add(plan, log, at(0, EventType::Start)), QString());
        QCOMPARE(add(plan, log, at(20 * kMin, EventType::Pause)), QString()); // id 2: logged 5 min late
        Event fix = at(15 * kMin, EventType::Pause);
        fix.corrects = 2;
        fix.text = QStringLiteral("the pause was at 08:15, not 08:20");
        QCOMPARE(add(plan, log, fix), QString());
        QCOMPARE(log.size(), std::size_t(3)); // nothing is removed
        QCOMPARE(replay(plan, log, kT0.addSecs(3600)).sections[0].creditedSeconds, 15 * kMin);
        Event nothing = at(16 * kMin, EventType::Note);
        nothing.corrects = 99;
        QVERIFY(refuse(plan, log, nothing).contains(QStringLiteral("no event 99")));
    }

    void theAxisMappingDefaultsToTheSameAxisAndIsChecked()
    {
        QJsonObject o = Plan::paper().toJson();
        o.remove(QStringLiteral("axis_mapping"));
        QString error;
        auto p = Plan::fromJson(o, &error);
        QVERIFY2(p, qPrintable(error));
        QCOMPARE(p->axisMapping.value(QStringLiteral("y")).toString(), QStringLiteral("+y"));
        o.insert(QStringLiteral("axis_mapping"), QJsonObject{{QStringLiteral("x"), QStringLiteral("-z")}, {QStringLiteral("z"), QStringLiteral("+x")}});
        p = Plan::fromJson(o, &error);
        QVERIFY2(p, qPrintable(error));
        QCOMPARE(p->axisMapping.value(QStringLiteral("x")).toString(), QStringLiteral("-z"));
        QCOMPARE(p->axisMapping.value(QStringLiteral("y")).toString(), QStringLiteral("+y"));
        o.insert(QStringLiteral("axis_mapping"), QJsonObject{{QStringLiteral("x"), QStringLiteral("sideways")}});
        QVERIFY(!Plan::fromJson(o, &error));
        QVERIFY2(error.contains(QStringLiteral("sideways")), qPrintable(error));
    }

    void perAxisProgressSumsItsSections()
    {
        const Plan plan = Plan::uniform(60, 300);
        std::vector<Event> log;
        QVERIFY(add(plan, log, at(0, EventType::Start)).isEmpty());
        QVERIFY(add(plan, log, at(60, EventType::Complete)).isEmpty());
        QVERIFY(add(plan, log, at(70, EventType::Start, Axis::X, SectionKind::Endurance)).isEmpty());
        const ScheduleState s = replay(plan, log, kT0.addSecs(170));
        QCOMPARE(s.axes.size(), std::size_t(3));
        QCOMPARE(s.axes[0].creditedSeconds, 160.0);
        QCOMPARE(s.axes[0].remainingSeconds, 420.0 - 160.0);
        QCOMPARE(s.axes[1].creditedSeconds, 0.0);
        QCOMPARE(s.axes[2].plannedSeconds, 420.0);
    }

    void namesParseBack()
    {
        for (auto t : {EventType::Start, EventType::DutFailure, EventType::Decision})
            QCOMPARE(parseEventType(eventTypeName(t)), std::optional<EventType>(t));
        for (auto r : {Reason::Operator, Reason::ControlLoss, Reason::DisplacementLimit, Reason::PowerLoss, Reason::Other})
            QCOMPARE(parseReason(reasonName(r)), std::optional<Reason>(r));
        QCOMPARE(parseSection(QStringLiteral("functional-2")), std::optional<SectionKind>(SectionKind::Functional2));
        QVERIFY(!parseReason(QStringLiteral("gremlins")));
        QVERIFY(!parseAxis(QStringLiteral("w")));
        QCOMPARE(parseDecision(QStringLiteral("Repeat: re-fixtured")), std::optional<Decision>(Decision::Repeat));
        Event e;
        e.reason = Reason::AbortLimit;
        e.levelDb = -6.2; // below the profile: the level fell, an undertest
        QVERIFY(!isOvertest(e));
        e.levelDb = 3.5;
        QVERIFY(isOvertest(e));
        e.reason = Reason::PowerLoss;
        QVERIFY(!isOvertest(e));
    }
};

QTEST_GUILESS_MAIN(TestVibrationSchedule)
#include "tst_vibrationschedule.moc"
