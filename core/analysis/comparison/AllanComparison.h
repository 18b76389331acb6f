#pragma once

#include "analysis/allan/AllanCurve.h"

#include <QString>

#include <optional>
#include <vector>

namespace imulab::comparison {

/// A bias-instability region (paper §6) with the uncertainty of its width.
struct RegionEstimate
{
    allan::BiasInstabilityRegion region;
    double widthSigma = 0; ///< s, 1σ of the width from the curve's own confidence intervals
    int draws = 0;         ///< the bootstrap draws that had a region
};

/// The region of `rows` below c·σ_min and how uncertain its width is: a parametric bootstrap that
/// bends the curve by each τ's own uncertainty (log σ with the spread 1/√(2·EDF) of its χ²
/// distribution, or of its interval when no EDF is known), the errors of τ within a factor of 2 of
/// each other drawn together (overlapping estimates share their samples), finds the region again in
/// each draw and takes the standard deviation of the widths. Deterministic for a seed. Nullopt when
/// the curve has no region (no minimum inside it).
std::optional<RegionEstimate> regionWithUncertainty(const std::vector<allan::AllanRow> &rows, double c, int draws = 400,
                                                    unsigned seed = 1);

/// One IEEE 952 coefficient before and after, and whether the change exceeds its uncertainty.
struct CoefficientChange
{
    QString name; ///< "Q", "N", "B", "K", "R" (IEEE 952)
    double before = 0, after = 0, sigmaBefore = 0, sigmaAfter = 0;
    bool resolved = false; ///< both fits resolved the term, in the same model (else no z)
    double z = 0;          ///< (after − before) / √(σ_before² + σ_after²)
};

/// One channel's Allan deviation before and after the vibration.
struct AllanChannelComparison
{
    QString column;
    std::optional<RegionEstimate> before, after;
    double regionChange = 0; ///< width after / width before − 1 (when both exist)
    double regionZ = 0;      ///< (width after − before) / √(σ_before² + σ_after²)
    std::vector<CoefficientChange> coefficients;
    bool sameModel = false; ///< both fits kept the same terms (else no coefficient is compared)
    [[nodiscard]] bool hasRegions() const { return before && after && before->region.width > 0; }
};

AllanChannelComparison compareAllanCurves(const allan::AllanCurve &before, const allan::AllanCurve &after, double c);

/// The paper's figure: the region width averaged over the channels given, before and after, its
/// change and z (the mean's σ from the channels' σ, taken as independent).
struct MeanRegionChange
{
    double before = 0, after = 0, sigmaBefore = 0, sigmaAfter = 0, change = 0, z = 0;
    int channels = 0;
    bool open = false;       ///< a region runs off an end of its curve: its width is the record's, not the unit's
    bool sigmaKnown = false; ///< the widths' uncertainty could be drawn (else z means nothing)
};
std::optional<MeanRegionChange> meanRegionChange(const std::vector<AllanChannelComparison> &channels);

} // namespace imulab::comparison
