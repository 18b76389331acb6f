#include "procedure/vibration/StepProfiles.h"

#include "analysis/vibration/Presets.h"
#include "analysis/vibration/ProfileJson.h"
#include "procedure/vibration/Tracker.h"

#include <QCoreApplication>

namespace imulab::procedure::vibration {

namespace {
QString tr(const char *s) { return QCoreApplication::translate("imulab::procedure::vibration::StepProfiles", s); }
} // namespace

QString profileKey(SectionKind kind)
{
    return kind == SectionKind::Endurance ? QStringLiteral("endurance") : QStringLiteral("functional");
}

std::optional<::imulab::vibration::Profile> sectionProfile(const QJsonObject &parameters, SectionKind kind, QString *error)
{
    std::optional<::imulab::vibration::Profile> profile;
    const QJsonObject own = parameters.value(QStringLiteral("profiles")).toObject().value(profileKey(kind)).toObject();
    QString why;
    if (!own.isEmpty()) {
        profile = ::imulab::vibration::profileFromJson(own, &why);
        if (!profile) {
            if (error)
                *error = tr("the step's %1 profile: %2").arg(profileKey(kind), why);
            return std::nullopt;
        }
    } else {
        const QString name = parameters.value(QStringLiteral("profile")).toString();
        const auto presets = ::imulab::vibration::preset(name);
        if (presets.empty()) {
            if (error)
                *error = tr("the step names the profile \"%1\", which is not a built-in one (%2)")
                             .arg(name, ::imulab::vibration::presetNames().join(QStringLiteral(", ")));
            return std::nullopt;
        }
        profile = presets.size() > 1 && kind == SectionKind::Endurance ? presets[1] : presets.front();
    }
    // Sweeps per section follow the plan, not the duration the profile was written for.
    if (const auto plan = planOfStep(parameters, &why))
        for (const auto &s : plan->sections)
            if (profileKey(s.kind) == profileKey(kind)) {
                profile->sectionDurationS = s.plannedSeconds;
                break;
            }
    return profile;
}

QJsonObject withSectionProfile(QJsonObject parameters, SectionKind kind, const ::imulab::vibration::Profile &profile)
{
    QJsonObject profiles = parameters.value(QStringLiteral("profiles")).toObject();
    profiles.insert(profileKey(kind), ::imulab::vibration::toJson(profile));
    parameters.insert(QStringLiteral("profiles"), profiles);
    return parameters;
}

} // namespace imulab::procedure::vibration
