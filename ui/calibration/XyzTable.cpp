#include "calibration/XyzTable.h"

#include <QTableWidget>

namespace imulab::ui {

void addXyzRow(QTableWidget *table, const QString &name, const QStringList &values, const QString &unit)
{
    const int i = table->rowCount();
    table->insertRow(i);
    table->setItem(i, 0, new QTableWidgetItem(name));
    for (int k = 0; k < 3; ++k) {
        auto *it = new QTableWidgetItem(k < values.size() ? values[k] : QString());
        it->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        table->setItem(i, k + 1, it);
    }
    table->setItem(i, 4, new QTableWidgetItem(unit));
}

QString tableAsText(const QTableWidget *table)
{
    QStringList lines;
    QStringList header;
    for (int c = 0; c < table->columnCount(); ++c)
        header << (table->horizontalHeaderItem(c) ? table->horizontalHeaderItem(c)->text() : QString());
    lines << header.join(QLatin1Char('\t'));
    for (int r = 0; r < table->rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < table->columnCount(); ++c)
            cells << (table->item(r, c) ? table->item(r, c)->text() : QString());
        lines << cells.join(QLatin1Char('\t'));
    }
    return lines.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

} // namespace imulab::ui
