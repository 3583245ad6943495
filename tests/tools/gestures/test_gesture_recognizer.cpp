#include "skein/tools/gestures/gesture_recognizer.h"

#include "tools/gestures/gesture_corpus.h"

#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace skein::tools::gestures {
namespace {

std::string corpusPath(const std::string& label) {
  return std::string(skein::testing::testDataDir()) + "/gestures/" + label + ".json";
}

std::vector<corpus::CorpusStroke> loadClass(const std::string& label) {
  std::ifstream in(corpusPath(label), std::ios::binary);
  EXPECT_TRUE(in) << "cannot open " << corpusPath(label);
  std::stringstream text;
  text << in.rdbuf();
  return corpus::classFromJson(nlohmann::json::parse(text.str()));
}

// A stroke through `pts`, one sample every `dtMs`.
document::Stroke strokeOf(const std::vector<Vec2>& pts, double dtMs = 8.0) {
  document::Stroke s;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    s.points.push_back({pts[i], dtMs * static_cast<double>(i), 1.0});
  }
  return s;
}

// A circle (or part of one) of radius r around c; angle increasing = clockwise on screen (y down).
std::vector<Vec2> arc(const Vec2& c, double r, double fromDeg, double toDeg, int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    const double a = (fromDeg + (toDeg - fromDeg) * i / n) * std::numbers::pi / 180.0;
    pts.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
  }
  return pts;
}

GestureContext plain() {
  return GestureContext{};
}
GestureContext afterLasso() {
  GestureContext c;
  c.afterLasso = true;
  return c;
}

// ---- the corpus ----

TEST(GestureCorpus, CommittedFilesMatchTheGenerator) {
  for (const std::string& label : corpus::corpusClasses()) {
    const std::vector<corpus::CorpusStroke> committed = loadClass(label);
    const std::vector<corpus::CorpusStroke> generated = corpus::generateClass(label);
    ASSERT_EQ(committed.size(), generated.size()) << label;
    for (std::size_t i = 0; i < committed.size(); ++i) {
      const corpus::CorpusStroke& a = committed[i];
      const corpus::CorpusStroke& b = generated[i];
      ASSERT_EQ(a.id, b.id);
      ASSERT_EQ(a.label, label);
      ASSERT_EQ(a.afterLasso, b.afterLasso) << a.id;
      ASSERT_EQ(a.variation, b.variation) << a.id;
      ASSERT_EQ(a.stroke.points.size(), b.stroke.points.size()) << a.id;
      for (std::size_t k = 0; k < a.stroke.points.size(); ++k) {
        // The files round to 0.1 px, 0.1 ms and 0.01: allow a last-digit difference.
        const document::StrokePoint& p = a.stroke.points[k];
        const document::StrokePoint& q = b.stroke.points[k];
        ASSERT_NEAR(p.position.x(), q.position.x(), 0.11) << a.id << " point " << k;
        ASSERT_NEAR(p.position.y(), q.position.y(), 0.11) << a.id << " point " << k;
        ASSERT_NEAR(p.timeMs, q.timeMs, 0.11) << a.id << " point " << k;
        ASSERT_NEAR(p.pressure, q.pressure, 0.011) << a.id << " point " << k;
      }
      EXPECT_NO_THROW(a.stroke.validate()) << a.id;
    }
  }
}

TEST(GestureCorpus, HasEnoughStrokes) {
  std::size_t design = 0;
  for (const std::string& label : corpus::corpusClasses()) {
    const std::size_t n = loadClass(label).size();
    if (label == "design") {
      design = n;
    } else {
      EXPECT_GE(n, 100u) << label;
    }
  }
  EXPECT_GE(design, 400u);
}

