#pragma once

#include <QLocale>
#include <QString>

namespace imulab::ui {

/// Installs the application's translation for `locale` and Qt's own. English is the source
/// language; its file holds only the plural forms ("%n curve(s)" → "1 curve", "2 curves") and is
/// used for any locale without a translation of its own, so no user ever reads "(s)".
/// Returns the language installed ("en", …).
QString installTranslations(const QLocale &locale = QLocale());

} // namespace imulab::ui
