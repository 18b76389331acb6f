#include "units/NotesEditor.h"

#include <QHBoxLayout>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace imulab::ui {

NotesEditor::NotesEditor(const QString &name, const QString &saveLabel, const QString &placeholder, QWidget *parent)
    : QWidget(parent), m_edit(new QPlainTextEdit(this)), m_save(new QPushButton(saveLabel, this))
{
    m_edit->setObjectName(name);
    m_edit->setPlaceholderText(placeholder);
    m_edit->setTabChangesFocus(true);
    m_save->setObjectName(name + QStringLiteral("Save"));
    m_save->setToolTip(tr("Store the notes (Ctrl+S); the audit log keeps the text before and after"));
    m_save->setEnabled(false);
    connect(m_edit->document(), &QTextDocument::modificationChanged, m_save,
            [this](bool modified) { m_save->setEnabled(modified && m_owner > 0 && !m_readOnly); });
    connect(m_save, &QPushButton::clicked, this, [this] {
        if (m_owner > 0)
            Q_EMIT saveRequested(m_owner, text());
    });
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(m_edit, 1);
    m_buttons = new QVBoxLayout;
    m_buttons->addWidget(m_save);
    m_buttons->addStretch(1);
    row->addLayout(m_buttons);
    setOwner(0, {});
}

void NotesEditor::setOwner(qint64 owner, const QString &notes)
{
    if (owner == m_owner && isModified())
        return; // the same owner reloaded: keep what is being typed
    if (m_owner > 0 && owner != m_owner && isModified())
        Q_EMIT leftUnsaved(m_owner, text());
    m_owner = owner;
    m_edit->setPlainText(notes);
    m_edit->document()->setModified(false);
    m_edit->setEnabled(owner > 0);
    m_save->setEnabled(false);
}

void NotesEditor::forget()
{
    m_edit->document()->setModified(false);
    setOwner(0, {});
}

void NotesEditor::setReadOnly(bool readOnly)
{
    m_readOnly = readOnly;
    m_edit->setReadOnly(readOnly);
    m_save->setEnabled(!readOnly && m_owner > 0 && isModified());
}

void NotesEditor::markSaved() { m_edit->document()->setModified(false); }

QString NotesEditor::text() const { return m_edit->toPlainText(); }

bool NotesEditor::isModified() const { return m_edit->document()->isModified(); }

void NotesEditor::addButton(QPushButton *button) { m_buttons->insertWidget(m_buttons->count() - 1, button); }

} // namespace imulab::ui
