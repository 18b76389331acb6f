#pragma once

#include "store/Entities.h"

#include <QDialog>
#include <QJsonObject>

class QDialogButtonBox;
class QFormLayout;
class QLabel;
class QTableWidget;

namespace imulab::ui {

/// The parameters of one pending campaign step, edited before it starts: a form for the step's
/// values (durations as "20 min" or "1 h 30 s", frequencies in Hz, accelerations in g), a table for
/// the signal-test runs or the vibration sections (rows added, removed, moved; a sweep's duration
/// follows its law). What is wrong is listed under the form as it is typed, and OK waits until
/// nothing is; the check is the store's own (procedure::checkStepParameters). Keys the form does
/// not show (a step's own vibration profiles) are kept as they were.
class StepEditorDialog : public QDialog
{
    Q_OBJECT
public:
    StepEditorDialog(int position, store::StepKind kind, const QJsonObject &parameters, const QString &templateName,
                     QWidget *parent = nullptr);

    /// The parameters as edited (valid only when problems() is empty).
    [[nodiscard]] QJsonObject parameters() const;
    [[nodiscard]] QStringList problems() const { return m_problems; }
    /// The table of runs or sections (tests), or nullptr for a step without one.
    [[nodiscard]] QTableWidget *table() const { return m_table; }
    /// Sets the text of the form field for `key` (tests; what a technician types).
    bool setFieldText(const QString &key, const QString &text);
    /// Appends a row like the selected one (or the first), with a name of its own.
    void addRow();
    void removeSelectedRow();
    void moveSelectedRow(int by);
    /// The template's parameters for this kind of step, replacing what was edited.
    void resetToDefaults();

private:
    void buildForm();
    void buildTable();
    void fillTable(const QJsonArray &rows);
    QJsonArray tableRows() const;
    void revalidate();
    void followSweepLaw(int row);
    void changeRunKind(int row);

    int m_position;
    store::StepKind m_kind;
    QJsonObject m_original;
    QString m_templateName;
    QString m_tableKey;        ///< "runs", "sections" or empty
    QStringList m_tableColumns; ///< the keys of the table's columns
    QFormLayout *m_form = nullptr;
    QTableWidget *m_table = nullptr;
    QLabel *m_planned = nullptr;
    QLabel *m_problemsLabel = nullptr;
    QDialogButtonBox *m_buttons = nullptr;
    QStringList m_problems;
    bool m_filling = false;
};

} // namespace imulab::ui
