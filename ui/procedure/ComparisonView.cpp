#include "procedure/ComparisonView.h"

#include "allan/AllanPlot.h"
#include "procedure/AllanResults.h"
#include "units/Units.h"

#include <QApplication>
#include <QClipboard>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHash>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QPushButton>
#include <QSaveFile>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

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

void addRow(QTableWidget *t, const QStringList &cells, const QColor &background = {})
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

QString number(const QJsonValue &v, double scale, int decimals)
{
    return v.isDouble() ? QString::number(v.toDouble() * scale, 'f', decimals) : QStringLiteral("—");
}

QColor outcomeColour(const QString &outcome)
{
    return outcome == QLatin1String("fail") ? QColor(0xf6, 0xc9, 0xc9) : outcome == QLatin1String("pass") ? QColor(0xcf, 0xec, 0xcf)
                                                                                                          : QColor(0xfb, 0xe9, 0xb0);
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

} // namespace

ComparisonView::ComparisonView(const store::Result &result, const QVector<allan::AllanCurve> &before,
                               const QVector<allan::AllanCurve> &after, QWidget *parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("comparisonView"));
    setWindowTitle(result.id > 0 ? tr("Comparison and verdict: result %1").arg(result.id) : tr("Comparison and verdict (not stored)"));
    setAttribute(Qt::WA_DeleteOnClose);
    const QJsonObject &o = result.coefficients;
    auto *column = new QVBoxLayout(this);
    m_verdict = new QLabel(o.value(QStringLiteral("verdict")).toString(), this);
    m_verdict->setObjectName(QStringLiteral("comparisonVerdict"));
    m_verdict->setWordWrap(true);
    m_verdict->setTextInteractionFlags(Qt::TextSelectableByMouse);
    const QString outcome = o.value(QStringLiteral("outcome")).toString();
    m_verdict->setStyleSheet(QStringLiteral("font-size: 14pt; font-weight: bold; padding: 8px; background: %1;")
                                 .arg(outcomeColour(outcome == QLatin1String("degraded")                ? QStringLiteral("fail")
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
    m_criteria = makeTable(QStringLiteral("comparisonCriteria"), {tr("Criterion"), tr("Outcome"), tr("Value and limit")}, summary, true);
    summaryColumn->addWidget(m_criteria, 1);
    m_gravity = new QLabel(summary);
    m_gravity->setObjectName(QStringLiteral("comparisonGravity"));
    m_gravity->setWordWrap(true);
    summaryColumn->addWidget(m_gravity);
    tabs->addTab(summary, tr("Verdict"));
    m_calibration = makeTable(QStringLiteral("comparisonCalibration"),
                              {tr("Axis"), tr("Bias before (mg)"), tr("Bias after (mg)"), tr("Change (mg)"), tr("± 1σ (mg)"),
                               tr("S before (%)"), tr("S after (%)"), tr("Change (%)")},
                              tabs);
    auto *calibrationTab = new QWidget(tabs);
    auto *calibrationColumn = new QVBoxLayout(calibrationTab);
    calibrationColumn->addWidget(m_calibration, 1);
    m_matrix = makeTable(QStringLiteral("comparisonMatrix"), {tr("Quantity"), tr("Before"), tr("After"), tr("Change"), tr("Unit")}, calibrationTab, true);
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
    m_allan = makeTable(QStringLiteral("comparisonAllanTable"),
                        {tr("Channel"), tr("Region before (s)"), tr("Region after (s)"), tr("Change"), tr("z")}, allanTab);
    m_coefficients = makeTable(QStringLiteral("comparisonCoefficients"),
                               {tr("Channel"), tr("IEEE 952"), tr("Before ± 1σ"), tr("After ± 1σ"), tr("Change"), tr("z"), tr("Unit")}, allanTab,
                               true);
    auto *tablesRow = new QHBoxLayout;
    tablesRow->addWidget(m_allan, 2);
    tablesRow->addWidget(m_coefficients, 3);
    allanColumn->addLayout(tablesRow, 2);
    tabs->addTab(allanTab, tr("Allan deviation"));
    m_signal = makeTable(QStringLiteral("comparisonSignal"),
                         {tr("Run"), tr("Amplitude before (g)"), tr("Amplitude after (g)"), tr("Change (%)"), tr("THD before (%)"),
                          tr("THD after (%)"), tr("vs reference before (%)"), tr("vs reference after (%)"), tr("Lag before (ms)"),
                          tr("Lag after (ms)")},
                         tabs);
    tabs->addTab(m_signal, tr("Signal tests"));
    column->addWidget(tabs, 1);

    fillCriteria(o.value(QStringLiteral("criteria")).toArray());
    fillCalibration(o);
    fillAllan(o);
    for (const auto &v : o.value(QStringLiteral("signal_tests")).toArray()) {
        const QJsonObject s = v.toObject();
        addRow(m_signal, {s.value(QStringLiteral("run")).toString(), number(s.value(QStringLiteral("amplitude_before")), 1 / units::kStandardGravity, 5),
                          number(s.value(QStringLiteral("amplitude_after")), 1 / units::kStandardGravity, 5),
                          number(s.value(QStringLiteral("amplitude_change")), 100, 2), number(s.value(QStringLiteral("thd_before")), 100, 3),
                          number(s.value(QStringLiteral("thd_after")), 100, 3), number(s.value(QStringLiteral("reference_error_before")), 100, 2),
                          number(s.value(QStringLiteral("reference_error_after")), 100, 2), number(s.value(QStringLiteral("delay_before_s")), 1000, 2),
                          number(s.value(QStringLiteral("delay_after_s")), 1000, 2)});
    }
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

void ComparisonView::fillCriteria(const QJsonArray &criteria)
{
    for (const auto &v : criteria) {
        const QJsonObject c = v.toObject();
        const QString outcome = c.value(QStringLiteral("outcome")).toString();
        addRow(m_criteria, {c.value(QStringLiteral("name")).toString(), outcome, c.value(QStringLiteral("text")).toString()},
               outcomeColour(outcome));
    }
}

void ComparisonView::fillCalibration(const QJsonObject &o)
{
    const QJsonObject c = o.value(QStringLiteral("calibration")).toObject();
    const double mg = 1 / units::kMilliG;
    for (const auto &v : c.value(QStringLiteral("axes")).toArray()) {
        const QJsonObject a = v.toObject();
        addRow(m_calibration, {a.value(QStringLiteral("axis")).toString(), number(a.value(QStringLiteral("bias_before")), mg, 3),
                               number(a.value(QStringLiteral("bias_after")), mg, 3), number(a.value(QStringLiteral("bias_change")), mg, 3),
                               number(a.value(QStringLiteral("bias_change_sigma")), mg, 3), number(a.value(QStringLiteral("scale_before")), 100, 3),
                               number(a.value(QStringLiteral("scale_after")), 100, 3), number(a.value(QStringLiteral("scale_change")), 100, 3)});
    }
    if (!c.isEmpty())
        addRow(m_calibration,
               {tr("spread (n − 1)"), number(c.value(QStringLiteral("bias_spread_before")), mg, 3), number(c.value(QStringLiteral("bias_spread_after")), mg, 3),
                QString(), QString(), number(c.value(QStringLiteral("scale_spread_before")), 100, 3),
                number(c.value(QStringLiteral("scale_spread_after")), 100, 3), QString()},
               QColor(0xe8, 0xee, 0xf6));
    // The sensitivity matrix (the unit's own: M_ij, axis i per m/s² along j), the angles, the gyro biases.
    const char *const kPairs[] = {"xy", "xz", "yz"};
    const auto triples = [&](const char *key, const QString &label, double scale, int decimals, const QString &unit, bool matrix,
                             bool pairs = false) {
        const QJsonObject part = c.value(QLatin1String(key)).toObject();
        if (part.isEmpty())
            return;
        const auto cell = [&](const QJsonValue &v, int i, int j) {
            const QJsonValue x = matrix ? v.toArray().at(i).toArray().at(j) : v.toArray().at(j);
            return number(x, scale, decimals);
        };
        for (int i = 0; i < (matrix ? 3 : 1); ++i)
            for (int j = 0; j < 3; ++j)
                addRow(m_matrix, {matrix ? QStringLiteral("%1 %2%3").arg(label).arg(QLatin1Char("xyz"[i])).arg(QLatin1Char("xyz"[j]))
                                  : pairs  ? QStringLiteral("%1 %2").arg(label, QLatin1String(kPairs[j]))
                                           : QStringLiteral("%1 %2").arg(label).arg(QLatin1Char("xyz"[j])),
                                  cell(part.value(QStringLiteral("before")), i, j), cell(part.value(QStringLiteral("after")), i, j),
                                  cell(part.value(QStringLiteral("change")), i, j), unit});
    };
    triples("M", tr("M"), 1, 6, QString(), true);
    triples("misalignment_deg", tr("misalignment"), 1, 4, tr("°"), false);
    triples("non_orthogonality_deg", tr("non-orthogonality"), 1, 4, tr("°"), false, true);
    triples("gyro_bias", tr("gyro bias"), 180 / 3.14159265358979323846 * 3600, 2, tr("°/h"), false);
    const QJsonObject g = o.value(QStringLiteral("gravity")).toObject();
    m_gravity->setText(g.isEmpty() ? tr("Corrected gravity: no static recording with a calibration of the same phase.")
                                   : tr("Corrected gravity (mean |a| of the first %1 of each static recording): before %2 → %3 m/s², "
                                        "after %4 → %5 m/s², local g %6 m/s².")
                                         .arg(tr("%1 s").arg(g.value(QStringLiteral("seconds")).toDouble()))
                                         .arg(number(g.value(QStringLiteral("before_raw")), 1, 4), number(g.value(QStringLiteral("before_corrected")), 1, 4),
                                              number(g.value(QStringLiteral("after_raw")), 1, 4), number(g.value(QStringLiteral("after_corrected")), 1, 4),
                                              number(g.value(QStringLiteral("local")), 1, 4)));
}

void ComparisonView::fillAllan(const QJsonObject &o)
{
    const QJsonObject a = o.value(QStringLiteral("allan")).toObject();
    for (const auto &v : a.value(QStringLiteral("axes")).toArray()) {
        const QJsonObject x = v.toObject();
        // Each IEEE 952 coefficient before and after, in the channel's SI unit.
        const QString column = x.value(QStringLiteral("column")).toString();
        const bool gyro = column.startsWith(QLatin1String("gyro"));
        const QHash<QString, QString> unit{{QStringLiteral("Q"), gyro ? tr("rad") : tr("m/s")},
                                           {QStringLiteral("N"), gyro ? tr("rad/s/√Hz") : tr("m/s²/√Hz")},
                                           {QStringLiteral("B"), gyro ? tr("rad/s") : tr("m/s²")},
                                           {QStringLiteral("K"), gyro ? tr("rad/s/√s") : tr("m/s²/√s")},
                                           {QStringLiteral("R"), gyro ? tr("rad/s²") : tr("m/s³")}};
        const auto g4 = [](const QJsonValue &v) { return v.isDouble() ? QString::number(v.toDouble(), 'g', 4) : QStringLiteral("—"); };
        const double limit = o.value(QStringLiteral("criteria_used")).toObject().value(QStringLiteral("coefficient_sigmas")).toDouble(3);
        for (const auto &c : x.value(QStringLiteral("coefficients")).toArray()) {
            const QJsonObject k = c.toObject();
            const bool resolved = k.value(QStringLiteral("resolved")).toBool();
            const double z = k.value(QStringLiteral("z")).toDouble();
            addRow(m_coefficients,
                   {column, k.value(QStringLiteral("name")).toString(),
                    QStringLiteral("%1 ± %2").arg(g4(k.value(QStringLiteral("before"))), g4(k.value(QStringLiteral("sigma_before")))),
                    QStringLiteral("%1 ± %2").arg(g4(k.value(QStringLiteral("after"))), g4(k.value(QStringLiteral("sigma_after")))),
                    g4(k.value(QStringLiteral("change"))), resolved ? QString::number(z, 'f', 1) : tr("not resolved"),
                    unit.value(k.value(QStringLiteral("name")).toString())},
                   resolved && std::fabs(z) > limit ? outcomeColour(QStringLiteral("fail")) : QColor());
        }
        const auto width = [&](const char *w, const char *s) {
            return x.contains(QLatin1String(w)) ? QStringLiteral("%1 ± %2").arg(number(x.value(QLatin1String(w)), 1, 0), number(x.value(QLatin1String(s)), 1, 0))
                                                : tr("no region");
        };
        addRow(m_allan, {x.value(QStringLiteral("column")).toString(), width("region_before_s", "region_before_sigma_s"),
                         width("region_after_s", "region_after_sigma_s"),
                         x.contains(QStringLiteral("region_change"))
                             ? QStringLiteral("%1 %%2").arg(number(x.value(QStringLiteral("region_change")), 100, 0),
                                                            x.value(QStringLiteral("significant")).toBool() ? tr(" (significant)") : QString())
                             : QString(),
                         number(x.value(QStringLiteral("region_z")), 1, 1)});
    }
    if (a.contains(QStringLiteral("mean_region_before_s")))
        addRow(m_allan,
               {tr("mean of the accelerometers"), number(a.value(QStringLiteral("mean_region_before_s")), 1, 0),
                number(a.value(QStringLiteral("mean_region_after_s")), 1, 0), QStringLiteral("%1 %").arg(number(a.value(QStringLiteral("mean_region_change")), 100, 0)),
                number(a.value(QStringLiteral("mean_region_z")), 1, 1)},
               QColor(0xe8, 0xee, 0xf6));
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
