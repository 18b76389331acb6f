#pragma once

#include <QWidget>

class QPlainTextEdit;
class QPushButton;
class QVBoxLayout;

namespace imulab::ui {

/// The notes of one owner at a time (a unit, a session) with a Save button and room for the owner's
/// other actions below it. An edit in progress survives a reload of the same owner (a recording
/// finishing elsewhere reloads the browser); moving to another owner hands an unsaved edit over
/// through leftUnsaved first, so what was typed is never dropped by a click elsewhere.
class NotesEditor : public QWidget
{
    Q_OBJECT
public:
    NotesEditor(const QString &name, const QString &saveLabel, const QString &placeholder, QWidget *parent = nullptr);

    /// Shows `notes` of `owner` (0: nothing to edit, disabled).
    void setOwner(qint64 owner, const QString &notes);
    /// The owner was deleted: drop its edit without saving.
    void forget();
    /// The text is stored: the Save button goes grey until the next edit.
    void markSaved();
    /// A read-only lab database: the notes are shown, not edited.
    void setReadOnly(bool readOnly);
    [[nodiscard]] qint64 owner() const { return m_owner; }
    [[nodiscard]] QString text() const;
    [[nodiscard]] bool isModified() const;
    [[nodiscard]] QPlainTextEdit *editor() const { return m_edit; }
    [[nodiscard]] QPushButton *saveButton() const { return m_save; }
    void addButton(QPushButton *button);

Q_SIGNALS:
    void saveRequested(qint64 owner, const QString &notes);
    void leftUnsaved(qint64 owner, const QString &notes);

private:
    QPlainTextEdit *m_edit;
    QPushButton *m_save;
    QVBoxLayout *m_buttons;
    qint64 m_owner = 0;
    bool m_readOnly = false;
};

} // namespace imulab::ui
