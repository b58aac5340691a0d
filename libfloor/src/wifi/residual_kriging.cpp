// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/residual_kriging.hpp>

#include "parallel_for.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace libfloor {
namespace {

constexpr double kSqrt3 = 1.7320508075688772;

// Matérn 3/2 correlation.
double correlation(double distance, double lengthScale) {
    const double a = kSqrt3 * distance / lengthScale;
    return (1.0 + a) * std::exp(-a);
}

std::vector<double> logSpaced(double from, double to, int steps) {
    std::vector<double> values;
    if (steps <= 1 || !(to > from)) return {from};
    for (int i = 0; i < steps; ++i)
        values.push_back(from * std::pow(to / from, static_cast<double>(i) / static_cast<double>(steps - 1)));
    return values;
}

// (K + ratio·I) over correlations, for the places' pairwise distances.
Eigen::MatrixXd covariance(const Eigen::MatrixXd& distances, double lengthScale, double ratio) {
    Eigen::MatrixXd k = distances.unaryExpr([lengthScale](double d) { return correlation(d, lengthScale); });
    k.diagonal().array() += ratio;
    return k;
}

Eigen::MatrixXd distancesOf(const std::vector<Vec2>& positions) {
    const auto n = static_cast<Eigen::Index>(positions.size());
    Eigen::MatrixXd d(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) d(i, j) = distance(positions[static_cast<std::size_t>(i)], positions[static_cast<std::size_t>(j)]);
    return d;
}

// One floor prepared for the cross-validation: only the columns with detected readings (the
// others cannot be scored), the held-out groups as contiguous runs of places.
struct CvFloor {
    Eigen::MatrixXd distances;
    Eigen::MatrixXd residuals;                   // places × scored columns: the detected ones, 0 elsewhere
    Eigen::MatrixXd censored;                    // the censored ones, 0 elsewhere
    Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> detected;
    std::vector<std::pair<Eigen::Index, Eigen::Index>> groups;  // first place, count
};

// Every `stride`-th place of a floor, in survey order.
FloorSurveyResiduals everyNthPlace(const FloorSurveyResiduals& f, std::size_t stride) {
    if (stride <= 1) return f;
    FloorSurveyResiduals out;
    out.floor = f.floor;
    out.models = f.models;
    std::vector<std::size_t> kept;
    for (std::size_t j = 0; j < f.placeCount(); j += stride) kept.push_back(j);
    for (const std::size_t j : kept) {
        out.positions.push_back(f.positions[j]);
        out.source.push_back(f.source[j]);
    }
    out.residual.reserve(kept.size() * f.models.size());
    out.kind.reserve(kept.size() * f.models.size());
    for (std::size_t c = 0; c < f.models.size(); ++c) {
        for (const std::size_t j : kept) {
            out.residual.push_back(f.residual[c * f.placeCount() + j]);
            out.kind.push_back(f.kind[c * f.placeCount() + j]);
        }
    }
    return out;
}

std::vector<CvFloor> prepareCrossValidation(const SurveyResiduals& residuals, std::size_t maxPlaces) {
    std::vector<CvFloor> floors;
    for (const FloorSurveyResiduals& whole : residuals.floors) {
        const std::size_t stride = maxPlaces > 0 ? (whole.placeCount() + maxPlaces - 1) / maxPlaces : 1;
        const FloorSurveyResiduals f = everyNthPlace(whole, stride);
        const auto n = static_cast<Eigen::Index>(f.placeCount());
        std::vector<std::size_t> scored;
        for (std::size_t c = 0; c < f.models.size(); ++c) {
            for (std::size_t j = 0; j < f.placeCount(); ++j) {
                if (f.kind[c * f.placeCount() + j] == SurveyResidualKind::Detected) {
                    scored.push_back(c);
                    break;
                }
            }
        }
        if (scored.empty() || n == 0) continue;
        CvFloor cv;
        cv.distances = distancesOf(f.positions);
        cv.residuals.setZero(n, static_cast<Eigen::Index>(scored.size()));
        cv.censored.setZero(n, static_cast<Eigen::Index>(scored.size()));
        cv.detected.resize(n, static_cast<Eigen::Index>(scored.size()));
        for (std::size_t k = 0; k < scored.size(); ++k) {
            for (Eigen::Index j = 0; j < n; ++j) {
                const std::size_t at = scored[k] * f.placeCount() + static_cast<std::size_t>(j);
                const auto c = static_cast<Eigen::Index>(k);
                cv.detected(j, c) = f.kind[at] == SurveyResidualKind::Detected;
                (f.kind[at] == SurveyResidualKind::Censored ? cv.censored : cv.residuals)(j, c) = f.residual[at];
            }
        }
        for (Eigen::Index j = 0; j < n;) {
            Eigen::Index end = j + 1;
            while (end < n && f.source[static_cast<std::size_t>(end)] == f.source[static_cast<std::size_t>(j)]) ++end;
            cv.groups.push_back({j, end - j});
            j = end;
        }
        floors.push_back(std::move(cv));
    }
    return floors;
}

// The held-out errors are linear in the non-detections' weight ρ: e = d + ρ·c, with d from the
// detected residuals and c from the censored ones. So the sums of d², d·c and c² give the
// squared error for any ρ, and the best ρ in closed form.
struct CvScore {
    double dd = 0.0, dc = 0.0, cc = 0.0;     // held-out detected readings
    double sdd = 0.0, sdc = 0.0, scc = 0.0;  // the same over their predicted variance (σ_f² = 1)
    int count = 0;
    bool ok = true;
    double weight = 1.0;  // ρ
    double squaredError() const { return dd + 2.0 * weight * dc + weight * weight * cc; }
    double standardizedSquared() const { return sdd + 2.0 * weight * sdc + weight * weight * scc; }
};

// Leave-one-source-out errors in closed form: with Q = (K + λI)⁻¹ and α = Q r, the held-out
// group G's error is r_G − E[r_G | rest] = (Q_GG)⁻¹ α_G, its covariance (Q_GG)⁻¹.
CvScore crossValidate(const std::vector<CvFloor>& floors, double lengthScale, double ratio) {
    CvScore score;
    for (const CvFloor& f : floors) {
        const Eigen::Index n = f.distances.rows();
        const Eigen::LLT<Eigen::MatrixXd> llt(covariance(f.distances, lengthScale, ratio));
        if (llt.info() != Eigen::Success) return {.ok = false};
        const Eigen::MatrixXd q = llt.solve(Eigen::MatrixXd::Identity(n, n));
        const Eigen::MatrixXd alpha = q * f.residuals;
        const Eigen::MatrixXd alphaCensored = q * f.censored;
        for (const auto& [first, count] : f.groups) {
            const Eigen::LLT<Eigen::MatrixXd> group(q.block(first, first, count, count));
            if (group.info() != Eigen::Success) return {.ok = false};
            const Eigen::MatrixXd d = group.solve(alpha.middleRows(first, count));
            const Eigen::MatrixXd e = group.solve(alphaCensored.middleRows(first, count));
            const Eigen::VectorXd variance = group.solve(Eigen::MatrixXd::Identity(count, count)).diagonal();
            for (Eigen::Index c = 0; c < d.cols(); ++c) {
                for (Eigen::Index i = 0; i < count; ++i) {
                    if (!f.detected(first + i, c)) continue;
                    const double v = variance(i);
                    score.dd += d(i, c) * d(i, c);
                    score.dc += d(i, c) * e(i, c);
                    score.cc += e(i, c) * e(i, c);
                    score.sdd += d(i, c) * d(i, c) / v;
                    score.sdc += d(i, c) * e(i, c) / v;
                    score.scc += e(i, c) * e(i, c) / v;
                    ++score.count;
                }
            }
        }
    }
    return score;
}

struct Candidate {
    double lengthScale = 0.0;
    double ratio = 0.0;
    CvScore score;
};

void evaluate(const std::vector<CvFloor>& floors, std::vector<Candidate>& candidates, bool weighNonDetections,
              const WorkProgress& progress) {
    detail::parallelFor(0, candidates.size(), 1, [&](std::size_t from, std::size_t to) {
        for (std::size_t i = from; i < to; ++i) {
            progress.throwIfStopped();
            CvScore& score = candidates[i].score;
            score = crossValidate(floors, candidates[i].lengthScale, candidates[i].ratio);
            if (weighNonDetections) score.weight = score.cc > 0.0 ? std::clamp(-score.dc / score.cc, 0.0, 1.0) : 1.0;
        }
    });
}

// The first best in candidate order, so ties resolve the same way every time.
const Candidate* bestOf(const std::vector<Candidate>& candidates) {
    const Candidate* best = nullptr;
    for (const Candidate& c : candidates)
        if (c.score.ok && c.score.count > 0 && (best == nullptr || c.score.squaredError() < best->score.squaredError())) best = &c;
    return best;
}

void checkOptions(const ResidualKrigingOptions& o) {
    auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (!positive(o.minLengthScale) || !positive(o.maxLengthScale) || o.maxLengthScale < o.minLengthScale)
        throw std::invalid_argument("survey correction: the length-scale bounds must be positive and ordered");
    if (!positive(o.minNoiseRatio) || !positive(o.maxNoiseRatio) || o.maxNoiseRatio < o.minNoiseRatio)
        throw std::invalid_argument("survey correction: the noise-ratio bounds must be positive and ordered");
    if (o.lengthScaleSteps < 1 || o.noiseRatioSteps < 1 || o.lengthScaleSteps > 1000 || o.noiseRatioSteps > 1000)
        throw std::invalid_argument("survey correction: the grids need 1 to 1000 steps");
    if (o.maxCrossValidationPlaces == 1)
        throw std::invalid_argument("residual kriging: maxCrossValidationPlaces must be 0 (no limit) or at least 2");
    if (!(o.kernelCutoff >= 1.0 && o.kernelCutoff <= 100.0))
        throw std::invalid_argument("survey correction: the kernel cutoff must be 1 to 100 length scales");
    if (!std::isfinite(o.detectionLevel)) throw std::invalid_argument("survey correction: the detection level must be finite");
}

}  // namespace

