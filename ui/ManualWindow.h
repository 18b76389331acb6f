#pragma once

#include <QDialog>

class QTextBrowser;

namespace imulab::ui {

/// The technician's manual (docs/manual, with the screenshot tour's pictures), built into the
/// application so that it opens the same from a build tree, an installed package or a copied
/// folder. Not modal: it stays open beside the window it explains.
class ManualWindow : public QDialog
{
    Q_OBJECT
public:
    explicit ManualWindow(QWidget *parent = nullptr);
    [[nodiscard]] QTextBrowser *browser() const { return m_browser; }
    /// Where the manual is read from.
    static QUrl source();

private:
    void fitPictures(int width);
    QTextBrowser *m_browser;
};

} // namespace imulab::ui
