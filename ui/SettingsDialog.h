#pragma once

#include <QDialog>

class QComboBox;
class QLabel;

namespace imulab::ui {

class LabDatabase;

/// The application's settings in one place: the lab database (shown, and changed through
/// File ▸ Open lab database…), the display units of every view, the theme, the language. Each
/// choice applies at once and is remembered, except the language, which applies at the next start.
class SettingsDialog : public QDialog
{
    Q_OBJECT
public:
    SettingsDialog(LabDatabase *database, QWidget *parent = nullptr);

    /// The remembered language: empty = the system's ("ui/language").
    static QString language();

Q_SIGNALS:
    /// The user asked to open or create another lab database.
    void chooseDatabase();

private:
    void showDatabase();

    LabDatabase *m_database;
    QLabel *m_databasePath;
    QComboBox *m_accel, *m_rate, *m_theme, *m_language;
};

} // namespace imulab::ui
