// Property of every framed decoder (MAVLink, VectorNav binary and ASCII, Xsens): whatever garbage sits
// between valid frames, every valid frame is decoded exactly once, with its values, including the last
// ones at the end of the stream (finish()). The garbage is adversarial: random bytes, bursts of sync and
// magic bytes, false headers with large lengths and unknown ids, false headers whose claimed end lands on
// a real frame start or on a sync byte inside one, truncated and corrupted frames, and (MAVLink) real
// messages of ids we cannot check. Streams are fed in random read sizes.
//
// "Garbage" means bytes in which no frame fully verifies: a false header that, together with the bytes
// after it, passes the checksum is by definition a frame, and no decoder can tell it from a real one.
// The oracle below (framing and checksum, written from PROTOCOLS.md, deliberately more inclusive than
// the decoders) finds such cases; they are drawn again and counted.
//
// IMULAB_PROPERTY_CASES sets the cases per protocol (default 5000: about two seconds in CI); by hand, run
// e.g. IMULAB_PROPERTY_CASES=200000. IMULAB_PROPERTY_SEED changes the seeds; a failure names its case.
#include "ProtocolTestSupport.h"

#include "io/protocol/Checksums.h"
#include "io/protocol/Encoders.h"
#include "io/protocol/MavLinkDecoder.h"
#include "io/protocol/VectorNavDecoder.h"
#include "io/protocol/XsensDecoder.h"

#include <QTest>

#include <array>
#include <cmath>
#include <random>

using namespace imulab;
using namespace imulab::io::protocol;

namespace {
using Rng = std::mt19937_64;

std::size_t pick(Rng &rng, std::size_t lo, std::size_t hi) { return lo + std::size_t(rng() % (hi - lo + 1)); }
bool chance(Rng &rng, double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }
std::string randomBytes(Rng &rng, std::size_t n)
{
    std::string s(n, '\0');
    for (auto &c : s)
        c = char(rng());
    return s;
}
const unsigned char *u(const std::string &s) { return reinterpret_cast<const unsigned char *>(s.data()); }
unsigned at(const std::string &s, std::size_t p) { return static_cast<unsigned char>(s[p]); }

SampleBlock randomSamples(Rng &rng, std::size_t n, double t0)
{
    std::uniform_real_distribution<double> acc(-20, 20), gyro(-5, 5), temp(-10, 60);
    SampleBlock b;
    for (std::size_t i = 0; i < n; ++i) {
        b.t.push_back(t0 + 0.001 * double(i));
        for (int k = 0; k < 3; ++k) {
            b.acc[k].push_back(acc(rng));
            b.gyro[k].push_back(gyro(rng));
        }
        b.temp.push_back(temp(rng));
        b.counter.push_back(i);
    }
    return b;
}

/// One protocol's part: its valid frames, its garbage, and the oracle that says what is not garbage.
class Model
{
public:
    virtual ~Model() = default;
    [[nodiscard]] virtual std::unique_ptr<FrameDecoder> decoder() const = 0;
    /// Valid frames for sample i (the IMU frame, possibly followed by frames without a sample).
    virtual std::string frames(Rng &rng, const SampleBlock &b, std::size_t i) = 0;
    /// A false header with a large claimed length; when `ahead` (the valid bytes that will follow the
    /// returned garbage) is not empty, one whose claimed end lands on a sync byte in it, if it can.
    virtual std::string falseHeader(Rng &rng, const std::string &ahead) = 0;
    /// A whole frame of a sample that is not expected (truncated or corrupted by the caller).
    virtual std::string spareFrame(Rng &rng) = 0;
    /// Protocol-specific extras (MAVLink: real messages of unknown id; VectorNav: false ASCII sentences).
    virtual std::string other(Rng &rng) { return randomBytes(rng, pick(rng, 1, 40)); }
    [[nodiscard]] virtual std::string syncBytes() const = 0;
    /// Whether a frame that verifies (framing and checksum) starts at s[p], with the bytes of s only.
    [[nodiscard]] virtual bool verifiesAt(const std::string &s, std::size_t p) const = 0;

