#include "skein/geometry/similarity_fit.h"

#include "skein/error.h"

#include <cmath>
#include <cstddef>
#include <string>

namespace skein::geometry {

Vec2 Similarity2::apply(const Vec2& x) const {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return scale * Vec2(c * x.x() - s * x.y(), s * x.x() + c * x.y()) + translation;
}

SimilarityFit fitSimilarity(const Polyline2& source, const Polyline2& target) {
  if (source.empty() || source.size() != target.size()) {
    throw InputError(
        "similarity fit: expected two polylines with the same number (>= 1) of "
        "points, found " +
        std::to_string(source.size()) + " and " + std::to_string(target.size()));
  }
  for (std::size_t i = 0; i < source.size(); ++i) {
    if (!source[i].allFinite() || !target[i].allFinite()) {
      throw InputError("similarity fit: point " + std::to_string(i) + " is not finite");
    }
  }
  const auto n = static_cast<double>(source.size());
  Vec2 meanP = Vec2::Zero();
  Vec2 meanQ = Vec2::Zero();
  for (std::size_t i = 0; i < source.size(); ++i) {
    meanP += source[i];
    meanQ += target[i];
  }
  meanP /= n;
  meanQ /= n;
  // In complex numbers: the least-squares z minimizing sum |z p_i - q_i|^2 (centred) is
  // sum conj(p_i) q_i / sum |p_i|^2; its modulus is the scale and its argument the angle.
  double dot = 0.0;
  double cross = 0.0;
  double pp = 0.0;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Vec2 p = source[i] - meanP;
    const Vec2 q = target[i] - meanQ;
    dot += p.dot(q);
    cross += p.x() * q.y() - p.y() * q.x();
    pp += p.squaredNorm();
  }
  SimilarityFit fit;
  if (pp > 1e-300 && (dot != 0.0 || cross != 0.0)) {
    fit.transform.angle = std::atan2(cross, dot);
    fit.transform.scale = std::hypot(dot, cross) / pp;
  }
  const Similarity2 rotateScale{fit.transform.scale, fit.transform.angle, Vec2::Zero()};
  fit.transform.translation = meanQ - rotateScale.apply(meanP);
  double sum = 0.0;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const double r = (fit.transform.apply(source[i]) - target[i]).norm();
    sum += r;
    sum2 += r * r;
  }
  fit.meanResidual = sum / n;
  fit.rmsResidual = std::sqrt(sum2 / n);
  return fit;
}

}  // namespace skein::geometry
