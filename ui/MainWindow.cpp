#include "MainWindow.h"

#include "NoticeBar.h"
#include "SettingsDialog.h"
#include "Theme.h"
#include "WelcomePage.h"
#include "allan/AllanView.h"
#include "devices/BenchPage.h"
#include "devices/DevicePanel.h"
#include "devices/RecordPanel.h"
#include "acquisition/Recorder.h"
#include "calibration/SixPositionSetupPage.h"
#include "calibration/SixPositionWizard.h"
#include "devices/SerialPortsDialog.h"
#include "imulab/version.h"
#include "procedure/CampaignPage.h"
#include "review/ReviewView.h"
#include "units/UnitsBrowser.h"
#include "vibration/TrackerPage.h"
#include "procedure/SignalTestPage.h"
#include "procedure/DemoBuilder.h"
#include "lab/LabDatabase.h"

#include <QActionGroup>
#include "ManualWindow.h"
#include "store/SessionTransfer.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QVBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QScreen>
#include <QSplitter>
#include <QStyle>
#include <QStatusBar>
#include <QTabWidget>

#include <limits>

namespace imulab::ui {

namespace {
/// How much of the available screen the first window takes (the frame and title bar fit around it).
constexpr double kScreenFraction = 0.9;
} // namespace

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("MainWindow"));
    setWindowTitle(tr("IMU Reliability Lab"));
    m_database = new LabDatabase(this);
    m_demo = new procedure::DemoBuilder(this);
    auto *central = new QWidget(this);
    auto *column = new QVBoxLayout(central);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(0);
    m_notices = new NoticeBar(central);
    column->addWidget(m_notices);
    auto *tabs = new QTabWidget(central);
    m_tabs = tabs;
    tabs->setObjectName(QStringLiteral("mainTabs"));
    tabs->addTab(new WelcomePage(tabs), tr("Welcome"));
    m_bench = new BenchPage(m_database, tabs);
    tabs->addTab(m_bench, tr("Live"));
    m_campaign = new CampaignPage(m_database, tabs);
    m_campaign->setBench(m_bench->recordPanel(), m_bench->devicePanel());
    tabs->addTab(m_campaign, tr("Campaign"));
    connect(m_campaign, &CampaignPage::problem, this,
            [this](const QString &message) { m_notices->post(QStringLiteral("campaign"), NoticeBar::Level::Warning, message); });
    m_units = new UnitsBrowser(m_database, tabs);
    tabs->addTab(m_units, tr("Units"));
    connect(m_units, &UnitsBrowser::problem, this,
            [this](const QString &message) { m_notices->post(QStringLiteral("store"), NoticeBar::Level::Error, message); });
    m_review = new ReviewView(m_database, tabs);
    tabs->addTab(m_review, tr("Review"));
    m_allan = new AllanView(tabs);
    tabs->addTab(m_allan, tr("Allan deviation"));
    connect(m_review, &ReviewView::problem, this,
            [this](const QString &message) { m_notices->post(QStringLiteral("store"), NoticeBar::Level::Error, message); });
    connect(m_units, &UnitsBrowser::reviewRequested, this, [this](qint64 id) {
        if (m_review->openRecording(id))
            m_tabs->setCurrentWidget(m_review);
    });
    connect(m_units, &UnitsBrowser::campaignRequested, this, [this](qint64 id) {
        if (m_campaign->openCampaign(id))
            m_tabs->setCurrentWidget(m_campaign);
    });
    connect(m_campaign, &CampaignPage::benchToolRequested, this, &MainWindow::openBenchTool);
    connect(m_campaign, &CampaignPage::allanResultRequested, this, [this](qint64 resultId, qint64 recordingId) {
        m_allan->openStoredRecording(m_database->path(), recordingId, -std::numeric_limits<double>::infinity(),
                                     std::numeric_limits<double>::infinity(), tr("recording %1").arg(recordingId));
        if (m_allan->openStoredResult(resultId))
            m_tabs->setCurrentWidget(m_allan);
    });
    connect(m_campaign, &CampaignPage::reviewRequested, this, [this](qint64 id) {
        if (m_review->openRecording(id))
            m_tabs->setCurrentWidget(m_review);
    });
    connect(m_review, &ReviewView::allanRequested, this,
            [this](const QString &db, qint64 id, double t0, double t1, const QString &label) {
                m_allan->openStoredRecording(db, id, t0, t1, label);
                m_tabs->setCurrentWidget(m_allan);
                m_allan->compute();
            });
    column->addWidget(tabs, 1);
    setCentralWidget(central);
    createMenus();

    // Store problems: one notice (counted), never a dialog per error.
    connect(m_database, &LabDatabase::errorOccurred, this,
            [this](const QString &message) { m_notices->post(QStringLiteral("store"), NoticeBar::Level::Error, message); });
    connect(m_notices, &NoticeBar::actionTriggered, this, [this](const QString &key) {
        if (key == QLatin1String("demo"))
            createDemo();
    });
    connect(m_notices, &NoticeBar::dismissed, this, [this](const QString &key) {
        if (key == QLatin1String("demo")) // asked once per database file
            QSettings().setValue(QStringLiteral("database/demoDeclined/") + QString::number(qHash(m_database->path())), true);
    });
    connect(m_demo, &procedure::DemoBuilder::progress, this,
            [this](int percent) { statusBar()->showMessage(tr("Creating the demo: %1 %").arg(percent)); });
    connect(m_demo, &procedure::DemoBuilder::finished, this, [this](bool ok, const QString &message) {
        statusBar()->clearMessage();
        if (ok) {
            m_notices->post(QStringLiteral("demo-done"), NoticeBar::Level::Info,
                            tr("The demo unit and its recordings are in the lab database: see Units and Review."));
        } else {
            m_notices->post(QStringLiteral("store"), NoticeBar::Level::Error, tr("The demo could not be created: %1").arg(message));
        }
        m_database->notifyChanged();
    });

    m_deviceState = new QLabel(tr("No device connected"), this);
    m_deviceState->setObjectName(QStringLiteral("deviceState"));
    statusBar()->addPermanentWidget(m_deviceState);
    m_deviceState->hide(); // the acquisition figures below say it, with the counters
    m_readOnly = new QLabel(tr("Read-only"), this);
    m_readOnly->setObjectName(QStringLiteral("readOnlyState"));
    m_readOnly->setToolTip(tr("The lab database is open read-only: nothing can be recorded, imported, edited or deleted"));
    statusBar()->addPermanentWidget(m_readOnly);
    m_readOnly->hide();
    m_acquisition = new AcquisitionStatus(m_bench->devicePanel(), m_bench->recordPanel(), this);
    statusBar()->addPermanentWidget(m_acquisition);
    // Link and recording problems: one counted notice, details in the log.
    auto devProblem = [this](const QString &message) {
        m_notices->post(QStringLiteral("device"), NoticeBar::Level::Warning, message);
    };
    connect(m_bench->devicePanel(), &DevicePanel::problem, this, devProblem);
    connect(m_bench->recordPanel(), &RecordPanel::problem, this, devProblem);
    statusBar()->showMessage(tr("Ready"), 3000);

    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        fitToScreen();
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    // The layout inside the tabs too: every named splitter, and the tab last looked at.
    for (auto *split : findChildren<QSplitter *>())
        if (!split->objectName().isEmpty())
            split->restoreState(settings.value(QStringLiteral("window/splitter/") + split->objectName()).toByteArray());
    if (const int tab = settings.value(QStringLiteral("window/tab"), -1).toInt(); tab >= 0 && tab < m_tabs->count())
        m_tabs->setCurrentIndex(tab);
}

