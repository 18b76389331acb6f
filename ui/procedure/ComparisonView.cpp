#include "procedure/ComparisonView.h"

#include "allan/AllanPlot.h"
#include "procedure/AllanResults.h"
#include "report/ComparisonTables.h"

#include <QApplication>
#include <QClipboard>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QSaveFile>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>


namespace imulab::ui {

namespace {

QTableWidget *makeTable(const QString &name, const QStringList &headers, QWidget *parent, bool stretchLast = false)
{
    auto *t = new QTableWidget(0, int(headers.size()), parent);
    t->setObjectName(name);
    t->setHorizontalHeaderLabels(headers);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    t->horizontalHeader()->setStretchLastSection(stretchLast);
    t->verticalHeader()->setVisible(false);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    return t;
}

void addRow(QTableWidget *t, const QStringList &cells, const QColor &background)
{
    const int row = t->rowCount();
    t->insertRow(row);
    for (int c = 0; c < cells.size(); ++c) {
        auto *item = new QTableWidgetItem(cells[c]);
        const QChar first = cells[c].isEmpty() ? QChar() : cells[c].front();
        if (c > 0 && (first.isDigit() || first == QLatin1Char('-') || first == QChar(0x2014)))
            item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter); // figures right, words left
        if (background.isValid())
            item->setBackground(background);
        t->setItem(row, c, item);
    }
}

QStringList rowsOf(const QTableWidget *t, const QString &separator)
{
    QStringList lines, header;
    for (int c = 0; c < t->columnCount(); ++c)
        header << t->horizontalHeaderItem(c)->text();
    lines << header.join(separator);
    for (int r = 0; r < t->rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < t->columnCount(); ++c) {
            QString cell = t->item(r, c) ? t->item(r, c)->text() : QString();
            if (separator == QLatin1String(",") && (cell.contains(QLatin1Char(',')) || cell.contains(QLatin1Char('"'))))
                cell = QLatin1Char('"') + cell.replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
            cells << cell;
        }
        lines << cells.join(separator);
    }
    return lines;
}

/// A table widget showing `table`, its rows shaded as the report shades them.
QTableWidget *tableOf(const QString &name, const report::Table &table, QWidget *parent, bool stretchLast = false)
{
    auto *t = makeTable(name, table.header, parent, stretchLast);
    for (std::size_t r = 0; r < table.rows.size(); ++r)
        addRow(t, table.rows[r], r < table.shading.size() ? table.shading[r] : QColor());
    return t;
}

} // namespace

