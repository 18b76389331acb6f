#include "SettingsDialog.h"

#include "DisplayUnits.h"
#include "Theme.h"
#include "lab/LabDatabase.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QLineEdit>
#include <QSettings>
#include <QVBoxLayout>

namespace imulab::ui {

SettingsDialog::SettingsDialog(LabDatabase *database, QWidget *parent) : QDialog(parent), m_database(database)
{
    setObjectName(QStringLiteral("settingsDialog"));
    setWindowTitle(tr("Settings"));
    auto *layout = new QVBoxLayout(this);

    auto *store = new QGroupBox(tr("Lab database"), this);
    auto *sf = new QVBoxLayout(store);
    m_databasePath = new QLabel(store);
    m_databasePath->setObjectName(QStringLiteral("settingsDatabasePath"));
    m_databasePath->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_databasePath->setWordWrap(true);
    m_databasePath->setToolTip(tr("The SQLite file that holds every unit, session, recording and result"));
    auto *choose = new QPushButton(tr("Open or create another…"), store);
    choose->setObjectName(QStringLiteral("settingsChooseDatabase"));
    connect(choose, &QPushButton::clicked, this, &SettingsDialog::chooseDatabase);
    sf->addWidget(m_databasePath);
    sf->addWidget(choose, 0, Qt::AlignLeft);
    layout->addWidget(store);
    if (m_database)
        connect(m_database, &LabDatabase::opened, this, &SettingsDialog::showDatabase);
    showDatabase();

    auto *display = new QGroupBox(tr("Display"), this);
    auto *df = new QFormLayout(display);
    const auto &units = DisplayUnits::instance();
    m_accel = new QComboBox(display);
    m_accel->setObjectName(QStringLiteral("settingsAccelUnit"));
    m_accel->addItems({tr("m/s²"), tr("g (9.80665 m/s²)"), tr("mg")});
    m_accel->setCurrentIndex(int(units.accel()));
    m_accel->setToolTip(tr("Unit of specific force in the live view and the review; stored data stay in m/s²"));
    m_rate = new QComboBox(display);
    m_rate->setObjectName(QStringLiteral("settingsRateUnit"));
    m_rate->addItems({tr("°/s"), tr("rad/s")});
    m_rate->setCurrentIndex(int(units.rate()));
    m_rate->setToolTip(tr("Unit of angular rate in the live view and the review; stored data stay in rad/s"));
    const auto applyUnits = [this] {
        DisplayUnits::instance().set(DisplayUnits::Accel(m_accel->currentIndex()), DisplayUnits::Rate(m_rate->currentIndex()));
    };
    connect(m_accel, &QComboBox::currentIndexChanged, this, applyUnits);
    connect(m_rate, &QComboBox::currentIndexChanged, this, applyUnits);
    m_theme = new QComboBox(display);
    m_theme->setObjectName(QStringLiteral("settingsTheme"));
    m_theme->addItems({tr("Light"), tr("Dark")});
    m_theme->setCurrentIndex(Theme::instance().kind() == Theme::Kind::Dark ? 1 : 0);
    m_theme->setToolTip(tr("Colours of the windows and of every plot"));
    connect(m_theme, &QComboBox::currentIndexChanged, this,
            [](int i) { Theme::instance().set(i == 1 ? Theme::Kind::Dark : Theme::Kind::Light); });
    m_language = new QComboBox(display);
    m_language->setObjectName(QStringLiteral("settingsLanguage"));
    m_language->addItem(tr("The system's (English where there is no translation)"), QString());
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->setCurrentIndex(std::max(0, m_language->findData(language())));
    m_language->setToolTip(tr("Applies at the next start"));
    connect(m_language, &QComboBox::currentIndexChanged, this,
            [this](int i) { QSettings().setValue(QStringLiteral("ui/language"), m_language->itemData(i).toString()); });
    df->addRow(tr("Acceleration in:"), m_accel);
    df->addRow(tr("Angular rate in:"), m_rate);
    df->addRow(tr("Theme:"), m_theme);
    df->addRow(tr("Language:"), m_language);
    layout->addWidget(display);

    // What the PDF reports say of where they were made (the title page), and their paper.
    auto *reports = new QGroupBox(tr("Reports"), this);
    auto *rf = new QFormLayout(reports);
    const auto textSetting = [&](const QString &key, const QString &name, const QString &tip) {
        auto *edit = new QLineEdit(QSettings().value(key).toString(), reports);
        edit->setObjectName(name);
        edit->setToolTip(tip);
        connect(edit, &QLineEdit::textChanged, this, [key](const QString &text) { QSettings().setValue(key, text.trimmed()); });
        return edit;
    };
    rf->addRow(tr("Lab:"), textSetting(QStringLiteral("report/lab"), QStringLiteral("settingsReportLab"), tr("The test lab, on each report's title page")));
    rf->addRow(tr("Bench:"), textSetting(QStringLiteral("report/bench"), QStringLiteral("settingsReportBench"), tr("This bench, on each report's title page")));
    auto *paper = new QComboBox(reports);
    paper->setObjectName(QStringLiteral("settingsReportPaper"));
    paper->addItem(tr("A4"), QStringLiteral("a4"));
    paper->addItem(tr("Letter"), QStringLiteral("letter"));
    paper->setCurrentIndex(std::max(0, paper->findData(QSettings().value(QStringLiteral("report/paper"), QStringLiteral("a4")).toString())));
    connect(paper, &QComboBox::currentIndexChanged, this, [paper](int i) { QSettings().setValue(QStringLiteral("report/paper"), paper->itemData(i)); });
    rf->addRow(tr("Paper:"), paper);
    layout->addWidget(reports);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    layout->addWidget(buttons);
    // The live view's boxes change the same units: keep these in step.
    connect(&DisplayUnits::instance(), &DisplayUnits::changed, this, [this] {
        const QSignalBlocker a(m_accel), r(m_rate);
        m_accel->setCurrentIndex(int(DisplayUnits::instance().accel()));
        m_rate->setCurrentIndex(int(DisplayUnits::instance().rate()));
    });
}

QString SettingsDialog::language() { return QSettings().value(QStringLiteral("ui/language")).toString(); }

void SettingsDialog::showDatabase()
{
    m_databasePath->setText(m_database && m_database->isOpen() ? m_database->path() : tr("none open"));
}

} // namespace imulab::ui
