#include "io/protocol/TextLineDecoder.h"

#include "io/protocol/Checksums.h"
#include "io/protocol/Numbers.h"
#include "units/Unit.h"

#include <QRegularExpression>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace imulab::io::protocol {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxLine = 1024;
using Token = std::pair<const char *, std::size_t>;

bool parseDouble(const char *s, std::size_t n, double *v) { return parseNumber(s, n, v); }

std::vector<Token> split(const char *s, std::size_t n)
{
    std::vector<Token> out;
    char sep = 0;
    for (std::size_t k = 0; k < n && !sep; ++k)
        if (s[k] == ',' || s[k] == ';')
            sep = s[k];
    std::size_t start = 0;
    if (sep) {
        for (std::size_t k = 0; k <= n; ++k)
            if (k == n || s[k] == sep) {
                out.emplace_back(s + start, k - start);
                start = k + 1;
            }
    } else {
        std::size_t k = 0;
        while (k < n) {
            while (k < n && (s[k] == ' ' || s[k] == '\t'))
                ++k;
            start = k;
            while (k < n && s[k] != ' ' && s[k] != '\t')
                ++k;
            if (k > start)
                out.emplace_back(s + start, k - start);
        }
    }
    return out;
}

QString lowerName(const char *s, std::size_t n) { return QString::fromLatin1(s, int(n)).trimmed().toLower(); }
} // namespace

TextLineDecoder::TextLineDecoder() : TextLineDecoder(Options{}) {}

TextLineDecoder::TextLineDecoder(Options o) : m_opt(std::move(o))
{
    std::vector<Role> roles;
    const QStringList cols = m_opt.columns.isEmpty()
                                 ? QStringList{"ax", "ay", "az", "gx", "gy", "gz"}
                                 : m_opt.columns;
    for (const auto &c : cols)
        roles.push_back(roleFromName(c));
    setRoles(roles);
}

TextLineDecoder::Role TextLineDecoder::roleFromName(const QString &raw, bool *known)
{
    QString n = raw.trimmed().toLower();
    // "ax_g", "gyro_x_dps", "t_us", "temp_c": the unit suffix is read separately.
    if (const auto split = units::splitUnitSuffix(n))
        n = split->first;
    n.remove(QLatin1Char('_'));
    struct Alias
    {
        const char *name;
        Role role;
    };
    static const Alias aliases[] = {
        {"t", Time},          {"time", Time},      {"timestamp", Time}, {"n", Counter},      {"counter", Counter},
        {"seq", Counter},     {"ax", AccX},        {"accx", AccX},      {"ay", AccY},        {"accy", AccY},
        {"az", AccZ},         {"accz", AccZ},      {"gx", GyroX},       {"gyrox", GyroX},    {"gy", GyroY},
        {"gyroy", GyroY},     {"gz", GyroZ},       {"gyroz", GyroZ},    {"temp", Temp},      {"temperature", Temp},
        {"accelx", AccX},     {"accely", AccY},    {"accelz", AccZ},    {"wx", GyroX},       {"wy", GyroY},
        {"wz", GyroZ},        {"-", Skip},
    };
    for (const auto &a : aliases)
        if (n == QLatin1String(a.name)) {
            if (known)
                *known = true;
            return a.role;
        }
    if (known)
        *known = false;
    return Skip;
}

namespace {
bool parseInto(units::Quantity q, const QString &s, double *factor)
{
    const auto f = units::parseUnit(q, s);
    if (f)
        *factor = *f;
    return f.has_value();
}
} // namespace

bool TextLineDecoder::parseAccUnit(const QString &s, double *factor) { return parseInto(units::Quantity::Acceleration, s, factor); }
bool TextLineDecoder::parseGyroUnit(const QString &s, double *factor) { return parseInto(units::Quantity::AngularRate, s, factor); }
bool TextLineDecoder::parseTimeUnit(const QString &s, double *factor) { return parseInto(units::Quantity::Time, s, factor); }

ChannelMask TextLineDecoder::valueChannels() const
{
    if (m_opt.columns.isEmpty())
        return FrameDecoder::valueChannels();
    ChannelMask m = 0;
    for (Role r : m_roles)
        if (r >= AccX && r <= Temp)
            m |= valueChannelBit(int(r) - int(AccX)); // AccX … GyroZ, Temp are value channels 0 … 6
    return m;
}

