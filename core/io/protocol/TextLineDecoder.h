#pragma once

#include "io/protocol/FrameDecoder.h"
#include "units/Units.h"

#include <QStringList>

#include <array>

namespace imulab::io::protocol {

/// Line-oriented ASCII IMU output as small boards print it:
///  - CSV or whitespace/semicolon-separated numbers (`0.012,-0.004,1.003,0.183,-0.427,0.061`);
///  - Serial Plotter `label:value` pairs (`ax:0.012,ay:-0.004,az:1.003`);
///  - a record prefix such as Adafruit's `Uni:` followed by numbers.
/// Columns are mapped by name (from `columns`, or from a header line, whose `_unit` suffixes such as
/// `ax_g`, `gx_dps` or `t_us`, or bracketed units such as `acc_x [m/s^2]`, `gyro_x (rad/s)`, override
/// the declared units; imulab's own `acc_x … gyro_z` without a unit are SI unless units were given).
/// A header line is not a sample and not an unknown message: it is not counted. An optional NMEA-style `*HH` suffix is an
/// XOR of the bytes before '*'. CR LF or LF; blank lines are ignored; the partial first line one gets
/// when opening a port mid-stream is rejected by its field count.
class TextLineDecoder : public FrameDecoder
{
public:
    enum Role { Skip = -1, Time, Counter, AccX, AccY, AccZ, GyroX, GyroY, GyroZ, Temp, RoleCount };

    struct Options
    {
        /// Column roles in order: t, n (counter), ax, ay, az, gx, gy, gz, temp, or '-' to skip.
        /// Empty = take them from a header line, else the Arduino IMU_Capture order ax,ay,az,gx,gy,gz.
        QStringList columns;
        // Units as SI factors (units::parseUnit): m/s² per unit, rad/s per unit, s per unit.
        double accUnit = units::kG;                  ///< Arduino_LSM9DS1 prints g
        double gyroUnit = units::kDegreePerSecond;   ///< ... and °/s
        double timeUnit = 1.0;
        /// The unit was given (a command-line option), so a header name without a unit does not
        /// change it; otherwise imulab's own names (acc_x … gyro_z, as simulate writes them) are SI.
        bool accUnitGiven = false;
        bool gyroUnitGiven = false;
        QString prefix; ///< accept only records starting "PREFIX:" (e.g. "Uni"); empty = any
        /// Raw integer outputs: m/s² per count and rad/s per count, replacing the units when non-zero
        /// (Adafruit "Raw:" lines: 9.8/8192 and π/180/16).
        double accScale = 0;
        double gyroScale = 0;
    };

    TextLineDecoder();
    explicit TextLineDecoder(Options o);
    QString protocolName() const override { return QStringLiteral("text"); }
    std::uint64_t deviceCounterModulus() const override { return m_hasCounter ? (std::uint64_t(1) << 32) : 0; }
    /// With columns given, the channels among them (an accelerometer-only unit: acc x, y, z);
    /// with columns from a header still to come, all of them.
    ChannelMask valueChannels() const override;

    /// Parses "ax" / "acc_x" / "aX" / "gyro_z" / "t" / "n" / "temp" / "-" to a role; Skip if unknown.
    static Role roleFromName(const QString &name, bool *known = nullptr);
    /// Parses option values such as "g", "mg", "m/s2", "dps", "rad/s", "s", "ms", "us" into the SI
    /// factor (units::parseUnit); false, and `factor` untouched, when unknown.
    static bool parseAccUnit(const QString &s, double *factor);
    static bool parseGyroUnit(const QString &s, double *factor);
    static bool parseTimeUnit(const QString &s, double *factor);
    /// Columns as the decoder currently maps them (after a header line).
    [[nodiscard]] const std::vector<Role> &columns() const { return m_roles; }

protected:
    void decode(SampleBlock &out) override;
    void onResetStream() override {}

private:
    void handleLine(const char *s, std::size_t n, SampleBlock &out);
    bool tryHeader(const std::vector<std::pair<const char *, std::size_t>> &tokens);
    void applyHeaderUnit(Role role, const QString &name, const QString &unit);
    void setRoles(const std::vector<Role> &roles);
    void emitValues(const double *values, const bool *present, SampleBlock &out);

    Options m_opt;
    std::vector<Role> m_roles;
    std::array<double, RoleCount> m_scale{};
    bool m_hasCounter = false;
    bool m_fromHeader = false;
};

} // namespace imulab::io::protocol