    std::string garbage(Rng &rng, const std::string &ahead)
    {
        switch (rng() % 7) {
        case 0: return randomBytes(rng, pick(rng, 1, 40));
        case 1: { // a burst thick with sync/magic bytes
            std::string s = randomBytes(rng, pick(rng, 1, 40));
            const std::string sync = syncBytes();
            for (auto &c : s)
                if (chance(rng, 0.4))
                    c = sync[rng() % sync.size()];
            return s;
        }
        case 2: return falseHeader(rng, {}) + randomBytes(rng, pick(rng, 0, 40));
        case 3: return falseHeader(rng, ahead);
        case 4: { // truncated
            const std::string f = spareFrame(rng);
            return f.substr(0, pick(rng, 1, f.size() - 1));
        }
        case 5: { // corrupted
            std::string f = spareFrame(rng);
            for (std::size_t k = pick(rng, 1, 3); k > 0; --k)
                f[rng() % f.size()] = char(rng());
            return f;
        }
        default: return other(rng);
        }
    }

protected:
    /// For a header of `headerLen` bytes whose claimed frame is `fixed` + length bytes long: picks a
    /// filler length and a sync byte of `ahead` to land on; false when no length in [lo, hi] fits.
    static bool landing(Rng &rng, const std::string &ahead, const std::string &sync, std::size_t headerLen,
                        std::size_t fixed, std::size_t lo, std::size_t hi, std::size_t *fill, std::size_t *len,
                        const std::function<bool(std::size_t)> &allowed = {})
    {
        std::vector<std::pair<std::size_t, std::size_t>> options; // (target, fill)
        for (std::size_t t = 0; t < ahead.size(); ++t) {
            if (sync.find(ahead[t]) == std::string::npos)
                continue;
            for (std::size_t f = 0; f <= 40; ++f) {
                const std::size_t end = headerLen + f + t; // the claimed frame's length
                if (end < fixed + lo || end > fixed + hi || (allowed && !allowed(end - fixed)))
                    continue;
                options.emplace_back(t, f);
            }
        }
        if (options.empty())
            return false;
        const auto [t, f] = options[rng() % options.size()];
        *fill = f;
        *len = headerLen + f + t - fixed;
        return true;
    }
};

// ---- MAVLink ----------------------------------------------------------------------------------------

class MavLinkModel : public Model
{
public:
    std::unique_ptr<FrameDecoder> decoder() const override { return std::make_unique<MavLinkDecoder>(); }
    std::string syncBytes() const override { return "\xFD\xFE"; }

    std::string frames(Rng &rng, const SampleBlock &b, std::size_t i) override
    {
        std::string s;
        (chance(rng, 0.5) ? m_v2 : m_v1).encode(b, i, s);
        if (chance(rng, 0.1)) { // a HEARTBEAT repeats the IMU frame's sequence number
            std::string p("\0\0\0\0\0\x08\0\x04\x03", 9);
            s += MavLinkEncoder::frame(chance(rng, 0.5), unsigned(b.counter[i]), 1, 200, MavLinkDecoder::kHeartbeat, 50, p);
        }
        return s;
    }

    std::string falseHeader(Rng &rng, const std::string &ahead) override
    {
        const bool v2 = chance(rng, 0.5), sign = v2 && chance(rng, 0.25);
        const std::size_t headerLen = v2 ? 10 : 6, fixed = headerLen + 2 + (sign ? 13 : 0);
        std::size_t fill = pick(rng, 0, 40), len = pick(rng, 100, 255);
        if (!ahead.empty() && !landing(rng, ahead, syncBytes(), headerLen, fixed, 0, 255, &fill, &len))
            return falseHeader(rng, {});
        std::string h;
        h.push_back(char(v2 ? 0xFD : 0xFE));
        h.push_back(char(len));
        if (v2) {
            h.push_back(char(sign ? 0x01 : 0x00));
            h += randomBytes(rng, 4); // compat, seq, sysid, compid
            const unsigned id = unknownId(rng, 0xFFFFFF);
            for (int k = 0; k < 3; ++k)
                h.push_back(char((id >> (8 * k)) & 0xFF));
        } else {
            h += randomBytes(rng, 3);
            h.push_back(char(unknownId(rng, 0xFF)));
        }
        return h + randomBytes(rng, fill);
    }

    std::string spareFrame(Rng &rng) override
    {
        const SampleBlock b = randomSamples(rng, 1, 5.0);
        std::string s;
        (chance(rng, 0.5) ? m_v2 : m_v1).encode(b, 0, s);
        return s;
    }

