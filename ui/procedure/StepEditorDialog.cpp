#include "procedure/StepEditorDialog.h"

#include "procedure/CampaignTemplate.h"
#include "procedure/StepParameters.h"
#include "units/Duration.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace imulab::ui {

namespace {

const QStringList kFaces{QStringLiteral("+x"), QStringLiteral("-x"), QStringLiteral("+y"),
                         QStringLiteral("-y"), QStringLiteral("+z"), QStringLiteral("-z")};
const QStringList kAxes{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};

/// Seconds are typed as durations ("20 min"); a rate per second is a number.
bool isDuration(const QString &key) { return key.endsWith(QLatin1String("_s")) && !key.endsWith(QLatin1String("_per_s")); }

/// What a key is called on the form, with the unit a number is typed in.
QString label(const QString &key)
{
    static const QHash<QString, const char *> names{
        {QStringLiteral("dwell_s"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Dwell per face")},
        {QStringLiteral("transition_s"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Turn between faces")},
        {QStringLiteral("faces"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Faces up, in order")},
        {QStringLiteral("warmup_s"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Warm-up, unit powered")},
        {QStringLiteral("duration_s"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Duration")},
        {QStringLiteral("rate_hz"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Sample rate (Hz)")},
        {QStringLiteral("face"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Face up")},
        {QStringLiteral("c"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Region factor c (× σ_min)")},
        {QStringLiteral("gravity_window_s"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Gravity check window")},
        {QStringLiteral("profile"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Vibration profile")},
        {QStringLiteral("axis_mapping"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Shaker axis drives IMU axis")},
        {QStringLiteral("name"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Name")},
        {QStringLiteral("kind"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Kind")},
        {QStringLiteral("axis"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Axis")},
        {QStringLiteral("amplitude_g"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Amplitude (g)")},
        {QStringLiteral("frequency_hz"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Frequency (Hz)")},
        {QStringLiteral("f1_hz"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "From (Hz)")},
        {QStringLiteral("f2_hz"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "To (Hz)")},
        {QStringLiteral("rate_hz_per_s"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Sweep rate (Hz/s)")},
        // The comparison's verdict criteria.
        {QStringLiteral("bias_spread_ratio"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Bias spread, after/before at most (×)")},
        {QStringLiteral("scale_spread_ratio"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Scale-factor spread, after/before at most (×)")},
        {QStringLiteral("static_precision"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Largest bias change (m/s², the static precision)")},
        {QStringLiteral("region_change"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Region width change, ± at most (fraction)")},
        {QStringLiteral("region_sigmas"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "…and significant beyond (σ)")},
        {QStringLiteral("coefficient_sigmas"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Coefficient change at most (σ)")},
        {QStringLiteral("signal_amplitude_change"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Signal-test amplitude change, ± at most (fraction)")},
        {QStringLiteral("signal_thd"), QT_TRANSLATE_NOOP("imulab::ui::StepEditorDialog", "Signal-test THD after at most (fraction)")},
    };
    const auto it = names.find(key);
    return it == names.end() ? key : QCoreApplication::translate("imulab::ui::StepEditorDialog", it.value());
}

/// A number as typed: in the user's locale or with a point; the text itself when it is none, so
/// the check names what was typed.
QJsonValue numberOf(const QString &text, bool duration)
{
    if (duration) {
        if (const auto d = units::parseDuration(text))
            return *d;
        return text;
    }
    bool ok = false;
    double v = QLocale().toDouble(text.trimmed(), &ok);
    if (!ok)
        v = QLocale::c().toDouble(text.trimmed(), &ok);
    return ok ? QJsonValue(v) : QJsonValue(text);
}

QString textOf(const QJsonValue &v, bool duration)
{
    if (v.isDouble())
        return duration ? units::formatDurationExact(v.toDouble()) : QLocale().toString(v.toDouble(), 'g', QLocale::FloatingPointShortest);
    return v.toString();
}

/// Whether a run of this kind (sweep or sine) has the column `key`: a sine has no sweep law, a
/// sweep no single frequency.
bool runHas(const QString &key, bool sweep)
{
    if (sweep)
        return key != QLatin1String("frequency_hz");
    return key != QLatin1String("f1_hz") && key != QLatin1String("f2_hz") && key != QLatin1String("rate_hz_per_s");
}

QComboBox *choice(const QStringList &items, const QString &current, QWidget *parent)
{
    auto *box = new QComboBox(parent);
    box->addItems(items);
    box->setCurrentText(current);
    return box;
}

} // namespace

StepEditorDialog::StepEditorDialog(int position, store::StepKind kind, const QJsonObject &parameters,
                                   const QString &templateName, QWidget *parent)
    : QDialog(parent), m_position(position), m_kind(kind), m_original(parameters), m_templateName(templateName)
{
    setObjectName(QStringLiteral("stepEditor"));
    setWindowTitle(tr("Step %1: %2 — parameters").arg(position).arg(procedure::stepTitle(kind)));
    auto *column = new QVBoxLayout(this);
    m_form = new QFormLayout;
    column->addLayout(m_form);
    if (kind == store::StepKind::SignalTests || kind == store::StepKind::SignalTestsAfter)
        m_tableKey = QStringLiteral("runs");
    else if (kind == store::StepKind::Vibration)
        m_tableKey = QStringLiteral("sections");
    buildForm();
    if (!m_tableKey.isEmpty())
        buildTable();
    column->addLayout([&] {
        auto *row = new QHBoxLayout;
        m_planned = new QLabel(this);
        m_planned->setObjectName(QStringLiteral("stepEditorPlanned"));
        row->addWidget(m_planned, 1);
        auto *reset = new QPushButton(tr("Template defaults"), this);
        reset->setObjectName(QStringLiteral("stepEditorReset"));
        reset->setToolTip(tr("The %1 template's parameters for this step, replacing what is here").arg(templateName));
        connect(reset, &QPushButton::clicked, this, &StepEditorDialog::resetToDefaults);
        row->addWidget(reset);
        return row;
    }());
    m_problemsLabel = new QLabel(this);
    m_problemsLabel->setObjectName(QStringLiteral("stepEditorProblems"));
    m_problemsLabel->setWordWrap(true);
    m_problemsLabel->setStyleSheet(QStringLiteral("color: #b00020;"));
    column->addWidget(m_problemsLabel);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    column->addWidget(m_buttons);
    revalidate();
    resize(m_table ? QSize(980, 560) : QSize(520, 300));
}

void StepEditorDialog::buildForm()
{
    for (auto it = m_original.begin(); it != m_original.end(); ++it) {
        const QString key = it.key();
        if (key == m_tableKey || key == QLatin1String("profiles")) // the table's, or kept as they are
            continue;
        QWidget *field = nullptr;
        if (key == QLatin1String("criteria")) {
            // One line per criterion of the verdict, numbers as the others.
            const QJsonObject criteria = it.value().toObject();
            for (auto c = criteria.begin(); c != criteria.end(); ++c) {
                auto *edit = new QLineEdit(textOf(c.value(), false), this);
                edit->setObjectName(QStringLiteral("param_criteria_") + c.key());
                connect(edit, &QLineEdit::textChanged, this, &StepEditorDialog::revalidate);
                m_form->addRow(label(c.key()), edit);
            }
            continue;
        }
        if (key == QLatin1String("face")) {
            auto *box = choice(kFaces, it.value().toString(), this);
            connect(box, &QComboBox::currentTextChanged, this, &StepEditorDialog::revalidate);
            field = box;
        } else if (key == QLatin1String("axis_mapping")) {
            field = new QWidget(this);
            auto *row = new QHBoxLayout(field);
            row->setContentsMargins(0, 0, 0, 0);
            for (const QString &axis : kAxes) {
                row->addWidget(new QLabel(tr("%1 →").arg(axis), field));
                auto *box = choice(kFaces, it.value().toObject().value(axis).toString(), field);
                box->setObjectName(QStringLiteral("param_axis_mapping_") + axis);
                connect(box, &QComboBox::currentTextChanged, this, &StepEditorDialog::revalidate);
                row->addWidget(box);
            }
            row->addStretch(1);
        } else {
            auto *edit = new QLineEdit(this);
            if (key == QLatin1String("faces")) {
                QStringList faces;
                for (const auto &f : it.value().toArray())
                    faces << f.toString();
                edit->setText(faces.join(QStringLiteral(", ")));
                edit->setToolTip(tr("Each of %1 once, comma-separated, in the order the unit is turned").arg(kFaces.join(QStringLiteral(" "))));
            } else {
                edit->setText(textOf(it.value(), isDuration(key)));
                if (isDuration(key))
                    edit->setToolTip(tr("A duration: 90 s, 20 min, 1 h 30 min, 12 h"));
            }
            connect(edit, &QLineEdit::textChanged, this, &StepEditorDialog::revalidate);
            field = edit;
        }
        if (field->objectName().isEmpty())
            field->setObjectName(QStringLiteral("param_") + key);
        m_form->addRow(label(key), field);
    }
}

void StepEditorDialog::buildTable()
{
    m_tableColumns = m_tableKey == QLatin1String("runs")
                         ? QStringList{"name", "kind", "axis", "amplitude_g", "frequency_hz", "f1_hz", "f2_hz", "rate_hz_per_s", "duration_s"}
                         : QStringList{"axis", "kind", "duration_s"};
    m_table = new QTableWidget(0, int(m_tableColumns.size()), this);
    m_table->setObjectName(QStringLiteral("stepEditorTable"));
    QStringList headers;
    for (const auto &k : m_tableColumns)
        headers << label(k);
    m_table->setHorizontalHeaderLabels(headers);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch); // the name, or the axis
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    connect(m_table, &QTableWidget::itemChanged, this, [this](QTableWidgetItem *item) {
        if (m_filling)
            return;
        followSweepLaw(item->row());
        revalidate();
    });
    auto *box = qobject_cast<QVBoxLayout *>(layout());
    box->addWidget(new QLabel(m_tableKey == QLatin1String("runs") ? tr("Runs, in the order they are done:")
                                                                  : tr("Shaker sections, in the order they run:"),
                              this));
    box->addWidget(m_table, 1);
    auto *row = new QHBoxLayout;
    const auto button = [&](const QString &text, const char *name, auto slot) {
        auto *b = new QPushButton(text, this);
        b->setObjectName(QLatin1String(name));
        connect(b, &QPushButton::clicked, this, slot);
        row->addWidget(b);
    };
    button(tr("Add"), "stepEditorAdd", [this] { addRow(); });
    button(tr("Remove"), "stepEditorRemove", [this] { removeSelectedRow(); });
    button(tr("Up"), "stepEditorUp", [this] { moveSelectedRow(-1); });
    button(tr("Down"), "stepEditorDown", [this] { moveSelectedRow(1); });
    row->addStretch(1);
    box->addLayout(row);
    fillTable(m_original.value(m_tableKey).toArray());
}

void StepEditorDialog::fillTable(const QJsonArray &rows)
{
    m_filling = true;
    m_table->setRowCount(0);
    for (const auto &v : rows) {
        const QJsonObject o = v.toObject();
        const int r = m_table->rowCount();
        m_table->insertRow(r);
        const bool sweep = o.value(QStringLiteral("kind")).toString() == QLatin1String("sweep");
        for (int c = 0; c < m_tableColumns.size(); ++c) {
            const QString &key = m_tableColumns[c];
            if (key == QLatin1String("axis") || key == QLatin1String("kind")) {
                const QStringList items = key == QLatin1String("axis")              ? kAxes
                                          : m_tableKey == QLatin1String("runs") ? QStringList{"sine", "sweep"}
                                                                                   : QStringList{"functional", "endurance"};
                auto *box = choice(items, o.value(key).toString(), m_table);
                const bool runKind = key == QLatin1String("kind") && m_tableKey == QLatin1String("runs");
                connect(box, &QComboBox::currentTextChanged, this, [this, r, runKind] {
                    if (runKind) // the row shows the cells its new kind has (after this signal returns)
                        QMetaObject::invokeMethod(this, [this, r] { changeRunKind(r); }, Qt::QueuedConnection);
                    else
                        revalidate();
                });
                m_table->setCellWidget(r, c, box);
                continue;
            }
            const bool notHere = m_tableKey == QLatin1String("runs") && !runHas(key, sweep);
            auto *item = new QTableWidgetItem(notHere ? QString() : textOf(o.value(key), isDuration(key)));
            if (notHere || (sweep && key == QLatin1String("duration_s"))) {
                item->setFlags(item->flags() & ~Qt::ItemIsEditable);
                item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
                if (!notHere)
                    item->setToolTip(tr("Up and back at the sweep rate"));
            }
            m_table->setItem(r, c, item);
        }
    }
    m_filling = false;
}

QJsonArray StepEditorDialog::tableRows() const
{
    QJsonArray rows;
    for (int r = 0; r < m_table->rowCount(); ++r) {
        QJsonObject o;
        const auto *kindBox = qobject_cast<QComboBox *>(m_table->cellWidget(r, int(m_tableColumns.indexOf(QStringLiteral("kind")))));
        const bool sweep = kindBox && kindBox->currentText() == QLatin1String("sweep");
        for (int c = 0; c < m_tableColumns.size(); ++c) {
            const QString &key = m_tableColumns[c];
            if (const auto *box = qobject_cast<QComboBox *>(m_table->cellWidget(r, c))) {
                o.insert(key, box->currentText());
                continue;
            }
            const QTableWidgetItem *item = m_table->item(r, c);
            if (!item)
                continue;
            if (m_tableKey == QLatin1String("runs") && !runHas(key, sweep))
                continue;
            o.insert(key, key == QLatin1String("name") ? QJsonValue(item->text().trimmed()) : numberOf(item->text(), isDuration(key)));
        }
        rows.append(o);
    }
    return rows;
}

void StepEditorDialog::changeRunKind(int row)
{
    QJsonArray rows = tableRows();
    if (row >= rows.size())
        return;
    // The kind's own values from the template's first run of that kind, where the row has none.
    QJsonObject o = rows[row].toObject();
    const QString kind = o.value(QStringLiteral("kind")).toString();
    for (const auto &t : procedure::defaultParameters(m_kind, m_templateName).value(m_tableKey).toArray()) {
        const QJsonObject model = t.toObject();
        if (model.value(QStringLiteral("kind")).toString() != kind)
            continue;
        for (auto it = model.begin(); it != model.end(); ++it)
            if (!o.value(it.key()).isDouble() && it.value().isDouble())
                o.insert(it.key(), it.value());
        break;
    }
    rows[row] = o;
    fillTable(rows);
    followSweepLaw(row);
    revalidate();
}

void StepEditorDialog::followSweepLaw(int row)
{
    if (m_tableKey != QLatin1String("runs") || row < 0 || row >= m_table->rowCount())
        return;
    const QJsonObject o = tableRows().at(row).toObject();
    if (o.value(QStringLiteral("kind")).toString() != QLatin1String("sweep"))
        return;
    const double f1 = o.value(QStringLiteral("f1_hz")).toDouble(), f2 = o.value(QStringLiteral("f2_hz")).toDouble();
    const double rate = o.value(QStringLiteral("rate_hz_per_s")).toDouble();
    if (!(f1 > 0 && f2 > 0 && rate > 0))
        return;
    m_filling = true;
    if (QTableWidgetItem *d = m_table->item(row, int(m_tableColumns.indexOf(QStringLiteral("duration_s")))))
        d->setText(units::formatDurationExact(procedure::sweepSeconds(f1, f2, rate)));
    m_filling = false;
}

QJsonObject StepEditorDialog::parameters() const
{
    QJsonObject p = m_original;
    for (auto it = m_original.begin(); it != m_original.end(); ++it) {
        const QString key = it.key();
        if (key == QLatin1String("criteria")) {
            QJsonObject criteria = it.value().toObject();
            for (auto c = criteria.begin(); c != criteria.end(); ++c)
                if (const auto *edit = findChild<QLineEdit *>(QStringLiteral("param_criteria_") + c.key()))
                    c.value() = numberOf(edit->text(), false);
            p.insert(key, criteria);
        } else if (key == QLatin1String("axis_mapping")) {
            QJsonObject mapping;
            for (const QString &axis : kAxes)
                if (const auto *box = findChild<QComboBox *>(QStringLiteral("param_axis_mapping_") + axis))
                    mapping.insert(axis, box->currentText());
            p.insert(key, mapping);
        } else if (const auto *box = findChild<QComboBox *>(QStringLiteral("param_") + key)) {
            p.insert(key, box->currentText());
        } else if (const auto *edit = findChild<QLineEdit *>(QStringLiteral("param_") + key)) {
            if (key == QLatin1String("faces")) {
                QJsonArray faces;
                for (const QString &f : edit->text().split(QLatin1Char(','), Qt::SkipEmptyParts))
                    faces.append(f.trimmed());
                p.insert(key, faces);
            } else if (key == QLatin1String("profile")) {
                p.insert(key, edit->text().trimmed());
            } else {
                p.insert(key, numberOf(edit->text(), isDuration(key)));
            }
        }
    }
    if (m_table)
        p.insert(m_tableKey, tableRows());
    return p;
}

bool StepEditorDialog::setFieldText(const QString &key, const QString &text)
{
    if (auto *box = findChild<QComboBox *>(QStringLiteral("param_") + key)) {
        box->setCurrentText(text);
        return box->currentText() == text;
    }
    auto *edit = findChild<QLineEdit *>(QStringLiteral("param_") + key);
    if (!edit)
        return false;
    edit->setText(text);
    return true;
}

void StepEditorDialog::addRow()
{
    QJsonArray rows = tableRows();
    const int from = m_table->currentRow() >= 0 ? m_table->currentRow() : 0;
    QJsonObject row = rows.isEmpty() ? procedure::defaultParameters(m_kind, m_templateName).value(m_tableKey).toArray().first().toObject()
                                     : rows[from].toObject();
    if (row.contains(QStringLiteral("name"))) { // a name of its own: "… (2)", "… (3)"
        const QString base = row.value(QStringLiteral("name")).toString();
        QStringList names;
        for (const auto &r : rows)
            names << r.toObject().value(QStringLiteral("name")).toString();
        QString name = base;
        for (int n = 2; names.contains(name); ++n)
            name = QStringLiteral("%1 (%2)").arg(base).arg(n);
        row.insert(QStringLiteral("name"), name);
    }
    const int at = rows.isEmpty() ? 0 : from + 1;
    rows.insert(at, row);
    fillTable(rows);
    m_table->selectRow(at);
    revalidate();
}

void StepEditorDialog::removeSelectedRow()
{
    const int r = m_table->currentRow();
    if (r < 0)
        return;
    QJsonArray rows = tableRows();
    rows.removeAt(r);
    fillTable(rows);
    m_table->selectRow(std::min(r, int(rows.size()) - 1));
    revalidate();
}

void StepEditorDialog::moveSelectedRow(int by)
{
    const int r = m_table->currentRow(), to = r + by;
    QJsonArray rows = tableRows();
    if (r < 0 || to < 0 || to >= rows.size())
        return;
    const QJsonValue v = rows.takeAt(r);
    rows.insert(to, v);
    fillTable(rows);
    m_table->selectRow(to);
    revalidate();
}

void StepEditorDialog::resetToDefaults()
{
    const QJsonObject d = procedure::defaultParameters(m_kind, m_templateName);
    for (auto it = d.begin(); it != d.end(); ++it) {
        const QString key = it.key();
        if (key == m_tableKey) {
            fillTable(it.value().toArray());
        } else if (key == QLatin1String("axis_mapping")) {
            for (const QString &axis : kAxes)
                if (auto *box = findChild<QComboBox *>(QStringLiteral("param_axis_mapping_") + axis))
                    box->setCurrentText(it.value().toObject().value(axis).toString());
        } else if (key == QLatin1String("faces")) {
            QStringList faces;
            for (const auto &f : it.value().toArray())
                faces << f.toString();
            setFieldText(key, faces.join(QStringLiteral(", ")));
        } else {
            setFieldText(key, textOf(it.value(), isDuration(key)));
        }
    }
    revalidate();
}

void StepEditorDialog::revalidate()
{
    if (m_filling || !m_buttons)
        return;
    const QJsonObject p = parameters();
    m_problems = procedure::checkStepParameters(m_kind, p);
    m_problemsLabel->setText(m_problems.join(QLatin1Char('\n')));
    m_problemsLabel->setVisible(!m_problems.isEmpty());
    m_planned->setText(tr("Planned on the bench clock: %1").arg(units::formatDuration(procedure::plannedSeconds(m_kind, p))));
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(m_problems.isEmpty());
}

} // namespace imulab::ui
