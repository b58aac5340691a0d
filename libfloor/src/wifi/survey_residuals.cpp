// SPDX-License-Identifier: GPL-3.0-or-later
// The models' residuals at the survey places (what the survey correction krigs) and the scores of
// models, corrected or not, on held-out places.
#include <libfloor/wifi/residual_kriging.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace libfloor {
namespace {

void checkSizes(const std::vector<AccessPointModel>& models, const std::vector<std::size_t>& readingsOf,
                const ObservationSet& observations) {
    if (readingsOf.size() != models.size())
        throw std::invalid_argument("survey residuals: " + std::to_string(readingsOf.size()) + " reading indices for " +
                                    std::to_string(models.size()) + " models");
    for (std::size_t index : readingsOf)
        if (index >= observations.readings.size())
            throw std::invalid_argument("survey residuals: reading index " + std::to_string(index) + " beyond the " +
                                        std::to_string(observations.readings.size()) + " access points observed");
}

std::vector<PredictionPoint> pointsOf(const ObservationSet& observations) {
    std::vector<PredictionPoint> points;
    points.reserve(observations.places.size());
    for (const ObservationPlace& place : observations.places) points.push_back({place.floor, place.position});
    return points;
}

// Per place: the mean of one access point's readings there (static references scanned several
// times have several), NaN where it was not heard.
class MeanReadings {
public:
    explicit MeanReadings(std::size_t places) : m_sum(places, 0.0), m_count(places, 0) {}
    void load(const std::vector<ApReading>& readings) {
        for (std::uint32_t place : m_touched) {
            m_sum[place] = 0.0;
            m_count[place] = 0;
        }
        m_touched.clear();
        for (const ApReading& r : readings) {
            if (m_count[r.place]++ == 0) m_touched.push_back(r.place);
            m_sum[r.place] += r.rssi;
        }
    }
    bool heard(std::uint32_t place) const { return m_count[place] > 0; }
    double mean(std::uint32_t place) const { return m_sum[place] / m_count[place]; }

private:
    std::vector<double> m_sum;
    std::vector<int> m_count;
    std::vector<std::uint32_t> m_touched;
};

}  // namespace