double ResidualKriging::priorSigma() const { return std::sqrt(parameters.noiseVariance + parameters.signalVariance); }

std::optional<KrigingSelection> selectKrigingHyperparameters(const SurveyResiduals& residuals,
                                                             const ResidualKrigingOptions& options,
                                                             const WorkProgress& progress) {
    checkOptions(options);
    const std::vector<CvFloor> floors = prepareCrossValidation(residuals, options.maxCrossValidationPlaces);
    bool learnable = false;
    for (const CvFloor& f : floors) learnable = learnable || f.groups.size() > 1;
    if (!learnable) return std::nullopt;

    const std::vector<double> lengths = logSpaced(options.minLengthScale, options.maxLengthScale, options.lengthScaleSteps);
    const std::vector<double> ratios = logSpaced(options.minNoiseRatio, options.maxNoiseRatio, options.noiseRatioSteps);
    std::vector<Candidate> grid;
    for (double l : lengths)
        for (double r : ratios) grid.push_back({l, r, {}});
    const bool weigh = options.censoredNonDetections && options.weighNonDetections;
    evaluate(floors, grid, weigh, progress.part(0.0, 0.8));
    const Candidate* coarse = bestOf(grid);
    if (coarse == nullptr) return std::nullopt;
    progress.checkpoint(0.8);

    // Half a grid step around the best, within the bounds.
    const double lengthStep = lengths.size() > 1 ? std::sqrt(lengths[1] / lengths[0]) : 1.0;
    const double ratioStep = ratios.size() > 1 ? std::sqrt(ratios[1] / ratios[0]) : 1.0;
    std::vector<Candidate> refined{*coarse};
    for (int dl = -1; dl <= 1; ++dl) {
        for (int dr = -1; dr <= 1; ++dr) {
            if ((dl == 0 && dr == 0) || (dl != 0 && lengthStep == 1.0) || (dr != 0 && ratioStep == 1.0)) continue;
            const double l = coarse->lengthScale * std::pow(lengthStep, dl);
            const double r = coarse->ratio * std::pow(ratioStep, dr);
            if (l < options.minLengthScale * (1 - 1e-9) || l > options.maxLengthScale * (1 + 1e-9)) continue;
            if (r < options.minNoiseRatio * (1 - 1e-9) || r > options.maxNoiseRatio * (1 + 1e-9)) continue;
            refined.push_back({l, r, {}});
        }
    }
    std::vector<Candidate> fresh(refined.begin() + 1, refined.end());
    evaluate(floors, fresh, weigh, progress.part(0.8, 1.0));
    std::copy(fresh.begin(), fresh.end(), refined.begin() + 1);
    const Candidate& best = *bestOf(refined);

    double uncorrected = 0.0;
    for (const CvFloor& f : floors)
        for (Eigen::Index c = 0; c < f.residuals.cols(); ++c)
            for (Eigen::Index j = 0; j < f.residuals.rows(); ++j)
                if (f.detected(j, c)) uncorrected += f.residuals(j, c) * f.residuals(j, c);

    if (!(best.score.standardizedSquared() > 0.0)) return std::nullopt;  // every residual 0: nothing to correct
    KrigingSelection selection;
    const double count = static_cast<double>(best.score.count);
    // σ_f² so that the held-out errors over their predicted standard deviations have unit mean square.
    selection.parameters.lengthScale = best.lengthScale;
    selection.parameters.signalVariance = best.score.standardizedSquared() / count;
    selection.parameters.noiseVariance = selection.parameters.signalVariance * best.ratio;
    selection.parameters.nonDetectionWeight = options.censoredNonDetections ? best.score.weight : 0.0;
    selection.crossValidatedRmse = std::sqrt(best.score.squaredError() / count);
    selection.uncorrectedRmse = std::sqrt(uncorrected / count);
    selection.scoredReadings = best.score.count;
    selection.candidates = static_cast<int>(grid.size() + refined.size() - 1);
    progress.checkpoint(1.0);
    return selection;
}