void MainWindow::fitToScreen()
{
    // The first start: most of the screen, centred, so the Units tables show their rows; later starts
    // restore what the user left. A fixed size was too small on a desktop and too large on a laptop.
    const QScreen *s = screen() ? screen() : QGuiApplication::primaryScreen();
    if (!s)
        return;
    const QRect available = s->availableGeometry();
    const QSize size = (QSizeF(available.size()) * kScreenFraction).toSize().expandedTo(minimumSizeHint()).boundedTo(available.size());
    setGeometry(QStyle::alignedRect(Qt::LeftToRight, Qt::AlignCenter, size, available));
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *openDb = file->addAction(tr("&Open lab database…"), this, &MainWindow::browseDatabase);
    openDb->setObjectName(QStringLiteral("actionOpenDatabase"));
    openDb->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
    openDb->setStatusTip(tr("Open or create the SQLite file that holds units, sessions, recordings and results"));
    QAction *settings = file->addAction(tr("S&ettings…"), this, [this] {
        // One dialog; its choices apply at once.
        auto *dialog = findChild<SettingsDialog *>();
        if (!dialog) {
            dialog = new SettingsDialog(m_database, this);
            dialog->setAttribute(Qt::WA_DeleteOnClose);
            connect(dialog, &SettingsDialog::chooseDatabase, this, &MainWindow::browseDatabase);
        }
        dialog->show();
        dialog->raise();
    });
    settings->setObjectName(QStringLiteral("actionSettings"));
    settings->setShortcut(QKeySequence(tr("Ctrl+,")));
    settings->setStatusTip(tr("Lab database, display units, theme and language"));
    QAction *demo = file->addAction(tr("Create &demo data"), this, &MainWindow::createDemo);
    demo->setObjectName(QStringLiteral("actionCreateDemo"));
    demo->setStatusTip(tr("Add a virtual unit with six-position and static recordings, before and after vibration"));
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setObjectName(QStringLiteral("actionQuit"));

    QMenu *device = menuBar()->addMenu(tr("&Device"));
    QAction *ports = device->addAction(tr("&Serial ports…"), this, &MainWindow::showSerialPorts);
    ports->setObjectName(QStringLiteral("actionSerialPorts"));
    ports->setStatusTip(tr("List the serial ports this computer offers"));

    device->addSeparator();
    QAction *connectAction = device->addAction(tr("&Connect / disconnect"), this, [this] {
        DevicePanel *d = m_bench->devicePanel();
        if (d->isConnected())
            d->disconnectDevice();
        else
            d->connectDevice();
    });
    connectAction->setObjectName(QStringLiteral("actionConnect"));
    connectAction->setShortcut(QKeySequence(Qt::Key_F5));
    connectAction->setStatusTip(tr("Connect to the device chosen in the Live tab, or disconnect"));
    QAction *recordAction = device->addAction(tr("Start / stop &recording"), this, [this] {
        RecordPanel *r = m_bench->recordPanel();
        if (r->recorder()->isRecording())
            r->stopRecording();
        else
            r->startRecording();
    });
    recordAction->setObjectName(QStringLiteral("actionRecord"));
    recordAction->setShortcut(QKeySequence(tr("Ctrl+R")));
    recordAction->setStatusTip(tr("Record what the connected device delivers into the lab database"));

    QMenu *calibration = menuBar()->addMenu(tr("&Calibration"));
    QAction *sixPosition = calibration->addAction(tr("&Six-position test…"));
    sixPosition->setObjectName(QStringLiteral("actionSixPosition"));
    sixPosition->setStatusTip(tr("Guided six-position static test; resumes a step already begun"));
    connect(sixPosition, &QAction::triggered, this, [this] { openSixPositionWizard(m_bench->recordPanel()->unitSerial()); });

    QMenu *view = menuBar()->addMenu(tr("&View"));
    auto *themes = new QActionGroup(this);
    for (const auto kind : {Theme::Kind::Light, Theme::Kind::Dark}) {
        QAction *a = view->addAction(kind == Theme::Kind::Light ? tr("&Light theme") : tr("&Dark theme"));
        a->setCheckable(true);
        a->setChecked(Theme::instance().kind() == kind);
        a->setObjectName(QStringLiteral("actionTheme_") + Theme::name(kind));
        themes->addAction(a);
        connect(a, &QAction::triggered, this, [kind] { Theme::instance().set(kind); });
    }

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    QAction *manual = help->addAction(tr("&User manual"), this, [this] {
        auto *w = findChild<ManualWindow *>(QStringLiteral("manualWindow"));
        if (!w) {
            w = new ManualWindow(this);
            w->setAttribute(Qt::WA_DeleteOnClose);
        }
        w->show();
        w->raise();
    });
    manual->setObjectName(QStringLiteral("actionManual"));
    manual->setShortcut(QKeySequence::HelpContents);
    QAction *about = help->addAction(tr("&About IMU Reliability Lab"), this, &MainWindow::showAbout);
    about->setObjectName(QStringLiteral("actionAbout"));
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

SixPositionWizard *MainWindow::openSixPositionWizard(const QString &unitSerial)
{
    // One non-modal wizard; closed, it is deleted and reopening resumes from the store.
    auto *wizard = findChild<SixPositionWizard *>();
    if (!wizard) {
        wizard = new SixPositionWizard(this);
        wizard->setAttribute(Qt::WA_DeleteOnClose);
        wizard->setupPage()->setDatabasePath(m_database->path());
        wizard->setupPage()->setUnitSerial(unitSerial);
        wizard->setDevicePanel(m_bench->devicePanel());
    }
    wizard->show();
    wizard->raise();
    return wizard;
}

TrackerPage *MainWindow::openVibrationTracker(qint64 sessionId)
{
    // One non-modal tracker window per main window, switched to the campaign asked for.
    auto *tracker = findChild<TrackerPage *>();
    if (!tracker) {
        tracker = new TrackerPage(m_database, this);
        tracker->setWindowFlag(Qt::Window);
        tracker->setAttribute(Qt::WA_DeleteOnClose);
        tracker->resize(1280, 860);
        tracker->setBench(m_bench->recordPanel(), m_bench->devicePanel());
        connect(tracker, &TrackerPage::logged, m_campaign, &CampaignPage::reload);
    }
    if (tracker->session() != sessionId && !tracker->shakerRunning())
        tracker->openSession(sessionId);
    tracker->setWindowTitle(tr("Vibration tracker — campaign %1").arg(sessionId));
    tracker->show();
    tracker->raise();
    return tracker;
}

SignalTestPage *MainWindow::openSignalTests(qint64 sessionId, int position)
{
    auto *page = findChild<SignalTestPage *>();
    if (!page) {
        page = new SignalTestPage(m_database, this);
        page->setWindowFlag(Qt::Window);
        page->setAttribute(Qt::WA_DeleteOnClose);
        page->resize(1280, 860);
        page->setBench(m_bench->recordPanel(), m_bench->devicePanel());
        connect(page, &SignalTestPage::recorded, m_campaign, &CampaignPage::reload);
    }
    if ((page->session() != sessionId || page->position() != position) && !page->isRecording())
        page->openStep(sessionId, position);
    page->setWindowTitle(tr("Signal tests — campaign %1, step %2").arg(sessionId).arg(position));
    page->show();
    page->raise();
    return page;
}

void MainWindow::openBenchTool(qint64 sessionId, const QString &serial, int position, store::StepKind kind)
{
    if (kind == store::StepKind::SixPosition || kind == store::StepKind::SixPositionAfter) {
        SixPositionWizard *wizard = openSixPositionWizard(serial);
        wizard->setupPage()->setUnitSerial(serial);
        if (!wizard->setupPage()->setCampaignStep(sessionId, kind))
            m_notices->post(QStringLiteral("campaign"), NoticeBar::Level::Warning,
                            tr("The wizard could not select campaign %1 of unit %2: choose it on its first page.")
                                .arg(sessionId)
                                .arg(serial));
        return;
    }
    if (kind == store::StepKind::Vibration) {
        openVibrationTracker(sessionId);
        return;
    }
    if (kind == store::StepKind::SignalTests || kind == store::StepKind::SignalTestsAfter) {
        openSignalTests(sessionId, position);
        return;
    }
    // A recording step: the Live tab's recorder, bound to the step; the device is the bench's.
    m_bench->recordPanel()->setUnitSerial(serial);
    m_bench->recordPanel()->setSession(sessionId, kind);
    m_tabs->setCurrentWidget(m_bench);
    m_notices->post(QStringLiteral("campaign"), NoticeBar::Level::Info,
                    tr("Step %1 of campaign %2 records here: connect the unit, record for the planned time, then mark "
                       "the step done in the Campaign tab.")
                        .arg(position)
                        .arg(sessionId));
}

QString MainWindow::aboutText()
{
    return tr("<h3>IMU Reliability Lab %1</h3>"
              "<p>Qualifies MEMS inertial measurement units for vibrating environments with the reliability "
              "procedure of De Pasquale &amp; Somà (Sensors 10(1), 2010): static calibration and Allan "
              "deviation, dynamic excitation, the same again, and a before/after verdict.</p>"
              "<p>Licensed under the GNU General Public License, version 3 or later. "
              "It uses Qt %2, QCustomPlot (GPL-3.0), Eigen and SQLite.</p>")
        .arg(QLatin1String(kVersion), QLatin1String(qVersion()));
}

void MainWindow::showAbout() { QMessageBox::about(this, tr("About IMU Reliability Lab"), aboutText()); }

void MainWindow::showSerialPorts()
{
    // One non-modal list, raised again rather than duplicated.
    auto *dialog = findChild<SerialPortsDialog *>();
    if (!dialog)
        dialog = new SerialPortsDialog(this);
    dialog->refresh();
    dialog->show();
    dialog->raise();
}

bool MainWindow::importSessionFile(const QString &path)
{
    store::Connection *c = m_database->connection();
    if (!c) {
        m_notices->post(QStringLiteral("import"), NoticeBar::Level::Error, tr("%1 was not imported: no lab database is open").arg(path));
        return false;
    }
    QString error;
    const auto imported = store::SessionTransfer::importSessions(*c, path, &error);
    if (!imported) {
        m_notices->post(QStringLiteral("import"), NoticeBar::Level::Error, tr("%1 was not imported: %2").arg(path, error));
        return false;
    }
    QStringList sessions;
    for (const auto &r : *imported)
        sessions << tr("session %1 (%n recording(s))", nullptr, int(r.recordingIds.size())).arg(r.sessionId);
    m_notices->post(QStringLiteral("import"), NoticeBar::Level::Info,
                    tr("Imported from %1 into %2: %3").arg(path, m_database->path(), sessions.join(QStringLiteral(", "))));
    m_database->notifyChanged();
    return true;
}

bool MainWindow::openDatabase(const QString &path)
{
    if (!m_database->open(path))
        return false;
    m_notices->clear();
    setWindowFilePath(m_database->path());
    statusBar()->showMessage(tr("Lab database: %1").arg(QDir::toNativeSeparators(m_database->path())), 5000);
    applyAccess();
    if (m_database->isReadOnly())
        return true; // no demo offer: it would write
    const bool declined =
        QSettings().value(QStringLiteral("database/demoDeclined/") + QString::number(qHash(m_database->path()))).toBool();
    if (m_database->isEmpty() && !declined)
        m_notices->post(QStringLiteral("demo"), NoticeBar::Level::Info,
                        tr("This lab database is empty. Create a demo unit with recordings of the virtual IMU "
                           "(six positions and static, before and after vibration) to see every screen at once?"),
                        tr("Create the demo"));
    return true;
}

void MainWindow::applyAccess()
{
    const bool readOnly = m_database->isReadOnly();
    for (const char *name : {"actionCreateDemo", "actionRecord", "actionSixPosition"})
        if (auto *a = findChild<QAction *>(QLatin1String(name)))
            a->setEnabled(!readOnly);
    m_allan->setStoresResults(!readOnly);
    m_readOnly->setVisible(readOnly);
    if (readOnly)
        m_notices->post(QStringLiteral("readonly"), NoticeBar::Level::Warning,
                        tr("%1 is open read-only: this user may not write the file or its folder. Everything can be "
                           "viewed and exported; recording, calibrating, editing notes and deleting are disabled. To "
                           "change it, open a writable copy (File ▸ Open lab database…).")
                            .arg(QDir::toNativeSeparators(m_database->path())));
}

void MainWindow::createDemo()
{
    if (!m_database->isOpen() || m_database->isReadOnly() || m_demo->isRunning())
        return;
    m_notices->clear();
    m_demo->start(m_database->path());
}

void MainWindow::browseDatabase()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Open or create a lab database"), m_database->path(),
                                                      tr("Lab databases (*.sqlite *.db);;All files (*)"), nullptr,
                                                      QFileDialog::DontConfirmOverwrite);
    if (!path.isEmpty())
        openDatabase(path);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    for (auto *split : findChildren<QSplitter *>())
        if (!split->objectName().isEmpty())
            settings.setValue(QStringLiteral("window/splitter/") + split->objectName(), split->saveState());
    settings.setValue(QStringLiteral("window/tab"), m_tabs->currentIndex());
    event->accept();
}

} // namespace imulab::ui
