// SVG export of a sketchbook page, parsed back: every path's cubic Béziers reproduce its curve's
// B-spline (evaluated here independently, span by span) and stay near the arc that was drawn;
// stroke widths follow the pen pressure; bad pages are clear errors.
#include "skein/error.h"
#include "skein/io/svg_export.h"
#include "skein/session/session.h"
#include "skein/tools/ink/wet_curve.h"
#include "skein/view/paper_view.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>

namespace skein::io {
namespace {

view::PaperView paper() {
  view::PaperView v;
  v.scale = 200.0;  // 1 px = 0.005 page units
  v.width = 1600;
  v.height = 1000;
  return v;
}

// A page point on the true arc k (centre, radius 1, from 30 to 150 degrees), s in [0, 1].
Vec2 truth(const Vec2& centre, double s) {
  const double a = std::numbers::pi * (1.0 / 6.0 + 2.0 / 3.0 * s);
  return centre + Vec2(std::cos(a), std::sin(a));
}

session::StrokeEvent arcStroke(const Vec2& centre, double pressure, double atMs) {
  session::StrokeEvent e;
  e.tool = "ink";
  e.options = {{"point", {0, 0, 0}}};
  e.atMs = atMs;
  for (int i = 0; i < 150; ++i) {
    e.stroke.points.push_back(
        {view::pageToPixel(paper(), truth(centre, i / 149.0)), 5.0 * i, pressure});
  }
  return e;
}

struct ParsedPath {
  double width = 0.0;
  std::vector<std::array<Vec2, 4>> beziers;
  bool closed = false;
};

// A small parser for what pageSvg writes: <path id=".." stroke-width=".." d="M x y C ... [Z]"/>.
std::map<std::string, ParsedPath> parsePaths(const std::string& svg, std::array<double, 4>* box) {
  const std::regex viewBox(R"re(viewBox="([^"]*)")re");
  std::smatch m;
  if (std::regex_search(svg, m, viewBox)) {
    std::istringstream in(m[1].str());
    in >> (*box)[0] >> (*box)[1] >> (*box)[2] >> (*box)[3];
  }
  std::map<std::string, ParsedPath> out;
  const std::regex path(R"re(<path id="([^"]+)" stroke-width="([^"]+)" d="([^"]+)"/>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path); it != std::sregex_iterator();
       ++it) {
    ParsedPath p;
    p.width = std::stod((*it)[2].str());
    std::istringstream d((*it)[3].str());
    std::string op;
    Vec2 pen;
    d >> op;
    EXPECT_EQ(op, "M");
    d >> pen.x() >> pen.y();
    while (d >> op) {
      if (op == "Z") {
        p.closed = true;
        break;
      }
      EXPECT_EQ(op, "C");
      std::array<Vec2, 4> b{pen, {}, {}, {}};
      for (int k = 1; k < 4; ++k) {
        d >> b[k].x() >> b[k].y();
      }
      EXPECT_FALSE(d.fail());
      pen = b[3];
      p.beziers.push_back(b);
    }
    out[(*it)[1].str()] = p;
  }
  return out;
}

// De Casteljau, in SVG coordinates.
Vec2 bezierAt(const std::array<Vec2, 4>& b, double s) {
  std::array<Vec2, 4> q = b;
  for (int level = 3; level > 0; --level) {
    for (int k = 0; k < level; ++k) {
      q[k] = (1 - s) * q[k] + s * q[k + 1];
    }
  }
  return q[0];
}

// The B-spline's point at t by the Cox-de Boor recursion (independent of geometry::BSpline).
Vec3 coxDeBoor(const geometry::BSpline3& c, double t) {
  const int p = c.degree;
  const std::vector<double>& u = c.knots;
  const std::size_t n = c.controlPoints.size();
  std::vector<double> basis(u.size() - 1, 0.0);
  const double end = u[u.size() - 1 - static_cast<std::size_t>(p)];
  for (std::size_t i = 0; i + 1 < u.size(); ++i) {
    const bool last = t >= end && u[i] < u[i + 1] && u[i + 1] == end;
    basis[i] = ((u[i] <= t && t < u[i + 1]) || last) ? 1.0 : 0.0;
  }
  for (int k = 1; k <= p; ++k) {
    for (std::size_t i = 0; i + static_cast<std::size_t>(k) + 1 < u.size(); ++i) {
      const double a = u[i + k] - u[i];
      const double b = u[i + k + 1] - u[i + 1];
      basis[i] = (a > 0 ? (t - u[i]) / a * basis[i] : 0.0) +
                 (b > 0 ? (u[i + k + 1] - t) / b * basis[i + 1] : 0.0);
    }
  }
  Vec3 out = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    out += basis[i] * c.controlPoints[i];
  }
  return out;
}

session::Session twoCurvePage() {
  session::Session s(session::SceneSpec{});
  s.apply(session::CameraEvent{view::paperCamera(paper()), 0.0});
  s.apply(arcStroke({0, -1}, 0.5, 1000.0));
  s.apply(arcStroke({1.5, -0.5}, 1.0, 5000.0));
  return s;
}

TEST(SvgExport, PathsReproduceTheCurvesSplinesAndWidths) {
  const session::Session s = twoCurvePage();
  const std::string svg = pageSvg(s.document(), 1);
  std::array<double, 4> box{};
  const std::map<std::string, ParsedPath> paths = parsePaths(svg, &box);
  ASSERT_EQ(paths.size(), 2U) << svg;
  EXPECT_GT(box[2], 0);
  EXPECT_GT(box[3], 0);
  // Widths: 3 px x pressure x 0.005 page units a pixel.
  EXPECT_NEAR(paths.at("c1").width, 3 * 0.5 * 0.005, 1e-9);
  EXPECT_NEAR(paths.at("c2").width, 3 * 1.0 * 0.005, 1e-9);
  const std::map<std::string, Vec2> centres = {{"c1", {0, -1}}, {"c2", {1.5, -0.5}}};
  for (const document::Curve& c : s.document().layers[0].curves) {
    const ParsedPath& p = paths.at(c.id);
    const auto* spline = c.data.get<tools::ink::WorldSpline>(tools::ink::kSplineKey);
    ASSERT_NE(spline, nullptr);
    // One Bézier per non-empty knot span, each matching the spline over its span.
    std::vector<double> spans;
    for (std::size_t i = 0; i + 1 < spline->spline.knots.size(); ++i) {
      if (spline->spline.knots[i] < spline->spline.knots[i + 1]) {
        spans.push_back(spline->spline.knots[i]);
        spans.push_back(spline->spline.knots[i + 1]);
      }
    }
    ASSERT_EQ(p.beziers.size(), spans.size() / 2);
    double worst = 0.0;
    double offTruth = 0.0;
    for (std::size_t k = 0; k < p.beziers.size(); ++k) {
      for (int j = 0; j <= 10; ++j) {
        const double sj = j / 10.0;
        const Vec3 w =
            coxDeBoor(spline->spline, spans[2 * k] + sj * (spans[2 * k + 1] - spans[2 * k]));
        const Vec2 svgPoint = bezierAt(p.beziers[k], sj);
        worst = std::max(worst, (svgPoint - Vec2(w.x(), -w.y())).norm());
        // Near the arc that was drawn (a fitted stroke: within 2 px = 0.01 page units).
        double nearest = 1e9;
        for (int i = 0; i <= 2000; ++i) {
          const Vec2 t = truth(centres.at(c.id), i / 2000.0);
          nearest = std::min(nearest, (Vec2(svgPoint.x(), -svgPoint.y()) - t).norm());
        }
        offTruth = std::max(offTruth, nearest);
      }
    }
    EXPECT_LT(worst, 1e-9) << c.id;
    EXPECT_LT(offTruth, 0.01) << c.id;
    // Every point lies inside the viewBox.
    for (const auto& b : p.beziers) {
      for (const Vec2& v : b) {
        EXPECT_GE(v.x(), box[0]);
        EXPECT_LE(v.x(), box[0] + box[2]);
        EXPECT_GE(v.y(), box[1]);
        EXPECT_LE(v.y(), box[1] + box[3]);
      }
    }
  }
}

TEST(SvgExport, ExportsOnlyThePageAsked) {
  session::Session s = twoCurvePage();
  s.apply(session::CommandEvent{"page_flip", nlohmann::json::object(), 9000.0});
  s.apply(arcStroke({0, 0}, 0.8, 10000.0));
  std::array<double, 4> box{};
  EXPECT_EQ(parsePaths(pageSvg(s.document(), 1), &box).size(), 2U);
  const auto page2 = parsePaths(pageSvg(s.document(), 2), &box);
  ASSERT_EQ(page2.size(), 1U);
  EXPECT_TRUE(page2.contains("c3"));
}

TEST(SvgExport, BadPagesAreClearErrors) {
  session::Session s = twoCurvePage();
  try {
    pageSvg(s.document(), 4);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("page 4: no such page; the sketchbook's pages are 1"),
              std::string::npos)
        << e.what();
  }
  s.apply(session::CommandEvent{"page_flip", nlohmann::json::object(), 9000.0});
  try {
    pageSvg(s.document(), 2);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no curves"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skein::io
