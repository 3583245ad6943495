#pragma once
// Menger curvature: the curvature of the circle through three points, 4 * area / (product of
// the side lengths) = 1 / circumradius, in 1 / (the points' units). Discrete curvature of a
// polyline at its interior vertices, and its mean (SecondSkin's straightness measure).

#include "skein/geometry/bspline.h"

#include <vector>

namespace skein::geometry {

// The Menger curvature of a, b, c (>= 0; 0 when they are collinear or two coincide).
template <int Dim>
double mengerCurvature(const VecN<Dim>& a, const VecN<Dim>& b, const VecN<Dim>& c);

// The signed Menger curvature of a, b, c in the plane: positive when a -> b -> c turns
// counter-clockwise in (x, y) (clockwise on a y-down screen), negative the other way.
double signedMengerCurvature(const Vec2& a, const Vec2& b, const Vec2& c);

// The Menger curvature at each interior vertex i (of points i-1, i, i+1): points.size() - 2
// values, none for fewer than three points.
template <int Dim>
std::vector<double> mengerCurvatures(const PolylineN<Dim>& points);

// The mean of mengerCurvatures(points); 0 for fewer than three points.
template <int Dim>
double meanMengerCurvature(const PolylineN<Dim>& points);

}  // namespace skein::geometry