// Recognition over the whole corpus: accuracy on gestures, false positives on design strokes
// (in the context they were recorded in, and all of them again right after a lasso).
TEST(GestureRecognizer, CorpusAccuracyAndFalsePositives) {
  const std::vector<std::string> kinds = {
      "none",  "tap",  "scratch_out", "roll_clockwise", "roll_counter_clockwise",
      "lasso", "span", "flick"};
  std::map<std::string, std::map<std::string, int>> confusion;
  std::vector<std::string> rows;
  int gestures = 0;
  int correct = 0;
  int design = 0;
  int designPositives = 0;
  int designAfterLasso = 0;
  int designAfterLassoPositives = 0;
  int phraseOutside = 0;
  int phraseOutsideNone = 0;
  std::vector<std::string> mistakes;
  // Per class, the range of what the recognizer measured: how far the classes sit from the
  // thresholds (docs/gestures.md shows it).
  struct Range {
    double lo = 1e300;
    double hi = -1e300;
    void add(double v) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  std::map<std::string, std::array<Range, 6>> ranges;
  const auto measure = [&](const std::string& row, const StrokeFeatures& f) {
    std::array<Range, 6>& r = ranges[row];
    r[0].add(f.extent);
    r[1].add(f.durationMs);
    r[2].add(std::abs(f.turningDeg));
    r[3].add(f.cusps);
    r[4].add(f.straightness);
    r[5].add(f.endSpeedRatio);
  };
  double totalUs = 0.0;
  int calls = 0;
  const auto recognize = [&](const document::Stroke& s, const GestureContext& c) {
    const auto t0 = std::chrono::steady_clock::now();
    Gesture g = recognizeGesture(s, c);
    totalUs +=
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    ++calls;
    return g;
  };
  for (const std::string& label : corpus::corpusClasses()) {
    for (const corpus::CorpusStroke& cs : loadClass(label)) {
      GestureContext context;
      context.afterLasso = cs.afterLasso;
      const Gesture g = recognize(cs.stroke, context);
      const std::string got(gestureKindName(g.kind));
      measure(label, g.features);
      if (label == "design") {
        const std::string row = "design";
        if (confusion[row].empty()) {
          rows.push_back(row);
        }
        ++confusion[row][got];
        ++design;
        if (g.kind != GestureKind::None) {
          ++designPositives;
          mistakes.push_back(cs.id + " (" + cs.variation + "): " + g.reason);
        }
        const Gesture h = recognize(cs.stroke, afterLasso());
        const std::string row2 = "design, after lasso";
        if (confusion[row2].empty()) {
          rows.push_back(row2);
        }
        ++confusion[row2][std::string(gestureKindName(h.kind))];
        ++designAfterLasso;
        if (h.kind != GestureKind::None) {
          ++designAfterLassoPositives;
          mistakes.push_back(cs.id + " [after lasso] (" + cs.variation + "): " + h.reason);
        }
        continue;
      }
      if (confusion[label].empty()) {
        rows.push_back(label);
      }
      ++confusion[label][got];
      ++gestures;
      if (got == label) {
        ++correct;
      } else {
        mistakes.push_back(cs.id + " (" + cs.variation + "): " + g.reason);
      }
      if (label == "span" || label == "flick") {
        ++phraseOutside;
        phraseOutsideNone += recognize(cs.stroke, plain()).kind == GestureKind::None ? 1 : 0;
      }
    }
  }
  // The confusion matrix (rows: label, columns: recognized), as docs/gestures.md shows it.
  std::string table = "| label \\ recognized |";
  for (const std::string& k : kinds) {
    table += " " + k + " |";
  }
  table += "\n|---|";
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    table += "---|";
  }
  table += "\n";
  for (const std::string& r : rows) {
    table += "| " + r + " |";
    for (const std::string& k : kinds) {
      const int n = confusion[r].count(k) ? confusion[r][k] : 0;
      table += " " + (n ? std::to_string(n) : std::string(".")) + " |";
    }
    table += "\n";
  }
  std::string features =
      "| class | extent px | duration ms | abs turning deg | cusps | straightness | end speed |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const std::string& label : corpus::corpusClasses()) {
    const std::array<Range, 6>& r = ranges[label];
    char line[256];
    std::snprintf(line, sizeof line,
                  "| %s | %.0f - %.0f | %.0f - %.0f | %.0f - %.0f | %.0f - %.0f | %.2f - %.2f | "
                  "%.2f - %.2f |\n",
                  label.c_str(), r[0].lo, r[0].hi, r[1].lo, r[1].hi, r[2].lo, r[2].hi, r[3].lo,
                  r[3].hi, r[4].lo, r[4].hi, r[5].lo, r[5].hi);
    features += line;
  }
  std::printf("%s\n", features.c_str());
  const double accuracy = static_cast<double>(correct) / gestures;
  const double fp = static_cast<double>(designPositives) / design;
  const double fpAfterLasso = static_cast<double>(designAfterLassoPositives) / designAfterLasso;
  std::printf("%s\n", table.c_str());
  std::printf("gesture accuracy: %d / %d = %.2f %%\n", correct, gestures, 100.0 * accuracy);
  std::printf("design false positives (recorded context): %d / %d = %.2f %%\n", designPositives,
              design, 100.0 * fp);
  std::printf("design false positives (after a lasso): %d / %d = %.2f %%\n",
              designAfterLassoPositives, designAfterLasso, 100.0 * fpAfterLasso);
  std::printf("span and flick outside a lasso phrase recognized as none: %d / %d\n",
              phraseOutsideNone, phraseOutside);
  std::printf("recognition time: %.1f us per stroke (mean of %d calls)\n", totalUs / calls, calls);
  for (const std::string& m : mistakes) {
    std::printf("  miss: %s\n", m.c_str());
  }
  EXPECT_GE(accuracy, 0.98);
  EXPECT_LE(fp, 0.01);
  EXPECT_LE(fpAfterLasso, 0.01);
  EXPECT_EQ(phraseOutsideNone, phraseOutside);
}