ComparisonView::ComparisonView(const store::Result &result, const QVector<allan::AllanCurve> &before,
                               const QVector<allan::AllanCurve> &after, QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("comparisonView"));
    setWindowTitle(result.id > 0 ? tr("Comparison and verdict: result %1").arg(result.id) : tr("Comparison and verdict (not stored)"));
    setAttribute(Qt::WA_DeleteOnClose);
    const QJsonObject &o = result.coefficients;
    const report::ComparisonTables tables = report::comparisonTables(o);
    auto *column = new QVBoxLayout(this);
    m_verdict = new QLabel(o.value(QStringLiteral("verdict")).toString(), this);
    m_verdict->setObjectName(QStringLiteral("comparisonVerdict"));
    m_verdict->setWordWrap(true);
    m_verdict->setTextInteractionFlags(Qt::TextSelectableByMouse);
    const QString outcome = o.value(QStringLiteral("outcome")).toString();
    m_verdict->setStyleSheet(QStringLiteral("font-size: 14pt; font-weight: bold; padding: 8px; background: %1;")
                                 .arg(report::outcomeColour(outcome == QLatin1String("degraded")                ? QStringLiteral("fail")
                                                    : outcome == QLatin1String("no_significant_change") ? QStringLiteral("pass")
                                                                                                        : QString())
                                          .name()));
    column->addWidget(m_verdict);
    QStringList compared;
    for (const auto &v : result.parameters.value(QStringLiteral("results")).toArray())
        compared << QString::number(v.toInteger());
    m_origin = new QLabel(result.id > 0 ? tr("Result %1, computed %2 UTC by %3 with imulab %4 from results %5; the criteria are stored "
                                             "with it.")
                                              .arg(result.id)
                                              .arg(result.createdAt.left(19).replace(QLatin1Char('T'), QLatin1Char(' ')), result.createdBy,
                                                   result.softwareVersion, compared.join(QStringLiteral(", ")))
                                        : tr("Computed now from results %1 under the default criteria; not stored.")
                                              .arg(compared.join(QStringLiteral(", "))),
                          this);
    m_origin->setWordWrap(true);
    column->addWidget(m_origin);

    auto *tabs = new QTabWidget(this);
    tabs->setObjectName(QStringLiteral("comparisonTabs"));
    // The verdict's criteria first: what a manager reads.
    auto *summary = new QWidget(tabs);
    auto *summaryColumn = new QVBoxLayout(summary);
    m_criteria = tableOf(QStringLiteral("comparisonCriteria"), tables.criteria, summary, true);
    summaryColumn->addWidget(m_criteria, 1);
    m_gravity = new QLabel(tables.gravity, summary);
    m_gravity->setObjectName(QStringLiteral("comparisonGravity"));
    m_gravity->setWordWrap(true);
    summaryColumn->addWidget(m_gravity);
    tabs->addTab(summary, tr("Verdict"));
    m_calibration = tableOf(QStringLiteral("comparisonCalibration"), tables.calibration, tabs);
    auto *calibrationTab = new QWidget(tabs);
    auto *calibrationColumn = new QVBoxLayout(calibrationTab);
    calibrationColumn->addWidget(m_calibration, 1);
    m_matrix = tableOf(QStringLiteral("comparisonMatrix"), tables.matrix, calibrationTab, true);
    calibrationColumn->addWidget(m_matrix, 2);
    tabs->addTab(calibrationTab, tr("Calibration (Table 6)"));
    auto *allanTab = new QWidget(tabs);
    auto *allanColumn = new QVBoxLayout(allanTab);
    auto *plotRow = new QHBoxLayout;
    for (const auto &b : before) {
        if (!b.channel.startsWith(QLatin1String("acc")))
            continue;
        for (const auto &a : after)
            if (a.channel == b.channel) {
                auto *plot = new AllanPlot(allanTab);
                plot->setObjectName(QStringLiteral("comparisonAllan_%1").arg(b.channel));
                allan::AllanCurve cb = b, ca = a;
                cb.label = tr("%1 before").arg(b.channel);
                ca.label = tr("%1 after").arg(a.channel);
                plot->setCurves({cb, ca});
                plot->setMinimumHeight(260);
                plotRow->addWidget(plot);
                m_plots << plot;
            }
    }
    allanColumn->addLayout(plotRow, 3);
    m_allan = tableOf(QStringLiteral("comparisonAllanTable"), tables.allan, allanTab);
    m_coefficients = tableOf(QStringLiteral("comparisonCoefficients"), tables.coefficients, allanTab, true);
    auto *tablesRow = new QHBoxLayout;
    tablesRow->addWidget(m_allan, 2);
    tablesRow->addWidget(m_coefficients, 3);
    allanColumn->addLayout(tablesRow, 2);
    tabs->addTab(allanTab, tr("Allan deviation"));
    m_signal = tableOf(QStringLiteral("comparisonSignal"), tables.signal, tabs);
    tabs->addTab(m_signal, tr("Signal tests"));
    column->addWidget(tabs, 1);

    tabs->setTabEnabled(3, m_signal->rowCount() > 0);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto *copy = buttons->addButton(tr("Copy"), QDialogButtonBox::ActionRole);
    auto *csv = buttons->addButton(tr("Export CSV…"), QDialogButtonBox::ActionRole);
    connect(copy, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(text()); });
    connect(csv, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export the comparison"), QStringLiteral("comparison.csv"), tr("CSV (*.csv)"));
        QString error;
        if (!path.isEmpty() && !exportCsv(path, &error))
            m_origin->setText(error);
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    column->addWidget(buttons);
    resize(1300, 800);
}

ComparisonView *ComparisonView::open(const QString &databasePath, const store::Result &result, QWidget *parent)
{
    // The Allan curves it compared, for the overlays; the figures themselves are the stored ones.
    const QJsonObject allan = result.coefficients.value(QStringLiteral("allan")).toObject();
    QVector<allan::AllanCurve> before, after;
    QString error;
    if (allan.contains(QStringLiteral("before_result"))) {
        before = procedure::loadAllanResult(databasePath, allan.value(QStringLiteral("before_result")).toInteger(), &error)
                     .value_or(QVector<allan::AllanCurve>{});
        after = procedure::loadAllanResult(databasePath, allan.value(QStringLiteral("after_result")).toInteger(), &error)
                    .value_or(QVector<allan::AllanCurve>{});
    }
    auto *view = new ComparisonView(result, before, after, parent);
    view->show();
    return view;
}

QString ComparisonView::verdictText() const { return m_verdict->text(); }

QString ComparisonView::text() const
{
    QStringList out{tr("Verdict: %1").arg(verdictText()), m_origin->text(), QString()};
    for (const auto *t : {m_criteria, m_calibration, m_matrix, m_allan, m_coefficients, m_signal})
        if (t->rowCount() > 0)
            out << rowsOf(t, QStringLiteral("\t")) << QString();
    out << m_gravity->text();
    return out.join(QLatin1Char('\n')) + QLatin1Char('\n');
}

bool ComparisonView::exportCsv(const QString &path, QString *error) const
{
    QStringList out{QStringLiteral("verdict,\"%1\"").arg(QString(verdictText()).replace(QLatin1Char('"'), QStringLiteral("\"\""))), QString()};
    for (const auto *t : {m_criteria, m_calibration, m_matrix, m_allan, m_coefficients, m_signal})
        if (t->rowCount() > 0)
            out << rowsOf(t, QStringLiteral(",")) << QString();
    QSaveFile f(path);
    const QByteArray bytes = out.join(QLatin1Char('\n')).toUtf8();
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
        if (error)
            *error = tr("%1: cannot write: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

} // namespace imulab::ui