    std::string other(Rng &rng) override // a real message we cannot check (ATTITUDE, GPS_RAW_INT, ...)
    {
        const bool v2 = chance(rng, 0.5);
        return MavLinkEncoder::frame(v2, unsigned(rng()), 1, 1, unknownId(rng, v2 ? 0xFFFFFF : 0xFF), char(rng()),
                                     randomBytes(rng, pick(rng, 1, 255)));
    }

    bool verifiesAt(const std::string &s, std::size_t p) const override
    {
        const unsigned magic = at(s, p);
        if (magic != 0xFD && magic != 0xFE)
            return false;
        const std::size_t header = magic == 0xFD ? 10 : 6;
        if (s.size() - p < header)
            return false;
        const unsigned len = at(s, p + 1);
        const unsigned id = magic == 0xFD ? at(s, p + 7) | (at(s, p + 8) << 8) | (at(s, p + 9) << 16) : at(s, p + 5);
        unsigned char extra = 0;
        unsigned maxLen = 0;
        if (!MavLinkDecoder::messageInfo(id, &extra, &maxLen) || s.size() - p < header + len + 2)
            return false;
        const std::uint16_t crc = checksum::mcrf4xxUpdate(checksum::mcrf4xx(u(s) + p + 1, header - 1 + len), extra);
        return crc == bytes::le16(u(s) + p + header + len);
    }

private:
    static unsigned unknownId(Rng &rng, unsigned mask)
    {
        unsigned char extra;
        unsigned maxLen;
        for (;;)
            if (const unsigned id = unsigned(rng()) & mask; !MavLinkDecoder::messageInfo(id, &extra, &maxLen))
                return id;
    }
    MavLinkEncoder m_v2{true}, m_v1{false};
};

// ---- VectorNav --------------------------------------------------------------------------------------

/// Payload sizes reachable with field masks of groups Common and IMU (one field of each at least),
/// and a mask pair for each: false headers that claim an exact length.
struct VnMasks
{
    std::vector<std::array<std::uint16_t, 2>> forSize;
    std::vector<bool> reachable;
    VnMasks()
    {
        std::vector<std::pair<int, int>> fields; // (group index 0|1, bit)
        for (int g : {0, 2})
            for (int bit = 0; bit < 16; ++bit)
                if (VectorNavDecoder::binaryFieldSize(g, bit))
                    fields.emplace_back(g == 0 ? 0 : 1, bit);
        // Subset sums, state = (size, which groups used); keeps the first masks found.
        constexpr std::size_t kMax = 400;
        std::vector<std::array<std::array<std::uint16_t, 2>, 4>> masks(kMax + 1);
        std::vector<std::array<bool, 4>> seen(kMax + 1, {false, false, false, false});
        seen[0][0] = true;
        for (const auto &[gi, bit] : fields) {
            const std::size_t fs = VectorNavDecoder::binaryFieldSize(gi == 0 ? 0 : 2, bit);
            for (std::size_t s = kMax; s-- > 0;)
                for (int used = 0; used < 4; ++used)
                    if (seen[s][used] && s + fs <= kMax) {
                        const int nu = used | (1 << gi);
                        if (!seen[s + fs][nu]) {
                            seen[s + fs][nu] = true;
                            masks[s + fs][nu] = masks[s][used];
                            masks[s + fs][nu][gi] |= std::uint16_t(1u << bit);
                        }
                    }
        }
        forSize.resize(kMax + 1);
        reachable.resize(kMax + 1);
        for (std::size_t s = 0; s <= kMax; ++s) {
            reachable[s] = seen[s][3];
            forSize[s] = masks[s][3];
        }
    }
};

class VectorNavModel : public Model
{
public:
    std::unique_ptr<FrameDecoder> decoder() const override { return std::make_unique<VectorNavDecoder>(); }
    std::string syncBytes() const override { return "\xFA$\r\n*"; }

    std::string frames(Rng &rng, const SampleBlock &b, std::size_t i) override
    {
        std::string s;
        m_enc[rng() % 3].encode(b, i, s);
        return s;
    }

