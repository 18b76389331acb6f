#include "io/SerialSource.h"

#include "io/SerialWorker.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>
#include <QScopedValueRollback>
#include <QSerialPortInfo>

#include <cmath>

Q_LOGGING_CATEGORY(lcSerial, "imulab.io.serial", QtInfoMsg)

#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <cerrno>
#include <cstring>

namespace imulab::io {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::io::SerialSource", s); }
} // namespace

QString parseSerialOption(const QString &key, const QString &value, SerialSettings *s)
{
    const QString v = value.trimmed().toLower();
    if (key == QLatin1String("data-bits")) {
        const int b = v.toInt();
        if (b < 5 || b > 8)
            return tr("data bits must be 5, 6, 7 or 8, not '%1'").arg(value);
        s->dataBits = QSerialPort::DataBits(b);
    } else if (key == QLatin1String("parity")) {
        if (v == QLatin1String("none"))
            s->parity = QSerialPort::NoParity;
        else if (v == QLatin1String("even"))
            s->parity = QSerialPort::EvenParity;
        else if (v == QLatin1String("odd"))
            s->parity = QSerialPort::OddParity;
        else if (v == QLatin1String("space"))
            s->parity = QSerialPort::SpaceParity;
        else if (v == QLatin1String("mark"))
            s->parity = QSerialPort::MarkParity;
        else
            return tr("parity must be none, even, odd, space or mark, not '%1'").arg(value);
    } else if (key == QLatin1String("stop-bits")) {
        if (v == QLatin1String("1"))
            s->stopBits = QSerialPort::OneStop;
        else if (v == QLatin1String("1.5"))
            s->stopBits = QSerialPort::OneAndHalfStop;
        else if (v == QLatin1String("2"))
            s->stopBits = QSerialPort::TwoStop;
        else
            return tr("stop bits must be 1, 1.5 or 2, not '%1'").arg(value);
    } else if (key == QLatin1String("flow")) {
        if (v == QLatin1String("none"))
            s->flowControl = QSerialPort::NoFlowControl;
        else if (v == QLatin1String("hardware") || v == QLatin1String("rtscts"))
            s->flowControl = QSerialPort::HardwareControl;
        else if (v == QLatin1String("software") || v == QLatin1String("xonxoff"))
            s->flowControl = QSerialPort::SoftwareControl;
        else
            return tr("flow control must be none, hardware or software, not '%1'").arg(value);
    } else if (key == QLatin1String("baud")) {
        bool ok = false;
        const qint64 b = v.toLongLong(&ok);
        if (!ok || b <= 0 || b > 100000000)
            return tr("baud rate must be a positive integer, not '%1'").arg(value);
        s->baudRate = qint32(b);
    } else {
        return tr("unknown serial option '%1'").arg(key);
    }
    return {};
}

// ---- SerialSource (caller's thread) -----------------------------------------------------------------

QString SerialSource::whyNotASerialPort(const QString &path)
{
    struct stat st{};
    if (::stat(QFile::encodeName(path).constData(), &st) != 0)
        return tr("%1: %2").arg(path, QString::fromLocal8Bit(std::strerror(errno)));
    if (S_ISDIR(st.st_mode))
        return tr("%1 is a folder, not a serial port").arg(path);
    if (!S_ISCHR(st.st_mode))
        return tr("%1 is a file, not a serial port (a character device such as /dev/ttyUSB0)").arg(path);
    QFile drivers(QStringLiteral("/proc/tty/drivers"));
    if (!drivers.open(QIODevice::ReadOnly))
        return {}; // no way to tell here: the open will say
    // "name  /dev/prefix  major  minor-range  type", one line per tty driver.
    const unsigned devMajor = major(st.st_rdev), devMinor = minor(st.st_rdev);
    for (const QByteArray &line : drivers.readAll().split('\n')) {
        const QList<QByteArray> f = line.simplified().split(' ');
        if (f.size() < 4 || f[2].toUInt() != devMajor)
            continue;
        const QList<QByteArray> range = f[3].split('-');
        const unsigned lo = range[0].toUInt(), hi = range.size() > 1 ? range[1].toUInt() : lo;
        if (devMinor >= lo && devMinor <= hi)
            return {};
    }
    return tr("%1 is a character device but not a terminal or serial port (device %2:%3)").arg(path).arg(devMajor).arg(devMinor);
}