ResidualKriging fitResidualKriging(const SurveyResiduals& residuals, const KrigingHyperparameters& parameters,
                                   const ResidualKrigingOptions& options) {
    checkOptions(options);
    if (!(parameters.lengthScale > 0.0 && parameters.signalVariance > 0.0 && parameters.noiseVariance > 0.0) ||
        !std::isfinite(parameters.lengthScale + parameters.signalVariance + parameters.noiseVariance))
        throw std::invalid_argument("survey correction: the length scale and the variances must be positive");
    if (!(parameters.nonDetectionWeight >= 0.0 && parameters.nonDetectionWeight <= 1.0))
        throw std::invalid_argument("survey correction: the non-detections' weight must be 0 to 1");
    ResidualKriging kriging;
    kriging.parameters = parameters;
    kriging.cutoffDistance = options.kernelCutoff * parameters.lengthScale;
    kriging.modelCount = residuals.modelCount;
    const double ratio = parameters.noiseVariance / parameters.signalVariance;
    for (const FloorSurveyResiduals& f : residuals.floors) {
        const std::size_t n = f.placeCount();
        const std::size_t columns = f.models.size();
        if (n == 0 || columns == 0) continue;
        FloorKriging out;
        out.floor = f.floor;
        out.models = f.models;

        // Cells of the cutoff's size: a point's places within the cutoff lie in its 3 × 3 cells.
        Vec2 lo = f.positions.front();
        Vec2 hi = lo;
        for (const Vec2& p : f.positions) {
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
        }
        out.origin = lo;
        out.cellSize = kriging.cutoffDistance;
        out.columns = static_cast<std::size_t>((hi.x - lo.x) / out.cellSize) + 1;
        out.rows = static_cast<std::size_t>((hi.y - lo.y) / out.cellSize) + 1;
        auto cellOf = [&](Vec2 p) {
            const auto i = std::min(out.columns - 1, static_cast<std::size_t>((p.x - lo.x) / out.cellSize));
            const auto k = std::min(out.rows - 1, static_cast<std::size_t>((p.y - lo.y) / out.cellSize));
            return k * out.columns + i;
        };
        std::vector<std::size_t> order(n);
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return cellOf(f.positions[a]) < cellOf(f.positions[b]); });
        out.cellStart.assign(out.columns * out.rows + 1, 0);
        for (std::size_t j : order) ++out.cellStart[cellOf(f.positions[j]) + 1];
        std::partial_sum(out.cellStart.begin(), out.cellStart.end(), out.cellStart.begin());
        for (std::size_t j : order) out.positions.push_back(f.positions[j]);

        const Eigen::LLT<Eigen::MatrixXd> llt(covariance(distancesOf(out.positions), parameters.lengthScale, ratio));
        if (llt.info() != Eigen::Success)
            throw std::runtime_error("survey correction: the kernel matrix of floor " + std::to_string(f.floor) +
                                     " is not positive definite");
        const auto en = static_cast<Eigen::Index>(n);
        Eigen::MatrixXd r(en, static_cast<Eigen::Index>(columns));
        for (std::size_t c = 0; c < columns; ++c) {
            for (std::size_t j = 0; j < n; ++j) {
                const std::size_t at = c * n + order[j];
                const double weight = f.kind[at] == SurveyResidualKind::Censored ? parameters.nonDetectionWeight : 1.0;
                r(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(c)) = weight * f.residual[at];
            }
        }
        const Eigen::MatrixXd q = llt.solve(Eigen::MatrixXd::Identity(en, en));
        const Eigen::MatrixXd alpha = q * r;
        out.weights.resize(n * columns);
        Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.weights.data(), en,
                                                                                           static_cast<Eigen::Index>(columns)) = alpha;
        out.inverse.assign(q.data(), q.data() + n * n);  // symmetric: column-major is row-major
        kriging.floors.push_back(std::move(out));
    }
    return kriging;
}