    std::string falseHeader(Rng &rng, const std::string &ahead) override
    {
        static const VnMasks kMasks;
        std::string h("\xFA", 1);
        if (ahead.empty()) { // any groups, many fields: a long claimed payload
            const unsigned groups = unsigned(pick(rng, 1, 0x3F));
            h.push_back(char(groups));
            for (int g = 0; g < 6; ++g) {
                if (!((groups >> g) & 1))
                    continue;
                std::uint16_t mask = 0;
                for (int bit = 0; bit < 16; ++bit)
                    if (VectorNavDecoder::binaryFieldSize(g, bit) && chance(rng, 0.7))
                        mask |= std::uint16_t(1u << bit);
                if (!mask)
                    mask = 1; // bit 0 is known in every group
                h.push_back(char(mask & 0xFF));
                h.push_back(char(mask >> 8));
            }
            return h;
        }
        std::size_t fill = 0, len = 0;
        const auto ok = [&](std::size_t n) { return n < kMasks.reachable.size() && kMasks.reachable[n]; };
        if (!landing(rng, ahead, "\xFA$", 6, 6 + 2, 1, kMasks.reachable.size() - 1, &fill, &len, ok))
            return falseHeader(rng, {});
        h.push_back(char(0x05)); // Common + IMU
        for (std::uint16_t m : kMasks.forSize[len]) {
            h.push_back(char(m & 0xFF));
            h.push_back(char(m >> 8));
        }
        return h + randomBytes(rng, fill);
    }

    std::string spareFrame(Rng &rng) override
    {
        const SampleBlock b = randomSamples(rng, 1, 5.0);
        std::string s;
        m_enc[rng() % 3].encode(b, 0, s);
        return s;
    }

    std::string other(Rng &rng) override // a false ASCII sentence, cut short or with a wrong checksum
    {
        std::string s = chance(rng, 0.5) ? "$VNIMU," : "$";
        for (std::size_t n = pick(rng, 0, 80); n > 0; --n)
            s.push_back(char(pick(rng, 0x20, 0x7E)));
        if (chance(rng, 0.5)) {
            s.push_back('*');
            for (std::size_t n = chance(rng, 0.5) ? 2 : 4; n > 0; --n)
                s.push_back("0123456789ABCDEF"[rng() % 16]);
        }
        if (chance(rng, 0.5))
            s += "\r\n";
        return s;
    }

    bool verifiesAt(const std::string &s, std::size_t p) const override
    {
        if (s[p] == '$') {
            std::size_t end = p + 1;
            const auto stop = [&](std::size_t k) { return s[k] == '\r' || s[k] == '\n' || s[k] == '$' || at(s, k) == 0xFA; };
            while (end < s.size() && end - p <= 512 && !stop(end))
                ++end;
            if (end - p > 512 || (end < s.size() && (s[end] == '$' || at(s, end) == 0xFA)))
                return false;
            const std::size_t star = s.rfind('*', end - 1);
            if (star == std::string::npos || star <= p)
                return false;
            const std::string body = s.substr(p + 1, star - p - 1), digits = s.substr(star + 1, end - star - 1);
            if (digits == "XX")
                return true;
            char cs[8];
            if (digits.size() == 2)
                std::snprintf(cs, sizeof cs, "%02X", checksum::xor8(u(body), body.size()));
            else if (digits.size() == 4)
                std::snprintf(cs, sizeof cs, "%04X", checksum::xmodem(u(body), body.size()));
            else
                return false;
            return QByteArray(digits.c_str()).toUpper() == QByteArray(cs);
        }
        if (at(s, p) != 0xFA || s.size() - p < 2)
            return false;
        const unsigned groups = at(s, p + 1);
        if (groups == 0 || groups > 0x3F)
            return false;
        std::size_t header = 2, payload = 0;
        for (int g = 0; g < 6; ++g) {
            if (!((groups >> g) & 1))
                continue;
            if (s.size() - p < header + 2)
                return false;
            const unsigned mask = bytes::le16(u(s) + p + header);
            header += 2;
            for (int bit = 0; bit < 16; ++bit)
                if ((mask >> bit) & 1) {
                    if (!VectorNavDecoder::binaryFieldSize(g, bit))
                        return false;
                    payload += VectorNavDecoder::binaryFieldSize(g, bit);
                }
        }
        const std::size_t total = header + payload + 2;
        return s.size() - p >= total && checksum::xmodem(u(s) + p + 1, total - 1) == 0;
    }

private:
    VectorNavEncoder m_enc[3] = {VectorNavEncoder(VectorNavEncoder::Form::Binary),
                                 VectorNavEncoder(VectorNavEncoder::Form::AsciiXor),
                                 VectorNavEncoder(VectorNavEncoder::Form::AsciiCrc16)};
};

// ---- Xsens ------------------------------------------------------------------------------------------

class XsensModel : public Model
{
public:
    std::unique_ptr<FrameDecoder> decoder() const override { return std::make_unique<XsensDecoder>(); }
    std::string syncBytes() const override { return "\xFA\xFF\x36"; }

