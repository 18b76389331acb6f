#pragma once

#include <QString>
#include <QStringList>

class QTableWidget;

namespace imulab::ui {

/// The five-column table of a calibration result (quantity, x, y, z, unit), shared by the wizard's
/// result page and the stored-result window.
void addXyzRow(QTableWidget *table, const QString &name, const QStringList &values, const QString &unit);
/// The table as tab-separated text with its header (what Copy puts on the clipboard).
QString tableAsText(const QTableWidget *table);

} // namespace imulab::ui
