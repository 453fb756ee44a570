#include "camctl/color/ColorTracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "camctl/Error.h"

namespace camctl {

void ColorTrackerSettings::validate() const {
  ransac.validate();
  if (trustedFrames < 1) {
    throw Error("color tracker: κ_t (trusted frames) must be at least 1, not " +
                std::to_string(trustedFrames));
  }
  if (!(adaptiveFactor >= 0.0 && std::isfinite(adaptiveFactor))) {
    throw Error("color tracker: the adaptive threshold factor must be >= 0 (0: off), not " +
                std::to_string(adaptiveFactor));
  }
  if ((adaptiveFactor > 0.0 || hysteresis > 0.0) &&
      !(minThreshold > 0.0 && minThreshold <= ransac.threshold)) {
    throw Error("color tracker: the adaptive threshold's floor must lie in (0, " +
                std::to_string(ransac.threshold) + "] (the RANSAC threshold), not " +
                std::to_string(minThreshold));
  }
  if (!(anchorSmoothing >= 0.0 && anchorSmoothing <= 1.0)) {
    throw Error("color tracker: the anchor smoothing must lie in [0, 1] (0: off), not " +
                std::to_string(anchorSmoothing));
  }
  if (!(hysteresis >= 0.0 && hysteresis <= 1.0)) {
    throw Error("color tracker: the outlier hysteresis must lie in [0, 1] (0: off), not " +
                std::to_string(hysteresis));
  }
  if (outlierHoldFrames < 1) {
    throw Error("color tracker: the outlier hold must last at least 1 frame, not " +
                std::to_string(outlierHoldFrames));
  }
  if (!(carriedBound >= 0.0 && std::isfinite(carriedBound))) {
    throw Error("color tracker: the carried-color bound must be >= 0 (0: off), not " +
                std::to_string(carriedBound));
  }
  if (comebackFrames < 1) {
    throw Error("color tracker: κ_c (comeback frames) must be at least 1, not " +
                std::to_string(comebackFrames));
  }
}

ColorTracker::ColorTracker(std::span<const Eigen::Vector3d> digitalLab,
                           const ColorTrackerSettings& settings)
    : _settings(settings),
      _ransac(settings.ransac),
      _digitalRansac(settings.ransac),
      _digital(digitalLab.begin(), digitalLab.end()) {
  _settings.validate();
  if (_digital.size() < RansacAffine::kMinimalSet) {
    throw Error("color tracker: needs at least " + std::to_string(RansacAffine::kMinimalSet) +
                " sample colors, got " + std::to_string(_digital.size()));
  }
  for (std::size_t i = 0; i < _digital.size(); ++i) {
    if (!_digital[i].allFinite()) {
      throw Error("color tracker: digital color of sample " + std::to_string(i) + " is not finite");
    }
  }
  // The affine model of step 2 must be determined by the reference colors.
  if (!AffineColorMap::tryFit(_digital, _digital)) {
    throw Error("color tracker: the " + std::to_string(_digital.size()) +
                " digital sample colors are coplanar in Lab (or all equal), so no affine "
                "color model can be fitted to them; the card needs varied colors");
  }
  _samples.resize(_digital.size());
  for (std::size_t i = 0; i < _digital.size(); ++i) _samples[i].reference = _digital[i];
}

const ColorTrackerFrame& ColorTracker::update(std::span<const Eigen::Vector3d> frameLab) {
  const std::size_t n = _digital.size();
  if (frameLab.size() != n) {
    std::ostringstream message;
    message << "color tracker: frame has " << frameLab.size() << " sample colors, the card has "
            << n;
    throw Error(message.str());
  }
  ColorTrackerFrame stats;
  stats.frame = _frames;

  // Step 2: RANSAC between the current reference colors and the frame colors.
  std::vector<Eigen::Vector3d> references(n);
  for (std::size_t i = 0; i < n; ++i) references[i] = _samples[i].reference;
  const RansacAffineResult ransac = _ransac.fit(references, frameLab);
  stats.modelFound = ransac.found;
  stats.model = ransac.model;
  stats.ransacIterations = ransac.iterations;
  stats.meanInlierResidual = ransac.meanInlierResidual;

  // Colors of the previous frame, for the trusted-inlier change of step 3.
  std::vector<Eigen::Vector3d> previousColors(n);
  std::vector<bool> previouslyObserved(n);
  for (std::size_t i = 0; i < n; ++i) {
    previousColors[i] = _samples[i].frameColor;
    previouslyObserved[i] = _samples[i].observed;
  }

  // Step 2 with the extensions, then its temporal part: trusted after κ_t consecutive
  // inlier frames.
  const double fixed = _settings.ransac.threshold;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Extensions: the residual a sample is judged by is its distance to its anchor carried
  // by (A, t) where it has one, else to its reference; the adaptive threshold comes from
  // the samples trusted in the last frame (their reference or anchor is their own color).
  const auto judged = [&](std::size_t i) {
    const ColorSampleState& s = _samples[i];
    if (!ransac.found || !frameLab[i].allFinite()) return nan;
    if (_settings.anchorSmoothing > 0.0 && s.hasAnchor)
      return (ransac.model.applyInSpace(s.anchor) - frameLab[i]).norm();
    return ransac.residuals[i];
  };
  std::vector<double> judgedResiduals(n);
  for (std::size_t i = 0; i < n; ++i) judgedResiduals[i] = judged(i);
  double adaptive = fixed;
  if (_settings.adaptiveFactor > 0.0 && ransac.found) {
    std::vector<double> residuals;
    for (std::size_t i = 0; i < n; ++i) {
      if (_samples[i].trusted && std::isfinite(judgedResiduals[i]))
        residuals.push_back(judgedResiduals[i]);
    }
    if (residuals.size() >= 2 * RansacAffine::kMinimalSet) {
      const auto middle = residuals.begin() + static_cast<long>(residuals.size() / 2);
      std::nth_element(residuals.begin(), middle, residuals.end());
      adaptive =
          std::clamp(_settings.adaptiveFactor * 1.4826 * *middle, _settings.minThreshold, fixed);
    }
  }
  stats.threshold = adaptive;
  // The weak deviation of the hysteresis and the spatial coherence: h times the sample's
  // threshold, but never below the adaptive threshold's floor, under which a residual is
  // the frame's noise (h × an adaptive threshold of 3–5 ΔE would be 1.5–2.5 ΔE).
  const auto weakBar = [&](const ColorSampleState& s) {
    return std::max(_settings.hysteresis * s.threshold, _settings.minThreshold);
  };
  for (std::size_t i = 0; i < n; ++i) {
    ColorSampleState& s = _samples[i];
    const bool wasOutlier = s.observed && !s.inlier;
    const bool wasTrusted = s.trusted;  // step 5 of the last frame: r_i = its color then
    s.observed = frameLab[i].allFinite();
    s.frameColor = s.observed ? frameLab[i] : Eigen::Vector3d::Zero();
    s.threshold = wasTrusted ? adaptive : fixed;
    s.residual = ransac.found ? ransac.residuals[i] : nan;
    s.ransacInlier = ransac.found && ransac.inliers[i];
    const bool anchored = _settings.anchorSmoothing > 0.0 && s.hasAnchor;
    s.driftResidual = anchored ? judgedResiduals[i] : nan;
    const double r = judgedResiduals[i];
    s.inlier = s.ransacInlier && r <= s.threshold;
    s.driftOutlier = anchored && s.ransacInlier && !s.inlier;
    // A clear outlier: rejected by RANSAC or beyond its threshold (no hysteresis involved).
    const bool clear = s.observed && ransac.found && (!s.ransacInlier || r > s.threshold);
    s.framesSinceClear = clear ? 0 : std::min(s.framesSinceClear + 1, 1 << 20);
    // The hold bridges an occluder's or highlight's gradual exit, a few frames; later the
    // weak residual is against a reference the corruption's onset left behind (step 5
    // followed it while the sample was trusted), not evidence that it is still corrupted.
    const bool held = _settings.hysteresis > 0.0 && wasOutlier && s.inlier && r > weakBar(s) &&
                      s.framesSinceClear <= _settings.outlierHoldFrames;
    if (s.driftOutlier || held) s.inlier = false;
  }
  // Spatial coherence (extension): occluders and highlights are contiguous on the card, so
  // a weak deviation (above h times the threshold) next to a clear outlier is one too.
  if (!_neighbours.empty() && _settings.hysteresis > 0.0) {
    std::vector<bool> clear(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      const ColorSampleState& s = _samples[i];
      clear[i] =
          s.observed && ransac.found && (!s.ransacInlier || judgedResiduals[i] > s.threshold);
    }
    for (std::size_t i = 0; i < n; ++i) {
      ColorSampleState& s = _samples[i];
      if (!s.inlier || !(judgedResiduals[i] > weakBar(s))) continue;
      for (std::size_t j : _neighbours[i]) {
        if (clear[j]) {
          s.inlier = false;
          break;
        }
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    ColorSampleState& s = _samples[i];
    if (s.ransacInlier && !s.inlier) ++stats.extensionOutliers;
    s.inlierStreak = s.inlier ? s.inlierStreak + 1 : 0;
    s.trusted = s.inlierStreak >= _settings.trustedFrames;
    if (s.observed) ++stats.observed;
    if (s.ransacInlier) ++stats.ransacInliers;
    if (s.inlier) ++stats.inliers;
    if (s.trusted) ++stats.trusted;
  }
  stats.outliers = stats.observed - stats.inliers;

  // Step 3: the global affine change of the trusted inliers since the last frame, which
  // carries the last valid colors of all other samples along.
  std::vector<Eigen::Vector3d> before, after;
  for (std::size_t i = 0; i < n; ++i) {
    if (_samples[i].trusted && previouslyObserved[i]) {
      before.push_back(previousColors[i]);
      after.push_back(_samples[i].frameColor);
    }
  }
  // carriedBound: the frame's own digital → frame color model (RANSAC, as step 2 starts
  // from digital references), the bound's centre.
  std::optional<AffineColorMap> predict;
  if (_settings.carriedBound > 0.0 && extended()) {
    const RansacAffineResult direct = _digitalRansac.fit(_digital, frameLab);
    if (direct.found) predict = direct.model;
  }
  AffineColorMap change;  // identity
  if (const auto fitted = AffineColorMap::tryFit(before, after)) {
    change = *fitted;
    stats.trustedChangeFound = true;
  } else if (ransac.found) {
    // Too few (or coplanar) trusted inliers: the references were last frame's colors, so
    // the RANSAC model is the best estimate of the change since then.
    change = ransac.model;
  }
  stats.trustedChange = change;

  _correspondences.clear();
  _referenceSamples.clear();
  for (std::size_t i = 0; i < n; ++i) {
    ColorSampleState& s = _samples[i];
    if (s.trusted) {
      s.lastValid = s.frameColor;
      s.hasLastValid = true;
      s.comeback = false;
    } else {
      if (s.hasLastValid) s.lastValid = bounded(predict, i, change.applyInSpace(s.lastValid));
      // κ_c: only samples whose last valid color came from a long inlier run come back.
      s.comeback = s.hasLastValid && s.validRun >= _settings.comebackFrames;
    }
    if (s.trusted) s.validRun = s.inlierStreak;  // the run behind lastValid
    // Step 4: references.
    if (s.trusted) {
      _correspondences.push_back({_digital[i], s.frameColor});
      _referenceSamples.push_back(i);
    } else if (s.comeback) {
      _correspondences.push_back({_digital[i], s.lastValid});
      _referenceSamples.push_back(i);
      ++stats.comebacks;
    }
  }
  // Warm-up (start, or after the tracker lost every trusted and comeback sample): this
  // frame's RANSAC inliers are the best references there are.
  if (_correspondences.empty() && _settings.warmUpWithInliers && ransac.found) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!_samples[i].inlier) continue;
      _correspondences.push_back({_digital[i], _samples[i].frameColor});
      _referenceSamples.push_back(i);
    }
    stats.warmUp = !_correspondences.empty();
  }
  stats.references = _correspondences.size();