// Fresh corpora from the same generator with other seeds, never used to set the thresholds:
// what to expect from strokes like these that the recognizer has not seen.
// Strokes recorded by the app (scripts/record_app_gestures.py: pointer input through the app's
// input path with the auto tool, read back from its journal): mouse strokes at the app's 60 Hz,
// pressure 1, from shapes generated apart from the corpus generator. Every class meets the corpus
// bounds (>= 98 % right, <= 1 % false positives on design strokes): scratch-outs through the cusp
// gap (reversals cut short by a chord between two samples), flicks through leaving out a last
// interval that the release cut short, spans through the rest the app records before a release.
TEST(GestureRecognizer, AppRecordedStrokes) {
  const std::vector<corpus::CorpusStroke> strokes = loadClass("app_recorded");
  ASSERT_GE(strokes.size(), 140U);
  std::map<std::string, std::pair<int, int>> byLabel;  // label: right, total
  for (const corpus::CorpusStroke& cs : strokes) {
    GestureContext context;
    context.afterLasso = cs.afterLasso;
    const Gesture g = recognizeGesture(cs.stroke, context);
    const std::string seen(gestureKindName(g.kind));
    const std::string expected = cs.label == "design" ? "none" : cs.label;
    auto& [right, total] = byLabel[cs.label];
    ++total;
    right += seen == expected ? 1 : 0;
    if (seen != expected) {
      std::printf("  miss %s recognized as %s: %s\n", cs.id.c_str(), seen.c_str(),
                  g.reason.c_str());
    }
  }
  for (const auto& [label, counts] : byLabel) {
    std::printf("app-recorded %-24s %d / %d right\n", label.c_str(), counts.first, counts.second);
    EXPECT_GE(counts.second, 15) << label;
    if (label == "design") {
      EXPECT_LE(counts.second - counts.first, 0.01 * counts.second);  // false positives
    } else {
      EXPECT_GE(counts.first, 0.98 * counts.second) << label;
    }
  }
}

TEST(GestureRecognizer, HeldOutCorporaFromOtherSeeds) {
  int gestures = 0;
  int correct = 0;
  int design = 0;
  int positives = 0;
  for (std::uint64_t salt = 1; salt <= 4; ++salt) {
    int saltGestures = 0;
    int saltCorrect = 0;
    int saltPositives = 0;
    int saltDesign = 0;
    for (const std::string& label : corpus::corpusClasses()) {
      for (const corpus::CorpusStroke& cs : corpus::generateClass(label, salt)) {
        GestureContext context;
        context.afterLasso = cs.afterLasso;
        const Gesture g = recognizeGesture(cs.stroke, context);
        if (label == "design") {
          ++saltDesign;
          saltPositives += g.kind != GestureKind::None ? 1 : 0;
          saltPositives += recognizeGesture(cs.stroke, afterLasso()).kind != GestureKind::None;
          ++saltDesign;
        } else {
          ++saltGestures;
          if (gestureKindName(g.kind) == label) {
            ++saltCorrect;
          } else {
            std::printf("  salt %d miss: %s (%s): %s\n", static_cast<int>(salt), cs.id.c_str(),
                        cs.variation.c_str(), g.reason.c_str());
          }
        }
      }
    }
    std::printf("salt %d: gestures %d / %d, design false positives %d / %d (both contexts)\n",
                static_cast<int>(salt), saltCorrect, saltGestures, saltPositives, saltDesign);
    gestures += saltGestures;
    correct += saltCorrect;
    design += saltDesign;
    positives += saltPositives;
  }
  const double accuracy = static_cast<double>(correct) / gestures;
  const double fp = static_cast<double>(positives) / design;
  std::printf("held out: accuracy %.2f %%, design false positives %.2f %%\n", 100.0 * accuracy,
              100.0 * fp);
  EXPECT_GE(accuracy, 0.98);
  EXPECT_LE(fp, 0.01);
}

