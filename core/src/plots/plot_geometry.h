// Small 2-D geometry the plot module needs: convex hull, convex polygon intersection area, point-in-box tests.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace cc::plots_detail {

// Andrew's monotone chain; counter-clockwise, no repeated first point, collinear points dropped.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> pts);
double polygonArea(const std::vector<Eigen::Vector2d>& poly);  // signed, > 0 counter-clockwise
// Area of the intersection of two convex counter-clockwise polygons (Sutherland-Hodgman clipping).
double convexIntersectionArea(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b);

}  // namespace cc::plots_detail
