#include "datasets/homogenize/crosswalk_centre_line.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <vector>

namespace trajbench::homogenize {
namespace {

std::optional<scene::Polyline> Segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  if (a == b) return std::nullopt;
  return scene::Polyline(std::vector<Eigen::Vector2d>{a, b});
}

std::optional<scene::Polyline> QuadrilateralCentreLine(const std::vector<Eigen::Vector2d>& p,
                                                       bool first_pair_is_long) {
  if (first_pair_is_long) return Segment((p[0] + p[3]) / 2.0, (p[1] + p[2]) / 2.0);
  return Segment((p[0] + p[1]) / 2.0, (p[3] + p[2]) / 2.0);
}

std::optional<scene::Polyline> PrincipalAxisCentreLine(const std::vector<Eigen::Vector2d>& p) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& point : p) mean += point;
  mean /= static_cast<double>(p.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& point : p) scatter += (point - mean) * (point - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  Eigen::Vector2d axis = solver.eigenvectors().col(1);
  if (axis.dot(p[0] - mean) > 0.0) axis = -axis;
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& point : p) {
    const double s = axis.dot(point - mean);
    low = std::min(low, s);
    high = std::max(high, s);
  }
  return Segment(mean + low * axis, mean + high * axis);
}

}  // namespace

std::optional<scene::Polyline> CrosswalkCentreLine(const scene::RawPolygon& crosswalk,
                                                   scene::DatasetId dataset) {
  std::vector<Eigen::Vector2d> p;
  p.reserve(crosswalk.polygon.size());
  for (const Eigen::Vector3d& point : crosswalk.polygon) p.emplace_back(point.x(), point.y());
  if (dataset == scene::DatasetId::kArgoverse2) {
    if (p.size() != 4) return std::nullopt;
    return QuadrilateralCentreLine(p, true);
  }
  if (p.size() < 3) return std::nullopt;
  if (p.size() == 4) {
    const double first_pair = (p[1] - p[0]).norm() + (p[3] - p[2]).norm();
    const double second_pair = (p[2] - p[1]).norm() + (p[0] - p[3]).norm();
    return QuadrilateralCentreLine(p, first_pair >= second_pair);
  }
  return PrincipalAxisCentreLine(p);
}

}  // namespace trajbench::homogenize
