// The support overlays: contact crosses and force segments, the support polygon, the centre of mass.

#include "mobmanip/viewer/support_overlays.hpp"

#include <algorithm>
#include <cmath>

namespace mobmanip::viewer {
namespace {

constexpr double kCross = 0.04;       // m, half the arms of a cross
constexpr double kGreenMargin = 0.5;  // rad (about 30 deg): the polygon is green from here on
const Eigen::Vector3f kContactRgb(0.15f, 0.55f, 1.0f), kComRgb(1.0f, 0.9f, 0.1f);

double cross_z(const Eigen::Vector3d& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

void add_cross(const Eigen::Vector3d& p, const Eigen::Vector3f& colour,
               std::vector<std::vector<Eigen::Vector3d>>& lines, std::vector<Eigen::Vector3f>& rgb) {
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[axis] = kCross;
    lines.push_back({p - d, p + d});
    rgb.push_back(colour);
  }
}

Eigen::Vector3f margin_rgb(double margin) {
  const float t = std::isnan(margin) ? 0.0f : static_cast<float>(std::clamp(margin / kGreenMargin, 0.0, 1.0));
  return Eigen::Vector3f(1.0f - t, 0.2f + 0.7f * t, 0.15f);
}

}  // namespace

std::vector<Eigen::Vector3d> support_polygon(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> p = points;
  std::sort(p.begin(), p.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  // Andrew's monotone chain: the lower hull left to right, then the upper one back
  std::vector<Eigen::Vector3d> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross_z(hull[k - 2], hull[k - 1], p[i]) <= 0.0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross_z(hull[k - 2], hull[k - 1], p[i]) <= 0.0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k);  // closed: the first point is the last
  return hull;
}

void add_support_overlays(const sim::ScenePoses& poses, const SupportOverlays& which,
                          const Eigen::Vector3f& default_rgb, std::vector<std::vector<Eigen::Vector3d>>& lines,
                          std::vector<Eigen::Vector3f>& rgb) {
  rgb.resize(lines.size(), default_rgb);
  const std::vector<Eigen::Vector3d>& points = poses.contact_points;
  if (which.contacts)
    for (std::size_t i = 0; i < points.size(); ++i) {
      add_cross(points[i], kContactRgb, lines, rgb);
      if (i < poses.contact_forces.size()) {
        lines.push_back({points[i], points[i] + kForceScale * poses.contact_forces[i]});
        rgb.push_back(kContactRgb);
      }
    }
  if (which.support && points.size() >= 3) {
    lines.push_back(support_polygon(points));
    rgb.push_back(margin_rgb(poses.stability_margin));
  }
  if (which.com && poses.centre_of_mass.allFinite()) {
    const Eigen::Vector3d& c = poses.centre_of_mass;
    add_cross(c, kComRgb, lines, rgb);
    double ground = c.z();
    for (const Eigen::Vector3d& p : points) ground = std::min(ground, p.z());
    if (points.empty()) ground = 0.0;
    lines.push_back({c, Eigen::Vector3d(c.x(), c.y(), ground)});
    rgb.push_back(kComRgb);
  }
}

}  // namespace mobmanip::viewer