// ---- each gesture's data ----

TEST(GestureRecognizer, TapIsAtTheMeanPosition) {
  const Gesture g =
      recognizeGesture(strokeOf({{100, 200}, {101, 201}, {102, 199}, {101, 200}}), plain());
  ASSERT_EQ(g.kind, GestureKind::Tap) << g.reason;
  ASSERT_NE(g.dataAs<TapData>(), nullptr);
  EXPECT_NEAR(g.dataAs<TapData>()->position.x(), 101.0, 1e-9);
  EXPECT_NEAR(g.dataAs<TapData>()->position.y(), 200.0, 1e-9);
}

TEST(GestureRecognizer, LongPressIsNotATap) {
  const Gesture g = recognizeGesture(strokeOf({{100, 200}, {101, 201}}, 900.0), plain());
  EXPECT_EQ(g.kind, GestureKind::None) << g.reason;
}

// A zigzag of `swings` strokes, each 60 px across, advancing 10 px per swing.
std::vector<Vec2> zigzag(int swings, const Vec2& origin) {
  std::vector<Vec2> vertices;
  for (int k = 0; k <= swings; ++k) {
    vertices.push_back(origin + Vec2(10.0 * k, k % 2 == 0 ? 0.0 : 60.0));
  }
  std::vector<Vec2> pts;
  for (std::size_t k = 0; k + 1 < vertices.size(); ++k) {
    for (int i = 0; i < 10; ++i) {
      pts.push_back(vertices[k] + (vertices[k + 1] - vertices[k]) * (i / 10.0));
    }
  }
  pts.push_back(vertices.back());
  return pts;
}

TEST(GestureRecognizer, ScratchOutCountsItsCusps) {
  for (int swings = 4; swings <= 9; ++swings) {
    const Gesture g = recognizeGesture(strokeOf(zigzag(swings, {400, 300})), plain());
    ASSERT_EQ(g.kind, GestureKind::ScratchOut) << swings << ": " << g.reason;
    const ScratchOutData* d = g.dataAs<ScratchOutData>();
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->cusps, swings - 1);
    EXPECT_EQ(d->cuspPoints.size(), static_cast<std::size_t>(swings - 1));
    EXPECT_NEAR(d->boundsMin.x(), 400.0, 1e-9);
    EXPECT_NEAR(d->boundsMax.x(), 400.0 + 10.0 * swings, 1e-9);
    EXPECT_NEAR(d->boundsMin.y(), 300.0, 1e-9);
    EXPECT_NEAR(d->boundsMax.y(), 360.0, 1e-9);
    EXPECT_GE(d->region.size(), 4u);
    EXPECT_GT((d->axisEnd - d->axisStart).norm(), 50.0);
  }
  // Three swings (two cusps) are a design stroke with corners, not a scratch-out.
  EXPECT_EQ(recognizeGesture(strokeOf(zigzag(3, {400, 300})), plain()).kind, GestureKind::None);
}

TEST(GestureRecognizer, LassoHasItsCentreAndRadius) {
  const Gesture g = recognizeGesture(strokeOf(arc({300, 200}, 40, 30, 30 + 355, 60)), plain());
  ASSERT_EQ(g.kind, GestureKind::Lasso) << g.reason;
  const LassoData* d = g.dataAs<LassoData>();
  ASSERT_NE(d, nullptr);
  EXPECT_NEAR(d->centre.x(), 300.0, 1.5);
  EXPECT_NEAR(d->centre.y(), 200.0, 1.5);
  EXPECT_NEAR(d->radius, 40.0, 1.5);
  EXPECT_GE(d->polygon.size(), 16u);
}

TEST(GestureRecognizer, LassoOvershootingItsStartIsStillALasso) {
  const Gesture g = recognizeGesture(strokeOf(arc({300, 200}, 30, 0, -390, 60)), plain());
  ASSERT_EQ(g.kind, GestureKind::Lasso) << g.reason;
  EXPECT_NEAR(g.dataAs<LassoData>()->centre.x(), 300.0, 2.0);
  EXPECT_NEAR(g.dataAs<LassoData>()->radius, 30.0, 2.0);
}