QStringList SerialSource::enumeratedPorts()
{
    QStringList paths;
    for (const auto &info : QSerialPortInfo::availablePorts())
        paths << info.systemLocation();
    return paths;
}

SerialSource::SerialSource(SerialSettings settings, std::unique_ptr<protocol::FrameDecoder> decoder, QObject *parent)
    : ImuSource(parent), m_settings(std::move(settings)), m_decoder(std::move(decoder))
{
    m_thread.setObjectName(QStringLiteral("serial"));
}

SerialSource::~SerialSource()
{
    stop();
}

void SerialSource::start()
{
    if (m_worker || !m_decoder)
        return; // one acquisition per source object: the decoder's counters belong to it
    setState(State::Starting);
    m_worker = new SerialWorker(m_settings, std::move(m_decoder));
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::started, m_worker, &SerialWorker::begin);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &SerialWorker::samplesReady, this, &ImuSource::samplesReady);
    connect(m_worker, &SerialWorker::gapDetected, this, &ImuSource::gapDetected);
    connect(m_worker, &SerialWorker::countersChanged, this, &ImuSource::countersChanged);
    connect(m_worker, &SerialWorker::errorOccurred, this, &ImuSource::errorOccurred);
    connect(m_worker, &SerialWorker::stateChanged, this, [this](State s) { setState(s); });
    m_thread.start();
}