SurveyResiduals collectSurveyResiduals(const WifiEnvironment& environment, const std::vector<AccessPointModel>& models,
                                       const std::vector<std::size_t>& readingsOf, const ObservationSet& observations,
                                       const ResidualKrigingOptions& options, const WorkProgress& progress) {
    checkSizes(models, readingsOf, observations);
    SurveyResiduals out;
    out.modelCount = models.size();
    out.detectionLevel = options.detectionLevel;
    std::map<std::string, std::uint32_t> sourceIndex;
    for (const ObservationPlace& place : observations.places) sourceIndex.emplace(place.sourceId, 0);
    for (auto& [id, index] : sourceIndex) {
        index = static_cast<std::uint32_t>(out.sources.size());
        out.sources.push_back(id);
    }

    // Places per floor, grouped by source (the cross-validation holds out contiguous runs).
    std::vector<std::vector<std::uint32_t>> placesOfFloor(environment.floorCount());
    for (std::uint32_t p = 0; p < observations.places.size(); ++p) placesOfFloor.at(observations.places[p].floor).push_back(p);
    for (auto& places : placesOfFloor) {
        std::stable_sort(places.begin(), places.end(), [&](std::uint32_t a, std::uint32_t b) {
            return sourceIndex[observations.places[a].sourceId] < sourceIndex[observations.places[b].sourceId];
        });
    }
    for (std::size_t f = 0; f < placesOfFloor.size(); ++f) {
        if (placesOfFloor[f].empty()) continue;
        FloorSurveyResiduals floor;
        floor.floor = f;
        for (std::uint32_t p : placesOfFloor[f]) {
            floor.positions.push_back(xy(observations.places[p].position));
            floor.source.push_back(sourceIndex[observations.places[p].sourceId]);
        }
        out.floors.push_back(std::move(floor));
    }
    if (out.floors.empty() || models.empty()) return out;

    const std::size_t modelCount = models.size();
    const std::vector<double> predicted = predictAtPoints(environment, models, pointsOf(observations), progress.part(0.0, 0.9));
    const double level = options.detectionLevel;
    MeanReadings heard(observations.places.size());
    std::vector<double> column;
    std::vector<SurveyResidualKind> kinds;
    for (std::size_t m = 0; m < modelCount; ++m) {
        if (m % 64 == 0) progress.checkpoint(0.9 + 0.1 * static_cast<double>(m) / static_cast<double>(modelCount));
        heard.load(observations.readings[readingsOf[m]]);
        for (FloorSurveyResiduals& floor : out.floors) {
            const std::vector<std::uint32_t>& places = placesOfFloor[floor.floor];
            column.assign(places.size(), 0.0);
            kinds.assign(places.size(), SurveyResidualKind::BelowLevel);
            bool predicts = false;
            bool informative = false;
            int detected = 0;
            int censored = 0;
            for (std::size_t j = 0; j < places.size(); ++j) {
                const double prediction = predicted[places[j] * modelCount + m];
                if (std::isnan(prediction)) continue;  // no parameter set here: nothing to correct
                predicts = true;
                if (heard.heard(places[j])) {
                    column[j] = heard.mean(places[j]) - prediction;
                    kinds[j] = SurveyResidualKind::Detected;
                    ++detected;
                } else if (options.censoredNonDetections && prediction > level) {
                    column[j] = level - prediction;
                    kinds[j] = SurveyResidualKind::Censored;
                    ++censored;
                }
                informative = informative || column[j] != 0.0;
            }
            if (!predicts || !informative) continue;
            floor.models.push_back(static_cast<std::uint32_t>(m));
            floor.residual.insert(floor.residual.end(), column.begin(), column.end());
            floor.kind.insert(floor.kind.end(), kinds.begin(), kinds.end());
            out.detected += detected;
            out.censored += censored;
        }
    }
    return out;
}

CorrectedScore scorePredictions(const WifiEnvironment& environment, const std::vector<AccessPointModel>& models,
                                const std::vector<std::size_t>& readingsOf, const ObservationSet& observations,
                                const ResidualKriging* correction, double detectionLevel) {
    checkSizes(models, readingsOf, observations);
    CorrectedScore score;
    if (models.empty() || observations.places.empty()) return score;
    const std::vector<PredictionPoint> points = pointsOf(observations);
    std::vector<double> predicted = predictAtPoints(environment, models, points);
    if (correction != nullptr) applyResidualKriging(*correction, points, predicted);
    const std::size_t modelCount = models.size();
    std::vector<char> heard(observations.places.size(), 0);
    ResidualStats nonDetections;
    for (std::size_t m = 0; m < modelCount; ++m) {
        const std::vector<ApReading>& readings = observations.readings[readingsOf[m]];
        for (const ApReading& r : readings) {
            heard[r.place] = 1;
            const double prediction = predicted[r.place * modelCount + m];
            if (std::isnan(prediction)) continue;
            const double e = r.rssi - prediction;
            score.detected.sumSquared += e * e;
            ++score.detected.count;
        }
        for (std::size_t p = 0; p < observations.places.size(); ++p) {
            const double prediction = predicted[p * modelCount + m];
            if (heard[p] != 0 || std::isnan(prediction)) continue;
            // One-sided: not hearing an access point predicted at or below the level is right.
            const double e = std::max(0.0, prediction - detectionLevel);
            nonDetections.sumSquared += e * e;
            ++nonDetections.count;
        }
        for (const ApReading& r : readings) heard[r.place] = 0;
    }
    score.withNonDetections.sumSquared = score.detected.sumSquared + nonDetections.sumSquared;
    score.withNonDetections.count = score.detected.count + nonDetections.count;
    return score;
}

}  // namespace libfloor
