#include "skein/tools/skip/skip_options.h"

#include "skein/error.h"

#include <cmath>
#include <string>

namespace skein::tools::skip {

namespace {

void requirePositive(const char* name, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError(std::string("skip options: expected a finite ") + name + " > 0, got " +
                     std::to_string(value));
  }
}

void requireNonNegative(const char* name, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    throw InputError(std::string("skip options: expected a finite ") + name + " >= 0, got " +
                     std::to_string(value));
  }
}

void requireAngle(const char* name, double degrees) {
  if (!std::isfinite(degrees) || degrees <= 0.0 || degrees >= 180.0) {
    throw InputError(std::string("skip options: expected ") + name + " in (0, 180) degrees, got " +
                     std::to_string(degrees));
  }
}

void requireCount(const char* name, std::size_t value) {
  if (value == 0) {
    throw InputError(std::string("skip options: expected ") + name + " >= 1, got 0");
  }
}

}  // namespace

void SkipOptions::validate() const {
  requirePositive("sample spacing (px)", sampleSpacingPx);
  requirePositive("discontinuity ratio", discontinuityRatio);
  requirePositive("midpoint relative depth", midpointRelativeDepth);
  requireNonNegative("close-loop distance (spacings)", closeLoopSpacings);
  requirePositive("connect depth ratio", connectDepthRatio);
  requireAngle("max gradient angle", maxGradientAngleDeg);
  requireAngle("corner angle", cornerAngleDeg);
  requireCount("extrapolation vertices", extrapolationVertices);
  requireCount("candidates per ray", maxCandidatesPerRay);
  requireCount("alternatives per segment", maxAlternativesPerSegment);
  requireCount("max nodes", maxNodes);
  requireCount("max edges", maxEdges);
  requireNonNegative("alpha", alpha);
  requireNonNegative("beta", beta);
  requireNonNegative("gamma", gamma);
  requireNonNegative("delta", delta);
  requireCount("final iterations", finalIterations);
  requireNonNegative("settle tolerance", settleTolerance);
}

}  // namespace skein::tools::skip