void SerialSource::stop()
{
    if (!m_worker || !m_thread.isRunning())
        return;
    // The worker's last batch, counters and the Stopped state are queued to us in that order.
    QMetaObject::invokeMethod(m_worker, &SerialWorker::shutdown, Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
    m_worker = nullptr; // deleted by QThread::finished → deleteLater
}

// ---- SerialWorker (serial thread) -------------------------------------------------------------------

SerialWorker::SerialWorker(SerialSettings settings, std::unique_ptr<protocol::FrameDecoder> decoder)
    : m_settings(std::move(settings)), m_decoder(std::move(decoder))
{
}

SerialWorker::~SerialWorker() = default;

void SerialWorker::begin()
{
    m_clock.start();
    m_port = new QSerialPort(this);
    m_flushTimer = new QTimer(this);
    m_flushTimer->setTimerType(Qt::PreciseTimer);
    m_reconnectTimer = new QTimer(this);
    connect(m_port, &QSerialPort::readyRead, this, &SerialWorker::onReadyRead);
    connect(m_port, &QSerialPort::errorOccurred, this, &SerialWorker::onError);
    connect(m_flushTimer, &QTimer::timeout, this, &SerialWorker::flush);
    connect(m_reconnectTimer, &QTimer::timeout, this, &SerialWorker::tryReconnect);
    m_flushTimer->start(qBound(5, m_settings.batchMs, 50));
    m_reconnectTimer->setInterval(qMax(20, m_settings.reconnectIntervalMs));

    if (!m_settings.rawCapturePath.isEmpty()) {
        m_raw.setFileName(m_settings.rawCapturePath);
        if (!m_raw.open(QIODevice::WriteOnly | QIODevice::Append))
            Q_EMIT errorOccurred(tr("cannot write the raw capture '%1': %2").arg(m_settings.rawCapturePath, m_raw.errorString()));
    }

    if (open()) {
        qCInfo(lcSerial) << "opened" << m_settings.portPath << m_settings.baudRate << "baud," << m_decoder->protocolName();
        Q_EMIT stateChanged(ImuSource::State::Running);
        return;
    }
    if (!m_lastError.isEmpty() && m_port->isOpen()) { // opened but refused a setting: retrying will not help
        m_port->close();
        Q_EMIT errorOccurred(m_lastError);
        Q_EMIT stateChanged(ImuSource::State::Failed);
        return;
    }
    // Not there (yet): say so once, then keep looking, as after an unplug.
    Q_EMIT errorOccurred(tr("cannot open %1: %2; waiting for the device").arg(m_settings.portPath, m_lastError));
    m_reportedOpenFailure = true;
    m_lost = true;
    Q_EMIT stateChanged(ImuSource::State::Reconnecting);
    m_reconnectTimer->start();
}

bool SerialWorker::open()
{
    m_lastError.clear();
    m_port->setPortName(m_settings.portPath);
    if (!m_port->open(QIODevice::ReadWrite)) {
        m_lastError = m_port->errorString();
        m_port->clearError();
        return false;
    }
    if (!configure()) {
        return false;
    }
    // Ptys have no modem lines: setDataTerminalReady() fails there without an error, and that is fine.
    if (!m_port->setDataTerminalReady(true))
        qCDebug(lcSerial) << m_settings.portPath << "has no DTR line (a pseudo-terminal?)";
    m_port->clearError();
    // About two seconds of data at the line rate: enough for any GUI stall, bounded for a stuck reader.
    m_port->setReadBufferSize(qMax<qint64>(64 * 1024, qint64(m_settings.baudRate) / 10 * 2));
    return true;
}

bool SerialWorker::configure()
{
    const auto &s = m_settings;
    if (!m_port->setBaudRate(s.baudRate) || m_port->baudRate() != s.baudRate) {
        m_lastError = tr("%1 did not accept %2 baud").arg(s.portPath).arg(s.baudRate);
        return false;
    }
    if (!m_port->setDataBits(s.dataBits) || m_port->dataBits() != s.dataBits) {
        m_lastError = tr("%1 did not accept %2 data bits").arg(s.portPath).arg(int(s.dataBits));
        return false;
    }
    if (!m_port->setParity(s.parity) || m_port->parity() != s.parity) {
        m_lastError = tr("%1 did not accept the parity setting").arg(s.portPath);
        return false;
    }
    if (!m_port->setStopBits(s.stopBits) || m_port->stopBits() != s.stopBits) {
        m_lastError = tr("%1 did not accept the stop bits").arg(s.portPath);
        return false;
    }
    if (!m_port->setFlowControl(s.flowControl) || m_port->flowControl() != s.flowControl) {
        m_lastError = tr("%1 did not accept the flow control").arg(s.portPath);
        return false;
    }
    return true;
}

void SerialWorker::onReadyRead()
{
    // waitForReadyRead() below may emit readyRead() again: the nested call would decode newer bytes
    // before these. What it would have read stays in the port's buffer for the loop's next readAll().
    if (m_lost || m_reading)
        return;
    const QScopedValueRollback<bool> reading(m_reading, true);
    QByteArray data = m_port->readAll();
    if (data.isEmpty())
        return;
    // What the port already holds beyond one read (a burst buffered before it was opened comes in
    // kernel-sized pieces) is taken now, so it is one read with one arrival: TimeMapper then keeps
    // its device-clock spacing instead of anchoring each piece on its own arrival.
    for (int more = 0; more < 256 && data.size() < (1 << 20) && m_port->waitForReadyRead(0); ++more)
        data += m_port->readAll();
    if (m_raw.isOpen())
        m_raw.write(data);
    const double arrival = now();
    const std::size_t from = m_pending.size();
    m_decoder->feed(data.constData(), std::size_t(data.size()), m_pending);
    takeDecoded(from, arrival);
}

void SerialWorker::finishStream()
{
    if (m_port && m_port->isOpen())
        onReadyRead(); // what the port already holds
    const std::size_t from = m_pending.size();
    m_decoder->finish(m_pending);
    takeDecoded(from, now());
}

void SerialWorker::takeDecoded(std::size_t from, double arrival)
{
    if (m_pending.size() == from)
        return;
    const bool resolving = m_gapOpen;
    if (resolving)
        resolveGap(from);
    m_time.map(m_pending, from, arrival);
    if (resolving) {
        m_gap.end = m_pending.t[from];
        m_gapMissing += m_gap.missingSamples;
        qCInfo(lcSerial) << "gap of" << m_gap.duration() << "s," << m_gap.missingSamples << "samples missing"
                         << (m_gap.fromCounter ? "(from the device counter/clock)" : "(estimated from the rate)");
        Q_EMIT gapDetected(m_gap);
    }
    m_haveLastSample = true;
    m_lastRawCounter = m_decoder->lastDeviceCounter();
}

void SerialWorker::closeGapAtStop()
{
    // The device never came back: the recording ends in a gap, not in a silent "complete".
    m_gapOpen = false;
    const double period = m_periodAtLoss > 0 ? m_periodAtLoss : m_time.period();
    m_gap.end = std::max(m_gap.start, now());
    m_gap.missingSamples = period > 0 ? std::uint64_t(std::max(0.0, std::floor((m_gap.end - m_gap.start) / period))) : 0;
    m_gap.fromCounter = false;
    m_gap.untilStop = true;
    m_gapMissing += m_gap.missingSamples;
    qCWarning(lcSerial) << m_settings.portPath << "stopped while lost: a gap of" << m_gap.duration() << "s to the end,"
                        << m_gap.missingSamples << "samples missing (estimated from the rate)";
    Q_EMIT gapDetected(m_gap);
}

void SerialWorker::resolveGap(std::size_t from)
{
    m_gapOpen = false;
    const double devFirst = m_pending.t[from]; // still device time (mapped right after this)
    const double period = m_periodAtLoss > 0 ? m_periodAtLoss : m_time.period();
    double estimate = 0;
    bool fromClock = false;
    if (m_haveLastSample && std::isfinite(devFirst) && std::isfinite(m_lastDeviceTime) && devFirst > m_lastDeviceTime &&
        period > 0) {
        estimate = std::round((devFirst - m_lastDeviceTime) / period) - 1;
        fromClock = true;
    } else if (m_haveLastSample && period > 0) {
        estimate = std::round((now() - m_gap.start) / period) - 1;
    }
    estimate = std::max(0.0, estimate);
    std::uint64_t missing = std::uint64_t(estimate);
    const std::uint64_t mod = m_decoder->deviceCounterModulus();
    if (mod > 0 && m_haveLastSample) {
        // The first new sample's raw counter: the last one, less the samples after it in this read.
        const std::uint64_t back = m_pending.counter.back() - m_pending.counter[from];
        const std::uint64_t rawFirst = (m_decoder->lastDeviceCounter() % mod + mod - back % mod) % mod;
        const std::uint64_t c = (rawFirst + mod - m_lastRawCounter % mod + mod - 1) % mod;
        // The counter gives the count modulo its range; the clock (or the rate) picks the wrap.
        const double k = std::max(0.0, std::round((estimate - double(c)) / double(mod)));
        missing = c + std::uint64_t(k) * mod;
        m_gap.fromCounter = true;
    } else {
        m_gap.fromCounter = fromClock;
    }
    m_gap.missingSamples = missing;
    for (std::size_t i = from; i < m_pending.size(); ++i)
        m_pending.counter[i] += missing;
    m_decoder->advanceSampleCounter(missing);
}

void SerialWorker::onError(QSerialPort::SerialPortError e)
{
    if (e == QSerialPort::NoError)
        return;
    if (e == QSerialPort::ResourceError || e == QSerialPort::ReadError) {
        // A hang-up (pty) gives a burst of ReadErrors, an unplugged USB adapter a ResourceError:
        // either way the first one ends the link; the rest of the burst is only counted.
        ++m_readErrors;
        if (!m_lost)
            linkLost(m_port->errorString());
        return;
    }
    // The zero-timeout poll that drains a read ends in TimeoutError every time: that is its answer,
    // not a fault (logged, it was a hundred warnings a second). Ptys refuse the modem-line ioctls
    // (DTR/RTS) with UnsupportedOperationError: not a fault either, and neither is anything the
    // port says while it is being closed after a loss.
    if (e == QSerialPort::TimeoutError) {
        m_port->clearError();
        return;
    }
    if (e == QSerialPort::UnsupportedOperationError || m_lost)
        qCDebug(lcSerial) << m_settings.portPath << m_port->errorString();
    else
        qCWarning(lcSerial) << m_settings.portPath << m_port->errorString() << "(error" << ++m_otherErrors << ")";
    m_port->clearError();
}

void SerialWorker::linkLost(const QString &why)
{
    // The frames a false header with a large length still held back are decoded before the gap opens.
    finishStream();
    m_lost = true;
    flush();
    ++m_totals.linkLosses;
    m_gap = GapEvent{};
    m_gap.start = m_haveLastSample ? m_time.lastHostTime() : now();
    m_gap.reason = why;
    m_lastDeviceTime = m_time.lastDeviceTime();
    m_periodAtLoss = m_time.period();
    m_gapOpen = true;
    qCWarning(lcSerial) << m_settings.portPath << "lost:" << why << "(link loss" << m_totals.linkLosses << ")";
    Q_EMIT errorOccurred(tr("%1: connection lost (%2); waiting for the device to come back").arg(m_settings.portPath, why));
    Q_EMIT stateChanged(ImuSource::State::Reconnecting);
    // Close outside QSerialPort's own error emission: it is still inside its read notifier.
    QMetaObject::invokeMethod(this, [this] {
        m_port->close();
        m_port->clearError();
        m_reconnectTimer->start();
    }, Qt::QueuedConnection);
}

void SerialWorker::tryReconnect()
{
    // The path, not QSerialPortInfo, tells whether the device is back: ptys and socat links are never
    // enumerated, and a USB adapter's node reappears under the same path (or udev symlink).
    if (!QFileInfo::exists(m_settings.portPath))
        return;
    if (!open()) {
        if (m_port->isOpen())
            m_port->close();
        return;
    }
    m_reconnectTimer->stop();
    m_lost = false;
    m_readErrors = 0;
    m_decoder->resetStream();
    m_time.reanchor();
    if (m_reportedOpenFailure && !m_haveLastSample) {
        m_gapOpen = false; // the first open, late: nothing was lost
        m_reportedOpenFailure = false;
    } else {
        ++m_totals.reconnections;
    }
    qCInfo(lcSerial) << "reopened" << m_settings.portPath;
    Q_EMIT stateChanged(ImuSource::State::Running);
}

void SerialWorker::flush()
{
    if (!m_pending.empty()) {
        Q_EMIT samplesReady(m_pending);
        m_pending.clear();
    }
    if (now() - m_lastPublish >= 1.0)
        publishCounters();
}

void SerialWorker::publishCounters()
{
    m_lastPublish = now();
    AcquisitionCounters c = m_totals;
    c += m_decoder->counters();
    c.missingSamples += m_gapMissing;
    c.rateHz = m_time.rateHz();
    c.rateSettled = m_time.rateSettled();
    c.jitterS = m_time.jitter();
    Q_EMIT countersChanged(c);
}

void SerialWorker::shutdown()
{
    if (!m_lost)
        finishStream(); // what is already buffered still counts
    else if (m_gapOpen && m_haveLastSample)
        closeGapAtStop();
    if (m_port) {
        m_flushTimer->stop();
        m_reconnectTimer->stop();
        flush();
        publishCounters();
        m_port->close();
    }
    if (m_raw.isOpen())
        m_raw.close();
    Q_EMIT stateChanged(ImuSource::State::Stopped);
}

} // namespace imulab::io