    std::string frames(Rng &rng, const SampleBlock &b, std::size_t i) override
    {
        std::string s;
        m_enc.encode(b, i, s);
        if (chance(rng, 0.05)) // an acknowledgement in between (GoToMeasurementAck)
            s += XsensEncoder::frame(0x11, {});
        return s;
    }

    std::string falseHeader(Rng &rng, const std::string &ahead) override
    {
        std::string h("\xFA", 1);
        h.push_back(chance(rng, 0.8) ? char(0xFF) : char(rng()));
        h.push_back(chance(rng, 0.5) ? char(XsensDecoder::kMtData2) : char(rng()));
        std::size_t fill = pick(rng, 0, 40), len = chance(rng, 0.5) ? pick(rng, 100, 254) : pick(rng, 255, 2048);
        // header + len + checksum = the claimed frame: the extended form's two bytes cancel out.
        if (!ahead.empty() && !landing(rng, ahead, "\xFA", 4, 4 + 1, 0, 2048, &fill, &len))
            return falseHeader(rng, {});
        if (len < 0xFF) {
            h.push_back(char(len));
        } else {
            h.push_back(char(0xFF));
            h.push_back(char(len >> 8));
            h.push_back(char(len & 0xFF));
        }
        return h + randomBytes(rng, fill);
    }

    std::string spareFrame(Rng &rng) override
    {
        const SampleBlock b = randomSamples(rng, 1, 5.0);
        std::string s;
        m_enc.encode(b, 0, s);
        return s;
    }

    bool verifiesAt(const std::string &s, std::size_t p) const override
    {
        // A frame that verifies = its sum, and for MTData2 its items filling it exactly: the decoders
        // emit samples only from those, and skip a frame without that structure only when it hides none.
        if (at(s, p) != 0xFA || s.size() - p < 4)
            return false;
        std::size_t len = at(s, p + 3), header = 4;
        if (len == 0xFF) {
            if (s.size() - p < 6)
                return false;
            len = bytes::be16(u(s) + p + 4);
            header = 6;
        }
        if (s.size() - p < header + len + 1 || at(s, p + 2) != XsensDecoder::kMtData2)
            return false;
        unsigned sum = 0;
        for (std::size_t k = 1; k < header + len + 1; ++k)
            sum += at(s, p + k);
        if (sum & 0xFF)
            return false;
        std::size_t pos = 0;
        while (pos + 3 <= len)
            pos += 3 + at(s, p + header + pos + 2);
        return pos == len;
    }

private:
    XsensEncoder m_enc;
};

std::uint64_t envCount(const char *name, std::uint64_t fallback)
{
    bool ok = false;
    const auto v = qEnvironmentVariable(name).toULongLong(&ok);
    return ok ? v : fallback;
}

bool sameValue(double got, double want) { return std::abs(got - want) <= 1e-6 * std::max(1.0, std::abs(want)); }

QByteArray hex(const std::string &s, std::size_t from, std::size_t to)
{
    return QByteArray(s.data() + from, int(std::min(to, s.size()) - from)).toHex(' ');
}
} // namespace