TEST(GestureRecognizer, LargeClosedLoopIsADesignStroke) {
  EXPECT_EQ(recognizeGesture(strokeOf(arc({800, 500}, 250, 0, 360, 200)), plain()).kind,
            GestureKind::None);
}

// A pigtail: in along +x, one loop of radius 20, out along +x, turning clockwise on screen
// when `clockwise` (pixel y points down).
std::vector<Vec2> pigtail(const Vec2& at, bool clockwise) {
  const double sign = clockwise ? 1.0 : -1.0;
  std::vector<Vec2> pts;
  for (int i = 0; i <= 10; ++i) {
    pts.push_back(at + Vec2(-40.0 + 4.0 * i, 0.0));
  }
  // A circle tangent to the x axis at `at`, centre below (clockwise) or above it.
  const Vec2 c = at + Vec2(0.0, sign * 20.0);
  for (int i = 1; i <= 40; ++i) {
    const double a = -std::numbers::pi / 2.0 + (2.0 * std::numbers::pi + 0.5) * i / 40.0;
    pts.push_back(c + 20.0 * Vec2(std::cos(a), sign * std::sin(a)));
  }
  const Vec2 dir = (pts.back() - pts[pts.size() - 2]).normalized();
  const Vec2 last = pts.back();
  for (int i = 1; i <= 10; ++i) {
    pts.push_back(last + 4.0 * i * dir);
  }
  return pts;
}

TEST(GestureRecognizer, RollDirectionIsAsSeenOnScreen) {
  // On screen (y down), going right then turning down is clockwise.
  const Gesture cw = recognizeGesture(strokeOf(pigtail({500, 400}, true)), plain());
  ASSERT_EQ(cw.kind, GestureKind::RollClockwise) << cw.reason;
  EXPECT_GT(cw.dataAs<RollData>()->turningDeg, 300.0);
  EXPECT_NEAR(cw.dataAs<RollData>()->centre.y(), 420.0, 5.0);  // the loop is below the tail
  const Gesture ccw = recognizeGesture(strokeOf(pigtail({500, 400}, false)), plain());
  ASSERT_EQ(ccw.kind, GestureKind::RollCounterClockwise) << ccw.reason;
  EXPECT_LT(ccw.dataAs<RollData>()->turningDeg, -300.0);
  EXPECT_NEAR(ccw.dataAs<RollData>()->centre.y(), 380.0, 5.0);
  EXPECT_NEAR(ccw.dataAs<RollData>()->radius, 20.0, 4.0);
}

std::vector<Vec2> line(const Vec2& a, const Vec2& b, int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    pts.push_back(a + (b - a) * (static_cast<double>(i) / n));
  }
  return pts;
}

// Samples along a->b at times following a minimum-jerk profile truncated at `cut` (1: comes to
// rest; < 1: the pen lifts while still moving).
document::Stroke timedLine(const Vec2& a, const Vec2& b, double durationMs, double cut) {
  const auto mj = [](double x) { return x * x * x * (10.0 - 15.0 * x + 6.0 * x * x); };
  document::Stroke s;
  const int n = 20;
  for (int i = 0; i <= n; ++i) {
    const double tau = static_cast<double>(i) / n;
    s.points.push_back({a + (b - a) * (mj(tau * cut) / mj(cut)), tau * durationMs, 1.0});
  }
  return s;
}

TEST(GestureRecognizer, FlickHasItsDirectionAndLength) {
  const Gesture g = recognizeGesture(timedLine({600, 500}, {660, 420}, 80.0, 0.65), afterLasso());
  ASSERT_EQ(g.kind, GestureKind::Flick) << g.reason;
  const FlickData* d = g.dataAs<FlickData>();
  ASSERT_NE(d, nullptr);
  EXPECT_NEAR(d->direction.x(), 0.6, 1e-9);
  EXPECT_NEAR(d->direction.y(), -0.8, 1e-9);  // upwards on screen
  EXPECT_NEAR(d->length, 100.0, 1e-9);
  EXPECT_NEAR(d->start.x(), 600.0, 1e-9);
  // Outside the lasso phrase it is nothing.
  EXPECT_EQ(recognizeGesture(timedLine({600, 500}, {660, 420}, 80.0, 0.65), plain()).kind,
            GestureKind::None);
}

