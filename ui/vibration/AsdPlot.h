#pragma once

#include "analysis/vibration/ControlSpectrum.h"
#include "analysis/vibration/Profile.h"

#include <QVector>
#include <QWidget>

#include <optional>

class QCustomPlot;

namespace imulab::ui {

/// Log-log ASD plot of a vibration profile: the profile (background with its narrow-band plateaus),
/// its ±alarm and ±abort lines, the narrow bands' sweep ranges shaded and, when a control spectrum is
/// given, that spectrum over it with the lines beyond alarm or abort marked. The tolerance lines follow
/// the comparison's convention (ControlSpectrum.h): above the envelope, below the background.
class AsdPlot : public QWidget
{
    Q_OBJECT
public:
    explicit AsdPlot(QWidget *parent = nullptr);

    void setProfile(const vibration::Profile &profile);
    /// Draws `control` over the profile and marks its out-of-tolerance lines; nullopt removes it.
    void setControl(const std::optional<vibration::ControlSpectrum> &control);

    [[nodiscard]] QCustomPlot *plot() const { return m_plot; }
    [[nodiscard]] const std::optional<vibration::ControlComparison> &comparison() const { return m_comparison; }

    /// Writes the plot as PNG (raster, 2× scale) or PDF (vector), by the file's suffix.
    bool exportTo(const QString &path, QString *error);

    /// The profile's outline, frequency by frequency: steps at the narrow bands' edges (a frequency
    /// appears twice there), log-log lines between breakpoints. `factor` scales the upper (envelope)
    /// or, with `lower`, the background outline.
    static void outline(const vibration::Profile &p, double factor, bool lower, QVector<double> &f, QVector<double> &asd);

private:
    void rebuild();

    QCustomPlot *m_plot;
    std::optional<vibration::Profile> m_profile;
    std::optional<vibration::ControlSpectrum> m_control;
    std::optional<vibration::ControlComparison> m_comparison;
};

} // namespace imulab::ui
