#pragma once
// Private to SerialSource: the object that lives on the serial thread.

#include "io/SampleSink.h"
#include "io/SerialSource.h"
#include "io/TimeMapper.h"

#include <QElapsedTimer>
#include <QFile>
#include <QObject>
#include <QSerialPort>
#include <QTimer>

#include <memory>

namespace imulab::io {

class SerialWorker : public QObject
{
    Q_OBJECT
public:
    SerialWorker(SerialSettings settings, std::unique_ptr<protocol::FrameDecoder> decoder);
    ~SerialWorker() override;

public Q_SLOTS:
    void begin();   ///< runs on the worker thread: creates the port and opens it
    void shutdown();

Q_SIGNALS:
    void samplesReady(const imulab::SampleBlock &block);
    void gapDetected(const imulab::io::GapEvent &gap);
    void countersChanged(const imulab::AcquisitionCounters &counters);
    void stateChanged(imulab::io::ImuSource::State state);
    void errorOccurred(const QString &message);

private:
    bool open();
    /// Applies one setting and checks the port kept it; false (with m_lastError) when refused.
    bool configure();
    void onReadyRead();
    /// The end of the byte stream (hang-up, stop): reads what the port holds, then the decoder's finish().
    void finishStream();
    /// Maps and hands on the samples the decoder appended to m_pending from `from` on.
    void takeDecoded(std::size_t from, double arrival);
    void onError(QSerialPort::SerialPortError e);
    void linkLost(const QString &why);
    void tryReconnect();
    void closeGapAtStop();
    void resolveGap(std::size_t from);
    void flush();
    void publishCounters();
    [[nodiscard]] double now() const { return double(m_clock.nsecsElapsed()) * 1e-9; }

    SerialSettings m_settings;
    std::unique_ptr<protocol::FrameDecoder> m_decoder;
    QSerialPort *m_port = nullptr;
    QTimer *m_flushTimer = nullptr;
    QTimer *m_reconnectTimer = nullptr;
    QFile m_raw;
    QElapsedTimer m_clock;
    TimeMapper m_time;
    SampleBlock m_pending;
    AcquisitionCounters m_totals;          ///< link-level counters; decoder counters are added on publish
    std::uint64_t m_gapMissing = 0;
    double m_lastPublish = 0;
    // Read-error burst detection: a pty hang-up gives ~200 ReadErrors in milliseconds.
    int m_readErrors = 0;
    double m_firstReadError = 0;
    // The open gap, resolved by the first sample after reconnection.
    bool m_gapOpen = false;
    GapEvent m_gap;
    std::uint64_t m_lastRawCounter = 0;
    bool m_haveLastSample = false;
    double m_lastDeviceTime = 0;
    double m_periodAtLoss = 0;
    bool m_reportedOpenFailure = false;
    bool m_lost = false;
    bool m_reading = false; ///< inside onReadyRead(), which must not nest
    std::uint64_t m_otherErrors = 0;
    QString m_lastError;
};

} // namespace imulab::io
