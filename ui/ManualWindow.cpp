#include "ManualWindow.h"

#include <QDialogButtonBox>
#include <QImage>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace imulab::ui {

QUrl ManualWindow::source() { return QUrl(QStringLiteral("qrc:/manual/README.md")); }

ManualWindow::ManualWindow(QWidget *parent) : QDialog(parent), m_browser(new QTextBrowser(this))
{
    setObjectName(QStringLiteral("manualWindow"));
    setWindowTitle(tr("IMU Reliability Lab — user manual"));
    m_browser->setObjectName(QStringLiteral("manualBrowser"));
    m_browser->setOpenExternalLinks(true);
    // Its pictures are named relative to it (../screenshots/…), as in the repository.
    m_browser->setSource(source(), QTextDocument::MarkdownResource);
    fitPictures(820);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    auto *column = new QVBoxLayout(this);
    column->addWidget(m_browser, 1);
    column->addWidget(buttons);
    resize(900, 900);
}

void ManualWindow::fitPictures(int width)
{
    // The screenshots are 1500 px wide: each is shown at most `width` wide, its aspect kept.
    QTextCursor cursor(m_browser->document());
    for (QTextBlock b = m_browser->document()->begin(); b.isValid(); b = b.next())
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            const QTextFragment f = it.fragment();
            QTextImageFormat image = f.charFormat().toImageFormat();
            if (!image.isValid())
                continue;
            const QImage picture = m_browser->document()->resource(QTextDocument::ImageResource, QUrl(image.name())).value<QImage>();
            if (picture.isNull() || picture.width() <= width)
                continue;
            image.setWidth(width);
            image.setHeight(double(width) * picture.height() / picture.width());
            cursor.setPosition(f.position());
            cursor.setPosition(f.position() + f.length(), QTextCursor::KeepAnchor);
            cursor.setCharFormat(image);
        }
}

} // namespace imulab::ui
