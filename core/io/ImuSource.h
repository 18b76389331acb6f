#pragma once

#include "io/SampleSink.h"

#include <QObject>

namespace imulab::io {

/// Anything that produces IMU samples: a serial device, the virtual IMU, a replayed file.
/// All results leave as queued-safe signals carrying values: batches of 20–50 ms of samples, counters,
/// state changes and errors (a message, never a dialog). Sample times are seconds since start().
class ImuSource : public QObject
{
    Q_OBJECT
public:
    enum class State { Stopped, Starting, Running, Reconnecting, Finished, Failed };
    Q_ENUM(State)

    using QObject::QObject;
    [[nodiscard]] State state() const { return m_state; }
    static QString stateName(State s);

public Q_SLOTS:
    virtual void start() = 0;
    virtual void stop() = 0;

Q_SIGNALS:
    void samplesReady(const imulab::SampleBlock &block);
    void gapDetected(const imulab::io::GapEvent &gap);
    void countersChanged(const imulab::AcquisitionCounters &counters);
    void stateChanged(imulab::io::ImuSource::State state);
    /// A problem worth telling the user, once per incident (the source keeps going unless it is Failed).
    void errorOccurred(const QString &message);

protected:
    void setState(State s);

private:
    State m_state = State::Stopped;
};

/// Delivers `source`'s signals to `sink`, queued onto `context`'s thread when it differs. Returns the
/// connections' owner: deleting it disconnects.
QObject *connectSink(ImuSource *source, SampleSink *sink, QObject *context);

} // namespace imulab::io
