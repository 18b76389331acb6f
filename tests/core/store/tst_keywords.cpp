// The statuses and kinds of the lab database: each enum value has the one spelling released files
// hold (and imulab-cli prints), reads back to itself, and a spelling that is none of them is refused
// with a message naming it. The spellings are the ones the schema's CHECK lists allow.
#include "store/Database.h"
#include "store/Keywords.h"
#include "store/Sql.h"

#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <utility>
#include <vector>

using namespace imulab::store;

namespace {

/// Every value with the spelling it must have, written out here rather than taken from the store.
template <typename E>
using Spellings = std::vector<std::pair<E, const char *>>;

const Spellings<SessionStatus> kSession = {{SessionStatus::Planned, "planned"},
                                           {SessionStatus::Running, "running"},
                                           {SessionStatus::Complete, "complete"},
                                           {SessionStatus::Aborted, "aborted"}};
const Spellings<StepKind> kStepKind = {{StepKind::SixPosition, "six_position"},
                                       {StepKind::StaticAllan, "static_allan"},
                                       {StepKind::SignalTests, "signal_tests"},
                                       {StepKind::Vibration, "vibration"},
                                       {StepKind::SixPositionAfter, "six_position_after"},
                                       {StepKind::StaticAllanAfter, "static_allan_after"},
                                       {StepKind::SignalTestsAfter, "signal_tests_after"},
                                       {StepKind::Comparison, "comparison"}};
const Spellings<StepStatus> kStepStatus = {{StepStatus::Pending, "pending"},
                                           {StepStatus::Running, "running"},
                                           {StepStatus::Done, "done"},
                                           {StepStatus::Failed, "failed"},
                                           {StepStatus::Skipped, "skipped"}};
const Spellings<SourceKind> kSource = {{SourceKind::Virtual, "virtual"}, {SourceKind::Serial, "serial"}, {SourceKind::Import, "import"}};
const Spellings<RecordingStatus> kRecording = {{RecordingStatus::Recording, "recording"},
                                               {RecordingStatus::Complete, "complete"},
                                               {RecordingStatus::Interrupted, "interrupted"}};
const Spellings<SegmentKind> kSegment = {{SegmentKind::Position, "position"}, {SegmentKind::Gap, "gap"},
                                         {SegmentKind::Burst, "burst"},       {SegmentKind::Excluded, "excluded"},
                                         {SegmentKind::Disturbed, "disturbed"}, {SegmentKind::Withdrawn, "withdrawn"}};
const Spellings<ResultKind> kResult = {
    {ResultKind::Calibration, "calibration"}, {ResultKind::Allan, "allan"}, {ResultKind::SignalTest, "signal_test"},
    {ResultKind::Comparison, "comparison"}};

template <typename E>
void checkRoundTrips(const Spellings<E> &expected)
{
    QStringList order;
    for (const auto &[value, text] : expected) {
        QCOMPARE(keyword(value), QLatin1String(text));
        const auto back = fromKeyword<E>(QString::fromLatin1(text));
        QVERIFY2(back && *back == value, text);
        order << QLatin1String(text);
    }
    QCOMPARE(keywords<E>(), order); // every value listed, none more, in the enum's order
}

template <typename E>
void checkRefused(const Spellings<E> &expected)
{
    const QString first = QLatin1String(expected.front().second);
    for (const QString &text : {QString(), first.toUpper(), QLatin1Char(' ') + first, first + QLatin1Char(' '),
                                first.left(first.size() - 1), QStringLiteral("finished")})
        QVERIFY2(!fromKeyword<E>(text), qPrintable(text));
}

/// The values a CHECK(column IN ('a', 'b')) of `table` in the SQLite schema allows, in order.
/// The values a CHECK(column IN (…)) of `table` allows in a lab database made by this build (every
/// migration applied, including those that alter a constraint).
QStringList checkList(const QString &table, const QString &column)
{
    QTemporaryDir dir;
    QString error;
    const auto c = Connection::open(dir.filePath(QStringLiteral("k.sqlite")), {}, &error);
    if (!c)
        return {error};
    Statement q(c->db(), QStringLiteral("SELECT sql FROM sqlite_schema WHERE type = 'table' AND name = ?"));
    if (!q.exec({table}) || !q.next())
        return {};
    const QRegularExpression in(QStringLiteral("\\b%1 TEXT[^,]*CHECK\\(%1 IN \\(([^)]*)\\)\\)").arg(column));
    const auto match = in.match(q.value(0).toString());
    if (!match.hasMatch())
        return {};
    QStringList values;
    for (QString v : match.captured(1).split(QLatin1Char(',')))
        values << v.trimmed().remove(QLatin1Char('\''));
    return values;
}

} // namespace

class TestKeywords : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void everyValueHasItsReleasedSpellingAndReadsBack()
    {
        checkRoundTrips(kSession);
        checkRoundTrips(kStepKind);
        checkRoundTrips(kStepStatus);
        checkRoundTrips(kSource);
        checkRoundTrips(kRecording);
        checkRoundTrips(kSegment);
        checkRoundTrips(kResult);
    }

    void anyOtherSpellingIsRefused()
    {
        checkRefused(kSession);
        checkRefused(kStepKind);
        checkRefused(kStepStatus);
        checkRefused(kSource);
        checkRefused(kRecording);
        checkRefused(kSegment);
        checkRefused(kResult);
    }

    void anUnknownSpellingFromTheDatabaseIsAnErrorNamingIt()
    {
        QString error;
        QVERIFY(!keywordFromDatabase<RecordingStatus>(QStringLiteral("finished"), QStringLiteral("the status of recording 12"), &error));
        QCOMPARE(error, QStringLiteral("the status of recording 12 is 'finished', which this imulab does not know "
                                       "(it knows recording, complete, interrupted)"));
        error.clear();
        const auto known = keywordFromDatabase<RecordingStatus>(QStringLiteral("interrupted"), QStringLiteral("x"), &error);
        QVERIFY(known && *known == RecordingStatus::Interrupted);
        QVERIFY(error.isEmpty());
    }

    void theSpellingsAreTheOnesTheSchemaAllows()
    {
        QCOMPARE(checkList(QStringLiteral("sessions"), QStringLiteral("status")), keywords<SessionStatus>());
        QCOMPARE(checkList(QStringLiteral("steps"), QStringLiteral("status")), keywords<StepStatus>());
        QCOMPARE(checkList(QStringLiteral("recordings"), QStringLiteral("source_kind")), keywords<SourceKind>());
        QCOMPARE(checkList(QStringLiteral("recordings"), QStringLiteral("status")), keywords<RecordingStatus>());
        QCOMPARE(checkList(QStringLiteral("results"), QStringLiteral("kind")), keywords<ResultKind>());
    }
};

QTEST_GUILESS_MAIN(TestKeywords)
#include "tst_keywords.moc"