std::vector<double> applyResidualKriging(const ResidualKriging& kriging, const std::vector<PredictionPoint>& points,
                                         std::vector<double>& predictions, const WorkProgress& progress) {
    const std::size_t modelCount = kriging.modelCount;
    if (predictions.size() != points.size() * modelCount)
        throw std::invalid_argument("survey correction: " + std::to_string(predictions.size()) + " predictions for " +
                                    std::to_string(points.size()) + " points x " + std::to_string(modelCount) + " models");
    std::vector<double> sigma(points.size(), kriging.priorSigma());
    if (kriging.floors.empty()) return sigma;
    std::size_t floorSlots = 0;
    for (const FloorKriging& f : kriging.floors) floorSlots = std::max(floorSlots, f.floor + 1);
    std::vector<const FloorKriging*> floorOf(floorSlots, nullptr);
    for (const FloorKriging& f : kriging.floors) floorOf[f.floor] = &f;

    const KrigingHyperparameters& hp = kriging.parameters;
    const double cutoff = kriging.cutoffDistance;
    detail::parallelFor(0, points.size(), 64, [&](std::size_t rangeBegin, std::size_t rangeEnd) {
        progress.throwIfStopped();
        std::vector<std::uint32_t> near;
        std::vector<double> weight;
        Eigen::VectorXd sum;
        for (std::size_t p = rangeBegin; p != rangeEnd; ++p) {
            const std::size_t floorIndex = points[p].floor;
            const FloorKriging* f = floorIndex < floorOf.size() ? floorOf[floorIndex] : nullptr;
            if (f == nullptr) continue;
            const Vec2 at = xy(points[p].position);
            const double cx = (at.x - f->origin.x) / f->cellSize;
            const double cy = (at.y - f->origin.y) / f->cellSize;
            if (!std::isfinite(cx) || !std::isfinite(cy) || cx < -1.0 || cy < -1.0 || cx >= static_cast<double>(f->columns) + 1.0 ||
                cy >= static_cast<double>(f->rows) + 1.0)
                continue;
            const long ci = static_cast<long>(std::floor(cx));
            const long ck = static_cast<long>(std::floor(cy));
            near.clear();
            weight.clear();
            for (long k = std::max(0L, ck - 1); k <= std::min(static_cast<long>(f->rows) - 1, ck + 1); ++k) {
                for (long i = std::max(0L, ci - 1); i <= std::min(static_cast<long>(f->columns) - 1, ci + 1); ++i) {
                    const std::size_t cell = static_cast<std::size_t>(k) * f->columns + static_cast<std::size_t>(i);
                    for (std::uint32_t j = f->cellStart[cell]; j < f->cellStart[cell + 1]; ++j) {
                        const double d = distance(at, f->positions[j]);
                        if (d >= cutoff) continue;
                        near.push_back(j);
                        weight.push_back(correlation(d, hp.lengthScale));
                    }
                }
            }
            if (near.empty()) continue;
            const auto columns = static_cast<Eigen::Index>(f->models.size());
            sum.setZero(columns);
            for (std::size_t a = 0; a < near.size(); ++a)
                sum += weight[a] * Eigen::Map<const Eigen::VectorXd>(f->weights.data() + std::size_t{near[a]} * f->models.size(), columns);
            double* row = predictions.data() + p * modelCount;
            for (Eigen::Index c = 0; c < columns; ++c) {
                double& value = row[f->models[static_cast<std::size_t>(c)]];
                if (!std::isnan(value)) value += sum(c);
            }
            const std::size_t n = f->positions.size();
            double explained = 0.0;
            for (std::size_t a = 0; a < near.size(); ++a) {
                const double* column = f->inverse.data() + std::size_t{near[a]} * n;
                double inner = 0.0;
                for (std::size_t b = 0; b < near.size(); ++b) inner += column[near[b]] * weight[b];
                explained += weight[a] * inner;
            }
            sigma[p] = std::sqrt(hp.noiseVariance + hp.signalVariance * std::max(0.0, 1.0 - explained));
        }
    });
    return sigma;
}

std::optional<SurveyCorrection> fitSurveyCorrection(const WifiEnvironment& environment,
                                                    const std::vector<AccessPointModel>& models,
                                                    const std::vector<std::size_t>& readingsOf,
                                                    const ObservationSet& observations,
                                                    const ResidualKrigingOptions& options, const WorkProgress& progress) {
    checkOptions(options);
    const SurveyResiduals residuals =
        collectSurveyResiduals(environment, models, readingsOf, observations, options, progress.part(0.0, 0.3));
    const std::optional<KrigingSelection> selection = selectKrigingHyperparameters(residuals, options, progress.part(0.3, 0.95));
    if (!selection) return std::nullopt;
    SurveyCorrection correction;
    correction.selection = *selection;
    correction.kriging = fitResidualKriging(residuals, selection->parameters, options);
    for (const FloorSurveyResiduals& f : residuals.floors) correction.places += static_cast<int>(f.placeCount());
    correction.detected = residuals.detected;
    correction.censored = residuals.censored;
    progress.checkpoint(1.0);
    return correction;
}

}  // namespace libfloor