  // Step 5: trusted inliers' colors are the next references; the rest follow (A, t).
  for (std::size_t i = 0; i < n; ++i) {
    ColorSampleState& s = _samples[i];
    if (s.trusted) {
      s.reference = s.frameColor;
    } else if (ransac.found) {
      s.reference = bounded(predict, i, ransac.model.applyInSpace(s.reference));
    }
    // The anchor (extension): set when the sample is first trusted, then carried by
    // (A, t) and pulled toward the trusted frame color by α.
    if (_settings.anchorSmoothing > 0.0) {
      if (s.trusted && s.inlierStreak == _settings.trustedFrames) {  // trusted from now on
        s.anchor = s.frameColor;
        s.hasAnchor = true;
      } else if (s.hasAnchor && ransac.found) {
        const Eigen::Vector3d carried = ransac.model.applyInSpace(s.anchor);
        s.anchor =
            s.trusted
                ? Eigen::Vector3d(carried + _settings.anchorSmoothing * (s.frameColor - carried))
                : bounded(predict, i, carried);
      }
    }
  }
  ++_frames;
  _last = stats;
  return _last;
}

bool ColorTracker::extended() const {
  return _settings.adaptiveFactor > 0.0 || _settings.anchorSmoothing > 0.0 ||
         _settings.hysteresis > 0.0;
}

