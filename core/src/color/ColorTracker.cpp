#include "camctl/color/ColorTracker.h"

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
  if (comebackFrames < 1) {
    throw Error("color tracker: κ_c (comeback frames) must be at least 1, not " +
                std::to_string(comebackFrames));
  }
}

ColorTracker::ColorTracker(std::span<const Eigen::Vector3d> digitalLab,
                           const ColorTrackerSettings& settings)
    : _settings(settings),
      _ransac(settings.ransac),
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

  // Step 2, temporal part: trusted after κ_t consecutive inlier frames.
  for (std::size_t i = 0; i < n; ++i) {
    ColorSampleState& s = _samples[i];
    s.observed = frameLab[i].allFinite();
    s.frameColor = s.observed ? frameLab[i] : Eigen::Vector3d::Zero();
    s.ransacInlier = ransac.found && ransac.inliers[i];
    s.inlierStreak = s.ransacInlier ? s.inlierStreak + 1 : 0;
    s.trusted = s.inlierStreak >= _settings.trustedFrames;
    if (s.observed) ++stats.observed;
    if (s.ransacInlier) ++stats.inliers;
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
      if (s.hasLastValid) s.lastValid = change.applyInSpace(s.lastValid);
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
      if (!_samples[i].ransacInlier) continue;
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
      s.reference = ransac.model.applyInSpace(s.reference);
    }
  }
  ++_frames;
  _last = stats;
  return _last;
}

const ColorTrackerFrame& ColorTracker::skipFrame() {
  ColorTrackerFrame stats;
  stats.frame = _frames;
  for (ColorSampleState& s : _samples) {
    s.observed = false;
    s.ransacInlier = false;
    s.trusted = false;
    s.inlierStreak = 0;
    s.comeback = s.hasLastValid && s.validRun >= _settings.comebackFrames;
  }
  // The references stay as they were: the caller keeps its last field.
  stats.references = _correspondences.size();
  ++_frames;
  _last = stats;
  return _last;
}

}  // namespace camctl
