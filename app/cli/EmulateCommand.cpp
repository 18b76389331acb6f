#include "cli/Commands.h"
#include "cli/DecoderOptions.h"
#include "cli/Interruption.h"
#include "cli/Options.h"
#include "cli/SimOptions.h"
#include "io/SerialSource.h"
#include "io/protocol/DeviceResponder.h"
#include "io/protocol/Encoders.h"
#include "platform/VectorState.h"
#include "sim/VirtualImu.h"

#include <QCoreApplication>
#include <QFile>
#include <QSerialPort>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <thread>
#include <unistd.h>

namespace imulab::cli {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::cli::EmulateCommand", s); }

/// Where the bytes go: the master side of a pty we created, or a serial port.
class Link
{
public:
    virtual ~Link() = default;
    /// Writes a frame; returns false when it had to be dropped (nobody reading, buffer full).
    virtual bool write(const std::string &bytes, bool block) = 0;
    /// Waits (bounded) until what was written has left the process.
    virtual void drain() {}
    /// Whatever the host has sent since the last call (commands), without waiting.
    virtual std::string readAvailable() = 0;
    [[nodiscard]] QString error() const { return m_error; }

protected:
    QString m_error;
};

class PtyLink : public Link
{
public:
    bool open()
    {
        m_fd = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (m_fd < 0 || grantpt(m_fd) != 0 || unlockpt(m_fd) != 0 || !ptsname(m_fd)) {
            m_error = QString::fromLocal8Bit(std::strerror(errno));
            return false;
        }
        m_name = QString::fromLocal8Bit(ptsname(m_fd));
        // Raw mode on the port end now, not when the reader gets round to it: in the default cooked
        // mode, bytes arriving before the reader's own setup would be echoed back and CR→LF-mangled.
        const int slave = ::open(ptsname(m_fd), O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (slave >= 0) {
            termios tio{};
            if (tcgetattr(slave, &tio) == 0) {
                cfmakeraw(&tio);
                tcsetattr(slave, TCSANOW, &tio);
            }
            ::close(slave);
        }
        return true;
    }
    ~PtyLink() override
    {
        if (m_fd >= 0)
            ::close(m_fd);
    }
    bool write(const std::string &bytes, bool block) override
    {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(m_fd, bytes.data() + done, bytes.size() - done);
            if (n > 0) {
                done += std::size_t(n);
                continue;
            }
            // A full buffer (or a reader that closed the port) drops the rest of the frame, as a UART
            // with nobody listening would, unless the caller wants back-pressure.
            if (!block || Interruption::requested() || (n < 0 && errno != EAGAIN && errno != EINTR))
                return done == bytes.size();
            pollfd p{m_fd, POLLOUT, 0};
            ::poll(&p, 1, 20);
        }
        return true;
    }
    [[nodiscard]] QString name() const { return m_name; }
    std::string readAvailable() override
    {
        std::string s;
        char buf[512];
        for (ssize_t n; (n = ::read(m_fd, buf, sizeof buf)) > 0;) // EIO while nobody has the port open
            s.append(buf, std::size_t(n));
        return s;
    }

private:
    int m_fd = -1;
    QString m_name;
};

class SerialLink : public Link
{
public:
    bool open(const io::SerialSettings &s)
    {
        m_port.setPortName(s.portPath);
        if (!m_port.open(QIODevice::ReadWrite)) {
            m_error = m_port.errorString();
            return false;
        }
        if (!m_port.setBaudRate(s.baudRate) || m_port.baudRate() != s.baudRate) {
            m_error = tr("the port did not accept %1 baud").arg(s.baudRate);
            return false;
        }
        m_port.setDataBits(s.dataBits);
        m_port.setParity(s.parity);
        m_port.setStopBits(s.stopBits);
        m_port.setFlowControl(s.flowControl);
        return true;
    }
    bool write(const std::string &bytes, bool block) override
    {
        // Keep at most ~64 KiB queued; beyond that a real device would overrun too.
        if (!block && m_port.bytesToWrite() > 65536) {
            m_port.waitForBytesWritten(0);
            return false;
        }
        m_port.write(bytes.data(), qint64(bytes.size()));
        m_port.waitForBytesWritten(block ? 1000 : 0);
        return m_port.error() == QSerialPort::NoError || m_port.error() == QSerialPort::TimeoutError;
    }
    std::string readAvailable() override
    {
        m_port.waitForReadyRead(0);
        const QByteArray b = m_port.readAll();
        return std::string(b.constData(), std::size_t(b.size()));
    }
    void drain() override
    {
        for (int i = 0; i < 50 && m_port.bytesToWrite() > 0; ++i)
            m_port.waitForBytesWritten(100);
    }

private:
    QSerialPort m_port;
};

std::unique_ptr<io::protocol::FrameEncoder> encoderFor(io::protocol::Protocol p, const QString &variant, bool withTemp)
{
    using namespace io::protocol;
    const QString v = variant.toLower();
    switch (p) {
    case Protocol::MavLink:
        if (v.isEmpty() || v == QLatin1String("v2"))
            return std::make_unique<MavLinkEncoder>(true);
        if (v == QLatin1String("v1"))
            return std::make_unique<MavLinkEncoder>(false);
        break;
    case Protocol::VectorNav:
        if (v.isEmpty() || v == QLatin1String("binary"))
            return std::make_unique<VectorNavEncoder>(VectorNavEncoder::Form::Binary);
        if (v == QLatin1String("ascii"))
            return std::make_unique<VectorNavEncoder>(VectorNavEncoder::Form::AsciiXor);
        if (v == QLatin1String("ascii-crc16"))
            return std::make_unique<VectorNavEncoder>(VectorNavEncoder::Form::AsciiCrc16);
        break;
    case Protocol::Xsens: {
        const QStringList formats{QStringLiteral("float32"), QStringLiteral("fp1220"), QStringLiteral("fp1632"), QStringLiteral("float64")};
        const int i = v.isEmpty() ? 0 : int(formats.indexOf(v));
        if (i >= 0)
            return std::make_unique<XsensEncoder>(unsigned(i));
        break;
    }
    case Protocol::Text:
        if (v.isEmpty() || v == QLatin1String("checksum"))
            return std::make_unique<TextLineEncoder>(true, withTemp);
        if (v == QLatin1String("plain"))
            return std::make_unique<TextLineEncoder>(false, withTemp);
        break;
    }
    return nullptr;
}

QString details()
{
    return tr("With --pty, a pseudo-terminal is created and its path printed on standard output (one line), so any "
              "program (imulab, a terminal, a test) can open it as if it were a serial IMU. With --port, an existing "
              "device is used: the far end of a socat pair, or a USB serial adapter looped to another.\n"
              "Frames are paced at the sample rate times --speed (0 = as fast as the reader takes them); when "
              "nobody reads, frames are dropped, as a real UART would. --duration 0 runs until interrupted "
              "(Ctrl-C); the summary goes to standard error.\n\n"
              "Variants: mavlink v2 (default: HIGHRES_IMU, compid 200, HEARTBEAT at 1 Hz) | v1; vectornav binary "
              "(default) | ascii | ascii-crc16 ($VNIMU); xsens float32 (default) | fp1220 | fp1632 | float64; "
              "text checksum (default: n,t_us,ax_g,...,temp_c*HH) | plain.\n"
              "An xsens unit answers GoToConfig (and stops streaming), GoToMeasurement, ReqDID and "
              "SetOutputConfiguration; a vectornav unit answers $VNRRG/$VNWRG/$VNASY (async type 0 or "
              "$VNASY,0 pauses the stream). Output rate changes are acknowledged but the rate stays --rate.\n\n") +
           simOptionsDetails() + tr("\n\nExample: imulab-cli emulate --protocol xsens --pty --rate 400 --duration 0");
}

void addOptions(QCommandLineParser &p)
{
    addSimOptions(p, QStringLiteral("0"));
    p.addOptions({
        {QStringLiteral("protocol"), tr("Protocol to speak: mavlink, vectornav, xsens or text."), tr("P")},
        {QStringLiteral("port"), tr("Write to this serial device."), tr("PATH")},
        {QStringLiteral("baud"), tr("Baud rate for --port (default 921600)."), tr("B"), QStringLiteral("921600")},
        {QStringLiteral("pty"), tr("Create a pseudo-terminal and print its path.")},
        {QStringLiteral("variant"), tr("Protocol variant (see below)."), tr("V")},
        {QStringLiteral("speed"), tr("Times real time (default 1; 0 = unpaced)."), tr("X"), QStringLiteral("1")},
    });
}

int run(const QCommandLineParser &p, Messages &messages)
{
    using namespace io::protocol;
    const Protocol protocol = protocolOption(p);
    if (p.isSet(QStringLiteral("port")) == p.isSet(QStringLiteral("pty")))
        throw Failure::usage(tr("give exactly one of --port PATH and --pty"));
    const double speed = numberOption(p, QStringLiteral("speed"), 0, 1000);
    io::SerialSettings serial;
    if (p.isSet(QStringLiteral("port"))) {
        serial.portPath = p.value(QStringLiteral("port"));
        if (const QString e = io::parseSerialOption(QStringLiteral("baud"), p.value(QStringLiteral("baud")), &serial); !e.isEmpty())
            throw Failure::usage(QStringLiteral("--baud: ") + e);
    }
    const SimSetup setup = parseSimOptions(p, true);
    auto encoder = encoderFor(protocol, p.value(QStringLiteral("variant")), setup.model.temperature.enabled);
    if (!encoder)
        throw Failure::usage(tr("--variant: '%1' is not a variant of %2").arg(p.value(QStringLiteral("variant")), p.value(QStringLiteral("protocol"))));

    std::unique_ptr<Link> link;
    if (p.isSet(QStringLiteral("pty"))) {
        auto pty = std::make_unique<PtyLink>();
        if (!pty->open())
            throw Failure{tr("cannot create a pseudo-terminal: %1").arg(pty->error())};
        std::fprintf(stdout, "%s\n", QFile::encodeName(pty->name()).constData());
        std::fflush(stdout);
        link = std::move(pty);
    } else {
        auto port = std::make_unique<SerialLink>();
        if (!port->open(serial))
            throw Failure{tr("cannot open '%1': %2").arg(serial.portPath, port->error())};
        link = std::move(port);
    }

    const Interruption interruption; // Ctrl-C ends --duration 0 with the summary
    std::signal(SIGPIPE, SIG_IGN);

    sim::VirtualImu imu(setup.model, setup.env, setup.seed);
    imu.setVibration(setup.excitation);
    const double rate = setup.model.sampleRate;
    const auto blockPeriods = std::max<std::size_t>(1, std::size_t(std::ceil(rate * 0.01))); // 10 ms frames
    const auto start = std::chrono::steady_clock::now();
    std::uint64_t sent = 0, dropped = 0, bytesOut = 0, paused = 0;
    const auto responder = DeviceResponder::make(protocol);
    std::string replies;
    double nextHeartbeat = 0;
    std::string out;
    link->write(encoder->preamble(), true);
    sim::runSequence(imu, setup.sequence, blockPeriods, [&](const SampleBlock &b) {
        if (Interruption::requested() || b.empty())
            return !Interruption::requested();
        if (speed > 0) {
            const auto due = start + std::chrono::duration<double>(b.t.back() / speed);
            std::this_thread::sleep_until(due);
        }
        platform::clearUpperVectorState();
        if (responder) { // answer configuration commands between frames, as the device's firmware does
            const std::string in = link->readAvailable();
            replies.clear();
            responder->feed(in.data(), in.size(), replies);
            if (!replies.empty())
                link->write(replies, true);
            if (!responder->streaming()) {
                paused += b.size();
                return !Interruption::requested();
            }
        }
        for (std::size_t i = 0; i < b.size(); ++i) {
            out.clear();
            encoder->encode(b, i, out);
            if (b.t[i] >= nextHeartbeat) {
                encoder->keepAlive(out);
                nextHeartbeat = b.t[i] + 1.0;
            }
            if (link->write(out, speed == 0))
                ++sent, bytesOut += out.size();
            else
                ++dropped;
        }
        return !Interruption::requested();
    });
    link->drain();
    messages.say(tr("%1 samples sent (%2 bytes), %3 dropped because nobody was reading, %4 lost by the "
                    "simulated link, %5 paused by the host, %6 s of simulated time")
                     .arg(sent)
                     .arg(bytesOut)
                     .arg(dropped)
                     .arg(imu.samplesDropped())
                     .arg(paused)
                     .arg(imu.time(), 0, 'f', 2));
    return Ok;
}

} // namespace

/// `imulab-cli emulate`: the virtual IMU speaking a device protocol on a pty or a serial port, so the
/// app (or any program) can be tested end to end without hardware.
std::unique_ptr<Command> emulateCommand()
{
    return std::make_unique<Command>(
        Command::About{QStringLiteral("emulate"), tr("Make the virtual IMU speak a device protocol on a serial port or a pty"),
                       tr("--protocol P (--port PATH [--baud B] | --pty) [--variant V] [--speed X] ") + simOptionsSynopsis()},
        Command::Parts{details, addOptions, run});
}

} // namespace imulab::cli