void TextLineDecoder::setRoles(const std::vector<Role> &roles)
{
    m_roles = roles;
    m_hasCounter = false;
    for (Role r : roles)
        m_hasCounter = m_hasCounter || r == Counter;
    const double acc = m_opt.accScale != 0 ? m_opt.accScale : m_opt.accUnit;
    const double gyro = m_opt.gyroScale != 0 ? m_opt.gyroScale : m_opt.gyroUnit;
    m_scale = {m_opt.timeUnit, 1.0, acc, acc, acc, gyro, gyro, gyro, 1.0};
}

void TextLineDecoder::decode(SampleBlock &out)
{
    const char *b = reinterpret_cast<const char *>(m_buf.data());
    const std::size_t size = m_buf.size();
    std::size_t i = m_pos;
    while (i < size) {
        const void *nl = std::memchr(b + i, '\n', size - i);
        if (!nl) {
            if (size - i > kMaxLine) { // no line ending in sight: binary noise, drop it
                m_counters.discardedBytes += size - i;
                ++m_counters.malformed;
                i = size;
            }
            break;
        }
        const std::size_t end = std::size_t(static_cast<const char *>(nl) - b);
        std::size_t n = end - i;
        if (n > 0 && b[i + n - 1] == '\r')
            --n;
        if (n > kMaxLine) {
            ++m_counters.malformed;
            m_counters.discardedBytes += n;
        } else if (n > 0) {
            handleLine(b + i, n, out);
        }
        i = end + 1;
    }
    m_pos = i;
}

void TextLineDecoder::applyHeaderUnit(Role role, const QString &name, const QString &unit)
{
    const bool acc = role == AccX || role == AccY || role == AccZ;
    const bool gyro = role == GyroX || role == GyroY || role == GyroZ;
    if (!unit.isEmpty()) { // "acc_x [m/s^2]", "gyro_x (rad/s)", "t [ms]"
        if (acc)
            parseAccUnit(unit, &m_opt.accUnit);
        else if (gyro)
            parseGyroUnit(unit, &m_opt.gyroUnit);
        else if (role == Time)
            parseTimeUnit(unit, &m_opt.timeUnit);
        return;
    }
    const auto suffix = units::splitUnitSuffix(name);
    if (suffix && acc)
        parseAccUnit(suffix->second, &m_opt.accUnit);
    else if (suffix && gyro)
        parseGyroUnit(suffix->second, &m_opt.gyroUnit);
    else if (suffix && role == Time)
        parseTimeUnit(suffix->second, &m_opt.timeUnit);
    else if (!m_opt.accUnitGiven && acc && name.startsWith(QLatin1String("acc_")))
        m_opt.accUnit = 1.0; // simulate's and export's own names are SI
    else if (!m_opt.gyroUnitGiven && gyro && name.startsWith(QLatin1String("gyro_")))
        m_opt.gyroUnit = 1.0;
}

bool TextLineDecoder::tryHeader(const std::vector<Token> &tokens)
{
    static const QRegularExpression bracket(QStringLiteral(R"(^(.*?)\s*[\[\(]\s*(.*?)\s*[\]\)]$)"));
    std::vector<Role> roles;
    std::vector<std::pair<QString, QString>> names; // name, bracketed unit
    int knownCount = 0;
    for (const auto &tok : tokens) {
        QString name = lowerName(tok.first, tok.second), unit;
        if (const auto m = bracket.match(name); m.hasMatch())
            name = m.captured(1), unit = m.captured(2);
        bool known = false;
        roles.push_back(roleFromName(name, &known));
        knownCount += known;
        names.emplace_back(name, unit);
    }
    if (knownCount == 0)
        return false;
    for (std::size_t k = 0; k < roles.size(); ++k)
        applyHeaderUnit(roles[k], names[k].first, names[k].second);
    // A header only replaces an automatic mapping; an explicit --columns wins.
    if (m_opt.columns.isEmpty()) {
        m_fromHeader = true;
        setRoles(roles);
    } else {
        setRoles(m_roles); // the mapping stays, the header's units apply
    }
    return true;
}

