#pragma once

#include <QObject>
#include <QString>

#include <functional>

class QThread;

namespace imulab::procedure {

/// What the demo puts into an empty lab database.
struct DemoContents
{
    QString serial = QStringLiteral("VIRT-DEMO-01");
    double dwellSeconds = 30;      ///< per face of the six-position sequence
    double transitionSeconds = 5;  ///< turning between faces
    double staticSeconds = 20 * 60; ///< each static (Allan) recording
};

/// Fills `databasePath` with the demo on the calling thread (its own connection): one virtual unit
/// ("paper" preset), a session of the paper's procedure, a six-position recording with labelled
/// faces and a static recording before, and the same two after DamageModel::paperVibration().
/// `progress` gets 0..1 and may return false to cancel. Returns false with a reason.
bool buildDemo(const QString &databasePath, const DemoContents &contents,
               const std::function<bool(double)> &progress, QString *error);

/// Runs buildDemo() on a thread of its own and reports back on the GUI thread.
class DemoBuilder : public QObject
{
    Q_OBJECT
public:
    explicit DemoBuilder(QObject *parent = nullptr);
    ~DemoBuilder() override;
    void start(const QString &databasePath, const DemoContents &contents = {});
    [[nodiscard]] bool isRunning() const { return m_thread != nullptr; }

Q_SIGNALS:
    void progress(int percent);
    void finished(bool ok, const QString &message);

private:
    QThread *m_thread = nullptr;
};

} // namespace imulab::procedure
