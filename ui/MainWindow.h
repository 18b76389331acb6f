#pragma once

#include "store/Entities.h"

#include <QMainWindow>

class QLabel;
class QTabWidget;

namespace imulab::procedure {
class DemoBuilder;
} // namespace imulab::procedure

namespace imulab::ui {

class AcquisitionStatus;
class AllanView;
class BenchPage;
class CampaignPage;
class LabDatabase;
class NoticeBar;
class ReviewView;
class TrackerPage;
class SignalTestPage;
class SixPositionWizard;
class UnitsBrowser;

/// The bench application's shell: menus File / Device / Help, the status bar, the About box.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);

    /// Rich text of the About box (version, licence, libraries).
    [[nodiscard]] static QString aboutText();

    /// Opens the lab database at `path` (remembered for the next start); an empty one gets the demo offer.
    bool openDatabase(const QString &path);
    /// Imports the sessions of a session-transfer file (.imulab) into the open lab database; says
    /// what came in (or why nothing did) in the notice bar.
    bool importSessionFile(const QString &path);
    [[nodiscard]] LabDatabase *database() const { return m_database; }
    [[nodiscard]] NoticeBar *notices() const { return m_notices; }
    /// Fills the open database with the demo unit and its recordings, in the background.
    void createDemo();
    [[nodiscard]] procedure::DemoBuilder *demoBuilder() const { return m_demo; }
    [[nodiscard]] BenchPage *benchPage() const { return m_bench; }
    [[nodiscard]] AcquisitionStatus *acquisitionStatus() const { return m_acquisition; }
    [[nodiscard]] UnitsBrowser *unitsBrowser() const { return m_units; }
    [[nodiscard]] ReviewView *reviewView() const { return m_review; }
    [[nodiscard]] AllanView *allanView() const { return m_allan; }
    [[nodiscard]] CampaignPage *campaignPage() const { return m_campaign; }

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void createMenus();
    void showAbout();
    SixPositionWizard *openSixPositionWizard(const QString &unitSerial);
    /// The vibration tracker window, showing campaign `sessionId`.
    TrackerPage *openVibrationTracker(qint64 sessionId);
    /// The signal-test window for step `position` of campaign `sessionId` (one per main window).
    SignalTestPage *openSignalTests(qint64 sessionId, int position);
    /// The Campaign tab's bench step: the wizard, the vibration tracker or the Live tab's recorder, bound to it.
    void openBenchTool(qint64 sessionId, const QString &serial, int position, store::StepKind kind);
    void showSerialPorts();
    void browseDatabase();
    void fitToScreen();
    /// Disables every action that would write, and says once that the file is read-only.
    void applyAccess();

    QLabel *m_deviceState = nullptr;
    QLabel *m_readOnly = nullptr;
    QTabWidget *m_tabs = nullptr;
    LabDatabase *m_database = nullptr;
    NoticeBar *m_notices = nullptr;
    procedure::DemoBuilder *m_demo = nullptr;
    BenchPage *m_bench = nullptr;
    AcquisitionStatus *m_acquisition = nullptr;
    UnitsBrowser *m_units = nullptr;
    ReviewView *m_review = nullptr;
    AllanView *m_allan = nullptr;
    CampaignPage *m_campaign = nullptr;
};

} // namespace imulab::ui
