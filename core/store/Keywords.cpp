#include "store/Keywords.h"

#include <QCoreApplication>

namespace imulab::store {

namespace {

template <typename E>
struct Spelling
{
    E value;
    const char *text;
};

// The spellings of released files: never changed, only added to (with a schema step where a CHECK lists them).
constexpr Spelling<SessionStatus> kSessionStatus[] = {
    {SessionStatus::Planned, "planned"},
    {SessionStatus::Running, "running"},
    {SessionStatus::Complete, "complete"},
    {SessionStatus::Aborted, "aborted"},
};
constexpr Spelling<StepKind> kStepKind[] = {
    {StepKind::SixPosition, "six_position"},
    {StepKind::StaticAllan, "static_allan"},
    {StepKind::SignalTests, "signal_tests"},
    {StepKind::Vibration, "vibration"},
    {StepKind::SixPositionAfter, "six_position_after"},
    {StepKind::StaticAllanAfter, "static_allan_after"},
    {StepKind::SignalTestsAfter, "signal_tests_after"},
    {StepKind::Comparison, "comparison"},
};
constexpr Spelling<StepStatus> kStepStatus[] = {
    {StepStatus::Pending, "pending"}, {StepStatus::Running, "running"}, {StepStatus::Done, "done"},
    {StepStatus::Failed, "failed"},   {StepStatus::Skipped, "skipped"},
};
constexpr Spelling<SourceKind> kSourceKind[] = {
    {SourceKind::Virtual, "virtual"},
    {SourceKind::Serial, "serial"},
    {SourceKind::Import, "import"},
};
constexpr Spelling<RecordingStatus> kRecordingStatus[] = {
    {RecordingStatus::Recording, "recording"},
    {RecordingStatus::Complete, "complete"},
    {RecordingStatus::Interrupted, "interrupted"},
};
constexpr Spelling<SegmentKind> kSegmentKind[] = {
    {SegmentKind::Position, "position"}, {SegmentKind::Gap, "gap"},
    {SegmentKind::Burst, "burst"},       {SegmentKind::Excluded, "excluded"},
    {SegmentKind::Disturbed, "disturbed"}, {SegmentKind::Withdrawn, "withdrawn"},
};
constexpr Spelling<ResultKind> kResultKind[] = {
    {ResultKind::Calibration, "calibration"},
    {ResultKind::Allan, "allan"},
    {ResultKind::SignalTest, "signal_test"},
    {ResultKind::Comparison, "comparison"},
};

template <typename E, std::size_t N>
QString spell(const Spelling<E> (&table)[N], E v)
{
    for (const auto &s : table)
        if (s.value == v)
            return QLatin1String(s.text);
    Q_UNREACHABLE();
    return {};
}

template <typename E, std::size_t N>
std::optional<E> parse(const Spelling<E> (&table)[N], QStringView text)
{
    for (const auto &s : table)
        if (text == QLatin1String(s.text))
            return s.value;
    return std::nullopt;
}

template <typename E, std::size_t N>
QStringList all(const Spelling<E> (&table)[N])
{
    QStringList out;
    for (const auto &s : table)
        out << QLatin1String(s.text);
    return out;
}

const auto &tableOf(SessionStatus) { return kSessionStatus; }
const auto &tableOf(StepKind) { return kStepKind; }
const auto &tableOf(StepStatus) { return kStepStatus; }
const auto &tableOf(SourceKind) { return kSourceKind; }
const auto &tableOf(RecordingStatus) { return kRecordingStatus; }
const auto &tableOf(SegmentKind) { return kSegmentKind; }
const auto &tableOf(ResultKind) { return kResultKind; }

} // namespace

QString keyword(SessionStatus v) { return spell(tableOf(v), v); }
QString keyword(StepKind v) { return spell(tableOf(v), v); }
QString keyword(StepStatus v) { return spell(tableOf(v), v); }
QString keyword(SourceKind v) { return spell(tableOf(v), v); }
QString keyword(RecordingStatus v) { return spell(tableOf(v), v); }
QString keyword(SegmentKind v) { return spell(tableOf(v), v); }
QString keyword(ResultKind v) { return spell(tableOf(v), v); }

template <typename E>
std::optional<E> fromKeyword(QStringView text)
{
    return parse(tableOf(E{}), text);
}

template <typename E>
QStringList keywords()
{
    return all(tableOf(E{}));
}

template std::optional<SessionStatus> fromKeyword<SessionStatus>(QStringView);
template std::optional<StepKind> fromKeyword<StepKind>(QStringView);
template std::optional<StepStatus> fromKeyword<StepStatus>(QStringView);
template std::optional<SourceKind> fromKeyword<SourceKind>(QStringView);
template std::optional<RecordingStatus> fromKeyword<RecordingStatus>(QStringView);
template std::optional<SegmentKind> fromKeyword<SegmentKind>(QStringView);
template std::optional<ResultKind> fromKeyword<ResultKind>(QStringView);
template QStringList keywords<SessionStatus>();
template QStringList keywords<StepKind>();
template QStringList keywords<StepStatus>();
template QStringList keywords<SourceKind>();
template QStringList keywords<RecordingStatus>();
template QStringList keywords<SegmentKind>();
template QStringList keywords<ResultKind>();

void unknownKeyword(const QString &text, const QString &what, const QStringList &known, QString *error)
{
    if (error)
        *error = QCoreApplication::translate("imulab::store::Keywords",
                                             "%1 is '%2', which this imulab does not know (it knows %3)")
                     .arg(what, text, known.join(QStringLiteral(", ")));
}

} // namespace imulab::store
