#pragma once

#include "analysis/vibration/Profile.h"
#include "procedure/vibration/Schedule.h"

#include <QJsonObject>

#include <optional>

/// The profiles a campaign's vibration step runs, kept in its parameters: a profile of its own per
/// kind of section (`profiles`: {"functional": …, "endurance": …}, the form of ProfileJson), else the
/// preset it names (`profile`: "paper" holds a functional and an endurance profile).
namespace imulab::procedure::vibration {

/// "functional" or "endurance": the key a section's profile is kept under.
QString profileKey(SectionKind kind);

/// The profile the sections of `kind` run, its section duration the plan's; nullopt with why.
std::optional<::imulab::vibration::Profile> sectionProfile(const QJsonObject &parameters, SectionKind kind, QString *error);

/// `parameters` with `profile` kept for the sections of `kind` (both functional ones for a functional).
QJsonObject withSectionProfile(QJsonObject parameters, SectionKind kind, const ::imulab::vibration::Profile &profile);

} // namespace imulab::procedure::vibration