TEST(GestureRecognizer, SpanHasItsEndPoints) {
  const Gesture g = recognizeGesture(timedLine({300, 300}, {400, 350}, 500.0, 1.0), afterLasso());
  ASSERT_EQ(g.kind, GestureKind::Span) << g.reason;
  EXPECT_EQ(g.dataAs<SpanData>()->start, Vec2(300, 300));
  EXPECT_EQ(g.dataAs<SpanData>()->end, Vec2(400, 350));
  EXPECT_EQ(recognizeGesture(timedLine({300, 300}, {400, 350}, 500.0, 1.0), plain()).kind,
            GestureKind::None);
  // A long straight line is a design stroke even after a lasso.
  EXPECT_EQ(recognizeGesture(timedLine({100, 300}, {900, 350}, 900.0, 1.0), afterLasso()).kind,
            GestureKind::None);
}

TEST(GestureRecognizer, ThresholdsScaleWithTheViewport) {
  // A 60-px-radius lasso on a 1600x1000 viewport is fine; scaled up 2.5x on a 4000x2500
  // viewport it is too, and on the small viewport the big one is a design stroke.
  const document::Stroke big = strokeOf(arc({1000, 1000}, 150, 0, 355, 60));
  EXPECT_EQ(recognizeGesture(big, plain()).kind, GestureKind::None);
  GestureContext large;
  large.viewportSize = Vec2(4000, 2500);
  EXPECT_EQ(recognizeGesture(big, large).kind, GestureKind::Lasso);
}

// ---- degenerate input: never crashes, never throws ----

TEST(GestureRecognizer, DegenerateStrokes) {
  EXPECT_EQ(recognizeGesture(document::Stroke{}, plain()).kind, GestureKind::None);
  const Gesture one = recognizeGesture(strokeOf({{5, 6}}), plain());
  EXPECT_EQ(one.kind, GestureKind::Tap) << one.reason;
  EXPECT_EQ(one.dataAs<TapData>()->position, Vec2(5, 6));
  EXPECT_EQ(recognizeGesture(strokeOf({{5, 6}, {5, 6}, {5, 6}}), plain()).kind, GestureKind::Tap);

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(recognizeGesture(strokeOf({{5, 6}, {nan, 6}, {50, 60}}), plain()).kind,
            GestureKind::None);
  EXPECT_EQ(recognizeGesture(strokeOf({{5, 6}, {inf, 6}}), plain()).kind, GestureKind::None);
  document::Stroke badTime = strokeOf({{5, 6}, {50, 60}});
  badTime.points[1].timeMs = nan;
  EXPECT_EQ(recognizeGesture(badTime, afterLasso()).kind, GestureKind::None);

  // Time going backwards, all samples at one time, a zero viewport: handled.
  document::Stroke backwards = strokeOf(line({100, 100}, {200, 100}, 10));
  backwards.points[5].timeMs = -100.0;
  EXPECT_NO_THROW(recognizeGesture(backwards, afterLasso()));
  const document::Stroke instant = strokeOf(line({100, 100}, {200, 100}, 10), 0.0);
  EXPECT_EQ(recognizeGesture(instant, afterLasso()).kind, GestureKind::Span);
  GestureContext zero;
  zero.viewportSize = Vec2(0, 0);
  EXPECT_NO_THROW(recognizeGesture(strokeOf(arc({300, 200}, 40, 0, 355, 60)), zero));
  // Enormous coordinates and many samples.
  EXPECT_NO_THROW(recognizeGesture(strokeOf(line({-1e12, 0}, {1e12, 1}, 100000)), plain()));
  EXPECT_EQ(recognizeGesture(strokeOf({{0, 0}, {1e-12, 0}}), plain()).kind, GestureKind::Tap);
}

TEST(GestureRecognizer, IsDeterministic) {
  for (const corpus::CorpusStroke& cs : loadClass("lasso")) {
    const Gesture a = recognizeGesture(cs.stroke, plain());
    const Gesture b = recognizeGesture(cs.stroke, plain());
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.reason, b.reason);
  }
}

TEST(GestureKindNames, RoundTrip) {
  for (const GestureKind k : {GestureKind::None, GestureKind::Tap, GestureKind::ScratchOut,
                              GestureKind::RollClockwise, GestureKind::RollCounterClockwise,
                              GestureKind::Lasso, GestureKind::Span, GestureKind::Flick}) {
    EXPECT_EQ(gestureKindFromName(gestureKindName(k)), k);
  }
  EXPECT_EQ(gestureKindFromName("wave"), std::nullopt);
}

}  // namespace
}  // namespace skein::tools::gestures