void TextLineDecoder::handleLine(const char *s, std::size_t n, SampleBlock &out)
{
    // Optional "*HH" XOR suffix over everything before '*'.
    if (n >= 3 && s[n - 3] == '*') {
        const auto hex = [](char c) {
            return c >= '0' && c <= '9' ? c - '0' : c >= 'A' && c <= 'F' ? c - 'A' + 10 : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
        };
        const int h = hex(s[n - 2]), l = hex(s[n - 1]);
        if (h >= 0 && l >= 0) {
            if (checksum::xor8(reinterpret_cast<const unsigned char *>(s), n - 3) != unsigned(h * 16 + l)) {
                ++m_counters.checksumErrors;
                m_counters.discardedBytes += n;
                return;
            }
            n -= 3;
        }
    }
    // A record prefix "Name:" followed directly by numbers (Adafruit "Uni:", "Raw:").
    std::size_t colon = 0;
    while (colon < n && s[colon] != ':' && s[colon] != ',' && s[colon] != ' ')
        ++colon;
    const bool hasLabel = colon < n && s[colon] == ':';
    std::vector<Token> tokens;
    bool labelled = false;
    if (hasLabel) {
        tokens = split(s + colon + 1, n - colon - 1);
        // "ax:1,ay:2" is labelled pairs; "Uni:1,2,3" is a prefixed record.
        for (const auto &t : tokens)
            labelled = labelled || std::memchr(t.first, ':', t.second) != nullptr;
        if (labelled || tokens.size() <= 1) {
            labelled = true;
            tokens = split(s, n);
        } else {
            const QString prefix = QString::fromLatin1(s, int(colon)).trimmed();
            if (!m_opt.prefix.isEmpty() && prefix.compare(m_opt.prefix, Qt::CaseInsensitive) != 0) {
                ++m_counters.unknownMessages;
                return;
            }
        }
    } else {
        if (!m_opt.prefix.isEmpty()) {
            ++m_counters.unknownMessages;
            return;
        }
        tokens = split(s, n);
    }

    double values[RoleCount];
    bool present[RoleCount] = {};
    if (labelled) {
        for (const auto &t : tokens) {
            const void *c = std::memchr(t.first, ':', t.second);
            if (!c) {
                ++m_counters.malformed;
                return;
            }
            const std::size_t ln = std::size_t(static_cast<const char *>(c) - t.first);
            const Role r = roleFromName(lowerName(t.first, ln));
            double v;
            if (!parseDouble(t.first + ln + 1, t.second - ln - 1, &v)) {
                ++m_counters.malformed;
                return;
            }
            if (r != Skip)
                values[r] = v * m_scale[r], present[r] = true;
        }
        bool any = false;
        for (int r = AccX; r <= GyroZ; ++r)
            any = any || present[r];
        if (!any) {
            ++m_counters.unknownMessages;
            return;
        }
        ++m_counters.frames;
        emitValues(values, present, out);
        return;
    }

    // Positional numbers: a header line if none of the fields is a number.
    double v0;
    if (!tokens.empty() && !parseDouble(tokens[0].first, tokens[0].second, &v0)) {
        if (!tryHeader(tokens)) // a header is a valid line, neither a sample nor an unknown message
            ++m_counters.malformed;
        return;
    }
    if (tokens.size() != m_roles.size()) {
        ++m_counters.malformed; // truncated first line, or the wrong column mapping
        m_counters.discardedBytes += n;
        return;
    }
    for (std::size_t k = 0; k < tokens.size(); ++k) {
        double v;
        if (!parseDouble(tokens[k].first, tokens[k].second, &v)) {
            ++m_counters.malformed;
            m_counters.discardedBytes += n;
            return;
        }
        const Role r = m_roles[k];
        if (r != Skip)
            values[r] = v * m_scale[r], present[r] = true;
    }
    ++m_counters.frames;
    emitValues(values, present, out);
}

void TextLineDecoder::emitValues(const double *values, const bool *present, SampleBlock &out)
{
    const auto get = [&](Role r) { return present[r] ? values[r] : kNaN; };
    if (present[Counter] && values[Counter] >= 0 && values[Counter] < 4294967296.0)
        noteDeviceCounter(std::uint64_t(values[Counter]));
    const double acc[3] = {get(AccX), get(AccY), get(AccZ)};
    const double gyro[3] = {get(GyroX), get(GyroY), get(GyroZ)};
    pushSample(out, get(Time), acc, gyro, get(Temp));
}

} // namespace imulab::io::protocol