class TestDecoderProperty : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void garbageBetweenValidFramesLosesNoFrame_data()
    {
        QTest::addColumn<int>("which");
        QTest::newRow("mavlink") << 0;
        QTest::newRow("vectornav") << 1;
        QTest::newRow("xsens") << 2;
    }
    void garbageBetweenValidFramesLosesNoFrame()
    {
        QFETCH(int, which);
        std::unique_ptr<Model> model;
        if (which == 0)
            model = std::make_unique<MavLinkModel>();
        else if (which == 1)
            model = std::make_unique<VectorNavModel>();
        else
            model = std::make_unique<XsensModel>();
        const std::uint64_t cases = envCount("IMULAB_PROPERTY_CASES", 5000);
        const std::uint64_t seed = envCount("IMULAB_PROPERTY_SEED", 1);
        std::uint64_t redrawn = 0, framesChecked = 0, garbageBytes = 0;
        for (std::uint64_t c = 0; c < cases; ++c) {
            Rng rng(seed * 1000003 + c * 7919 + std::uint64_t(which));
            // Draw until the garbage holds no frame that verifies (see the header comment).
            std::string stream, clean;
            SampleBlock in;
            std::vector<std::pair<std::size_t, std::size_t>> junk; // [from, to) of each garbage run
            for (;;) {
                in = randomSamples(rng, pick(rng, 1, 60), double(pick(rng, 1, 1000)));
                std::vector<std::string> valid;
                for (std::size_t i = 0; i < in.size(); ++i)
                    valid.push_back(model->frames(rng, in, i));
                stream.clear();
                clean.clear();
                junk.clear();
                for (std::size_t i = 0; i <= valid.size(); ++i) {
                    // Garbage before frame i (and after the last one), often several runs in a row.
                    const bool last = i == valid.size();
                    while (chance(rng, last ? 0.6 : 0.3)) {
                        std::string ahead;
                        for (std::size_t k = i; k < std::min(valid.size(), i + 3); ++k)
                            ahead += valid[k];
                        const std::string g = model->garbage(rng, ahead);
                        junk.emplace_back(stream.size(), stream.size() + g.size());
                        stream += g;
                    }
                    if (!last) {
                        stream += valid[i];
                        clean += valid[i];
                    }
                }
                bool formsFrame = false;
                for (const auto &[from, to] : junk)
                    for (std::size_t p = from; p < to && !formsFrame; ++p)
                        formsFrame = model->verifiesAt(stream, p);
                if (!formsFrame)
                    break;
                ++redrawn;
            }

            // What the valid frames decode to on their own: one sample each, with the values sent.
            auto ref = model->decoder();
            SampleBlock want;
            ref->feed(clean.data(), clean.size(), want);
            ref->finish(want);
            QCOMPARE(want.size(), in.size());
            for (std::size_t i = 0; i < in.size(); ++i)
                for (int k = 0; k < 3; ++k)
                    QVERIFY(sameValue(want.acc[k][i], in.acc[k][i]) && sameValue(want.gyro[k][i], in.gyro[k][i]));

            auto d = model->decoder();
            SampleBlock got;
            for (std::size_t pos = 0; pos < stream.size();) {
                const std::size_t n = c % 4 == 0 ? stream.size() : std::min(stream.size() - pos, pick(rng, 1, 200));
                d->feed(stream.data() + pos, n, got);
                pos += n;
            }
            d->finish(got);
            if (!testsupport::sameSamples(got, want)) {
                std::size_t k = 0;
                while (k < got.size() && k < want.size() && got.acc[0][k] == want.acc[0][k])
                    ++k;
                QByteArray where;
                for (const auto &[from, to] : junk)
                    where += QByteArray::number(qulonglong(from)) + ": " + hex(stream, from, std::min(to, from + 24)) + " | ";
                QFAIL(qPrintable(QStringLiteral("case %1 (seed %2): %3 of %4 samples, first difference at sample %5; "
                                                "garbage at %6")
                                     .arg(c)
                                     .arg(seed)
                                     .arg(got.size())
                                     .arg(want.size())
                                     .arg(k)
                                     .arg(QString::fromLatin1(where.left(600)))));
            }
            framesChecked += in.size();
            for (const auto &[from, to] : junk)
                garbageBytes += to - from;
        }
        qInfo("%llu cases, %llu valid frames, %llu garbage bytes; %llu draws redone because garbage formed a frame",
              static_cast<unsigned long long>(cases), static_cast<unsigned long long>(framesChecked),
              static_cast<unsigned long long>(garbageBytes), static_cast<unsigned long long>(redrawn));
    }
};

QTEST_GUILESS_MAIN(TestDecoderProperty)
#include "tst_decoder_property.moc"
