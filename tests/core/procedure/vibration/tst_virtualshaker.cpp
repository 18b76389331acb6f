// The virtual shaker as a controller's log would have it: section after section at full level, each
// event at its exact moment (credited times exact to the millisecond); an injected undertest aborts at
// the credited time asked and the next run starts after the down time and goes on from there; an
// injected overtest waits for a decision; an operator's pause, level change and abort are obeyed.
#include "procedure/vibration/VirtualShaker.h"

#include <QTest>

using namespace imulab::procedure::vibration;

namespace {

const QDateTime kT0 = QDateTime(QDate(2026, 12, 21), QTime(8, 0), Qt::UTC);

double secondsOf(const Event &e) { return kT0.msecsTo(e.utc) / 1e3; }

/// Lets the shaker log everything it has due (as the tracker would: refused events are a failure).
int runOut(VirtualShaker &shaker, std::vector<Event> &log, int limit = 100)
{
    int n = 0;
    while (auto e = shaker.next(log, kT0)) {
        const QString why = refuse(shaker.plan(), log, *e);
        if (!why.isEmpty())
            qFatal("the shaker's own event was refused: %s", qPrintable(why));
        e->id = qint64(log.size()) + 1;
        log.push_back(*e);
        shaker.logged(*e);
        if (++n == limit)
            break;
    }
    return n;
}

Event operatorEvent(const std::vector<Event> &log, double seconds, EventType type)
{
    Event e;
    e.utc = kT0.addMSecs(qint64(seconds * 1e3));
    e.type = type;
    e.operatorName = QStringLiteral("anna");
    const ScheduleState s = replay(Plan::uniform(60, 300), log, e.utc);
    const int at = s.current.value_or(0);
    e.axis = s.sections[std::size_t(at)].section.axis;
    e.section = s.sections[std::size_t(at)].section.kind;
    e.id = qint64(log.size()) + 1;
    return e;
}

} // namespace

class TestVirtualShaker : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void aPlanRunsSectionAfterSectionCreditedExactly()
    {
        VirtualShaker shaker(Plan::uniform(60, 300), {}, 30);
        std::vector<Event> log;
        QCOMPARE(runOut(shaker, log), 18); // a start and a complete per section
        QCOMPARE(log.front().type, EventType::Start);
        QCOMPARE(log.front().utc, kT0);
        QCOMPARE(log.front().operatorName, VirtualShaker::operatorName());
        QCOMPARE(log[1].type, EventType::Complete);
        QCOMPARE(secondsOf(log[1]), 60.0);
        QCOMPARE(secondsOf(log[2]), 90.0); // the changeover
        QCOMPARE(log[2].section, SectionKind::Endurance);
        QCOMPARE(secondsOf(log.back()), 3 * 420.0 + 8 * 30.0);
        const ScheduleState s = replay(shaker.plan(), log, log.back().utc);
        QCOMPARE(s.remainingSeconds, 0.0);
        QCOMPARE(s.creditedSeconds, 1260.0);
        for (const auto &sec : s.sections) {
            QCOMPARE(sec.status, SectionStatus::Complete);
            QCOMPARE(sec.creditedSeconds, sec.section.plannedSeconds);
        }
        QVERIFY(!shaker.next(log, kT0)); // done
    }

    void anInjectedUndertestResumesAfterItsDownTime()
    {
        Injection cut;
        cut.section = 1; // x endurance
        cut.atCreditedSeconds = 123.456;
        cut.reason = Reason::PowerLoss;
        cut.downSeconds = 600;
        VirtualShaker shaker(Plan::uniform(60, 300), {cut});
        std::vector<Event> log;
        runOut(shaker, log);
        QCOMPARE(log[3].type, EventType::Abort);
        QCOMPARE(log[3].reason, Reason::PowerLoss);
        QCOMPARE(secondsOf(log[3]), 60 + 123.456);
        QCOMPARE(log[4].type, EventType::Start);
        QCOMPARE(secondsOf(log[4]), 60 + 123.456 + 600);
        QCOMPARE(log[5].type, EventType::Complete);
        QCOMPARE(secondsOf(log[5]), 60 + 300 + 600.0);
        const ScheduleState s = replay(shaker.plan(), log, log.back().utc);
        QCOMPARE(s.sections[1].creditedSeconds, 300.0);
        QCOMPARE(s.sections[1].runs, 2);
        QCOMPARE(s.sections[1].interruptions, 1);
        QCOMPARE(s.remainingSeconds, 0.0);
        QCOMPARE(int(log.size()), 20); // the injection fires once
    }

    void anInjectedOvertestWaitsForADecision()
    {
        Injection over;
        over.section = 1;
        over.atCreditedSeconds = 200;
        over.reason = Reason::AbortLimit;
        over.levelDb = 6.4;
        VirtualShaker shaker(Plan::uniform(60, 300), {over});
        std::vector<Event> log;
        runOut(shaker, log);
        QCOMPARE(log.back().type, EventType::Abort);
        QVERIFY(isOvertest(log.back()));
        QVERIFY(!shaker.next(log, kT0)); // nothing runs on
        Event d = operatorEvent(log, 260 + 3600, EventType::Decision);
        d.axis = Axis::X;
        d.section = SectionKind::Endurance;
        d.text = QStringLiteral("continue: table bolts re-torqued, no damage");
        QVERIFY(refuse(shaker.plan(), log, d).isEmpty());
        log.push_back(d);
        runOut(shaker, log);
        const ScheduleState s = replay(shaker.plan(), log, log.back().utc);
        QCOMPARE(s.sections[1].creditedSeconds, 300.0);
        QCOMPARE(s.remainingSeconds, 0.0);
    }

    void theOperatorsPauseLevelAndAbortAreObeyed()
    {
        VirtualShaker shaker(Plan::uniform(60, 300));
        std::vector<Event> log;
        runOut(shaker, log, 3); // x functional-1 done, x endurance started at 60 s
        QCOMPARE(log.back().type, EventType::Start);
        log.push_back(operatorEvent(log, 100, EventType::Pause));
        QVERIFY(!shaker.next(log, kT0)); // paused: the operator resumes
        log.push_back(operatorEvent(log, 400, EventType::Resume));
        Event down = operatorEvent(log, 410, EventType::Level);
        down.levelDb = -6;
        log.push_back(down);
        auto back = shaker.next(log, kT0); // brought back to full level at once
        QVERIFY(back && back->type == EventType::Level && back->levelDb == 0.0 && back->utc == down.utc);
        log.push_back(*back);
        log.back().id = qint64(log.size());
        auto done = shaker.next(log, kT0);
        QVERIFY(done && done->type == EventType::Complete);
        QCOMPARE(secondsOf(*done), 410 + 300 - 40 - 10.0); // 40 s before the pause, 10 s after the resume
        Event stop = operatorEvent(log, 500, EventType::Abort);
        stop.reason = Reason::Operator;
        log.push_back(stop);
        QVERIFY(!shaker.next(log, kT0)); // the operator's abort: the operator starts again
    }
};

QTEST_GUILESS_MAIN(TestVirtualShaker)
#include "tst_virtualshaker.moc"
