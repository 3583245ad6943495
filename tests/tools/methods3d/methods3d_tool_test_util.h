#pragma once
// Helpers for the issue-7 tool tests: sessions, stroke events from known 3D curves (through
// view/methods3d_test_util.h, which builds the ground truth without the code under test), and
// the comparison of a live stroke's edit with replay.

#include "skein/error.h"
#include "skein/session/session.h"
#include "support/session_builders.h"
#include "view/methods3d_test_util.h"

#include <gtest/gtest.h>

#include <span>
#include <string>
#include <vector>

namespace skein::tools::methods3d::testing {

using view::testing::Curve3;

inline session::Session sessionWithCamera(const view::Camera& camera) {
  session::Session s(session::SceneSpec{});
  s.apply(session::CameraEvent{camera});
  return s;
}

// The symmetric cases: a known curve (its mirror about x = 0 the second) seen by one camera.
struct SymmetricCase {
  std::string name;
  Curve3 curve;
  view::Camera camera;
};

inline std::vector<SymmetricCase> symmetricCases() {
  using view::testing::helixPiece;
  using view::testing::orthographicFrom;
  using view::testing::perspectiveFrom;
  using view::testing::sCurve;
  using view::testing::tiltedArc;
  return {{"helix/perspective", helixPiece(), perspectiveFrom({3.5, 2.0, 5.0})},
          {"helix/orthographic", helixPiece(), orthographicFrom({3.5, 2.0, 5.0})},
          {"arc/perspective", tiltedArc(), perspectiveFrom({-2.5, 1.5, 5.5})},
          {"arc/orthographic", tiltedArc(), orthographicFrom({2.0, -1.5, 5.0})},
          {"s/perspective", sCurve(), perspectiveFrom({4.0, 1.0, 4.0})},
          {"s/orthographic", sCurve(), orthographicFrom({3.5, 1.0, 4.0})}};
}

// The two-view cases: a known curve seen by two cameras (p perspective, o orthographic).
struct TwoViewCase {
  std::string name;
  Curve3 curve;
  view::Camera first;
  view::Camera second;
};

inline std::vector<TwoViewCase> twoViewCases() {
  using view::testing::helixPiece;
  using view::testing::orthographicFrom;
  using view::testing::perspectiveFrom;
  using view::testing::sCurve;
  using view::testing::tiltedArc;
  return {
      {"helix/p-p", helixPiece(), perspectiveFrom({3.5, 2.0, 5.0}),
       perspectiveFrom({-2.0, 3.0, 4.5})},
      {"helix/o-p", helixPiece(), orthographicFrom({3.0, 1.0, 5.0}),
       perspectiveFrom({5.0, 2.5, -1.0})},
      {"arc/p-o", tiltedArc(), perspectiveFrom({4.0, 2.0, 3.0}),
       orthographicFrom({-1.0, 4.0, 4.0})},
      {"s/o-o", sCurve(), orthographicFrom({5.0, 0.5, 1.0}), orthographicFrom({1.0, 1.0, 5.0})}};
}

// The stroke event of curve f seen by camera: n samples over [u0, u1], optionally with seeded
// 1 px noise (sigma px), 8 ms apart, no event time (so strokes never refine one another).
inline session::StrokeEvent strokeEvent(const view::Camera& camera, const Curve3& f, int n,
                                        const std::string& tool, nlohmann::json options,
                                        double sigma = 0.0, unsigned seed = 1, double u0 = 0.0,
                                        double u1 = 1.0) {
  geometry::Polyline2 px = view::testing::strokeOf(camera, f, n, u0, u1);
  if (sigma > 0.0) {
    px = view::testing::noisy(px, sigma, seed);
  }
  if (options.is_null()) {
    options = nlohmann::json::object();
  }
  return skein::testing::strokeThrough({px.begin(), px.end()}, tool, std::move(options));
}

// The stroke applied live (fed in uneven chunks, then finished) and by replay in two copies of
// the same session give equal documents; the live one reused its operation.
inline void expectLiveEqualsReplay(session::Session& live, session::Session& replayed,
                                   const session::StrokeEvent& e) {
  const auto stroke = live.beginStroke(e, live.camera());
  std::size_t fed = 0;
  for (std::size_t chunk = 1; fed < e.stroke.points.size(); chunk = chunk % 7 + 1) {
    const std::size_t n = std::min(chunk, e.stroke.points.size() - fed);
    stroke->extend(std::span(e.stroke.points).subspan(fed, n));
    fed += n;
  }
  live.apply(stroke->event(), stroke.get());
  replayed.apply(e);
  EXPECT_TRUE(live.timings().back().reusedLiveStroke);
  EXPECT_EQ(live.document(), replayed.document());
  live.document().validate();
}

// Within `rms` of the curve's size RMS and `max` at worst (fractions), against the true curve.
inline void expectWithin(const Polyline3& points, const Curve3& truth, double rms, double max) {
  const double size = view::testing::sizeOf(truth);
  const view::testing::Error3 e = view::testing::errorTo(points, truth);
  EXPECT_LT(e.rms, rms * size) << "rms " << e.rms / size << " max " << e.max / size;
  EXPECT_LT(e.max, max * size) << "rms " << e.rms / size << " max " << e.max / size;
}

// Clean strokes: within 0.5 % of the curve's size RMS, 1.5 % at worst (the ink tests' bounds).
// Every stroke is fitted first (within 0.5 px, a few px at the fitted ends, as ink does); the
// worst points are those deviations (amplified, for the two-curve methods, where the strokes run
// near their epipolar lines). The geometry itself is exact: tests/view.
inline void expectClean(const Polyline3& points, const Curve3& truth) {
  expectWithin(points, truth, 0.005, 0.015);
}

// Noisy strokes (1 px): within 1 % RMS, 5 % at worst.
inline void expectNoisy(const Polyline3& points, const Curve3& truth) {
  expectWithin(points, truth, 0.01, 0.05);
}

// The message of the InputError `f` throws ("" when none).
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace skein::tools::methods3d::testing