Eigen::Vector3d ColorTracker::bounded(const std::optional<AffineColorMap>& predict, std::size_t i,
                                      const Eigen::Vector3d& carried) const {
  const ColorSampleState& s = _samples[i];
  if (!predict || !s.observed) return carried;
  const Eigen::Vector3d predicted = predict->applyInSpace(_digital[i]);
  const double bound = _settings.carriedBound * _settings.ransac.threshold;
  // Reset only on evidence: the sample reads as the prediction now (it is back, clean). A
  // prediction alone may be an extrapolation of the trusted gamut (astronaut seed 102).
  const bool drifted = (carried - predicted).norm() > bound;
  const bool agrees = (s.frameColor - predicted).norm() <= _settings.ransac.threshold;
  return drifted && agrees ? predicted : carried;
}

void ColorTracker::setSamplePositions(std::span<const Eigen::Vector2d> positions) {
  const std::size_t n = _digital.size();
  if (positions.size() != n) {
    throw Error("color tracker: " + std::to_string(positions.size()) + " sample positions for " +
                std::to_string(n) + " samples");
  }
  // Neighbours: within 1.5 times the median nearest-neighbour distance.
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    if (!positions[i].allFinite())
      throw Error("color tracker: position of sample " + std::to_string(i) + " is not finite");
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) nearest[i] = std::min(nearest[i], (positions[i] - positions[j]).norm());
  }
  std::vector<double> sorted = nearest;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(n / 2), sorted.end());
  const double radius = 1.5 * sorted[n / 2];
  _neighbours.assign(n, {});
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i && (positions[i] - positions[j]).norm() <= radius) _neighbours[i].push_back(j);
    }
  }
}

const ColorTrackerFrame& ColorTracker::skipFrame() {
  ColorTrackerFrame stats;
  stats.frame = _frames;
  for (ColorSampleState& s : _samples) {
    s.observed = false;
    s.ransacInlier = false;
    s.inlier = false;
    s.driftOutlier = false;
    s.trusted = false;
    s.inlierStreak = 0;
    s.framesSinceClear = std::min(s.framesSinceClear + 1, 1 << 20);
    s.comeback = s.hasLastValid && s.validRun >= _settings.comebackFrames;
  }
  // The references stay as they were: the caller keeps its last field.
  stats.references = _correspondences.size();
  ++_frames;
  _last = stats;
  return _last;
}

}  // namespace camctl
