#include "vsnav/vision/homography_accuracy.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

double transfer_distance(const Eigen::Matrix3d& estimate, const Eigen::Matrix3d& truth, const Eigen::Vector2d& p) {
  const Eigen::Vector3d a = estimate * p.homogeneous();
  const Eigen::Vector3d b = truth * p.homogeneous();
  if (std::abs(a.z()) < 1e-12 || std::abs(b.z()) < 1e-12) {
    return std::numeric_limits<double>::infinity();
  }
  return (a.hnormalized() - b.hnormalized()).norm();
}

bool inside(const Eigen::Matrix3d& H, const Eigen::Vector2d& p, cv::Size size) {
  const Eigen::Vector3d q = H * p.homogeneous();
  if (!(q.z() > 0.0)) {
    return false;
  }
  const Eigen::Vector2d x = q.hnormalized();
  return x.x() >= 0.0 && x.y() >= 0.0 && x.x() <= size.width - 1.0 && x.y() <= size.height - 1.0;
}

bool is_storage_file(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension == ".xml" || extension == ".yml" || extension == ".yaml" || extension == ".json";
}

std::optional<Eigen::Matrix3d> first_3x3_matrix(const cv::FileNode& node) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    cv::Mat m;
    try {
      *it >> m;
    } catch (const cv::Exception&) {
      continue;  // not a matrix
    }
    if (m.rows == 3 && m.cols == 3 && m.channels() == 1) {
      m.convertTo(m, CV_64F);
      Eigen::Matrix3d H;
      cv::cv2eigen(m, H);
      return H;
    }
  }
  return std::nullopt;
}

}  // namespace

HomographyAccuracy homography_accuracy(const Eigen::Matrix3d& cur_H_ref, const Eigen::Matrix3d& true_cur_H_ref,
                                       cv::Size ref_size, cv::Size cur_size, int grid_step_px) {
  if (ref_size.width < 1 || ref_size.height < 1 || cur_size.width < 1 || cur_size.height < 1) {
    throw InputError("homography accuracy: the image sizes must be positive");
  }
  if (grid_step_px < 1) {
    throw InputError("homography accuracy: the grid step must be ≥ 1 px (got " + std::to_string(grid_step_px) + ")");
  }
  HomographyAccuracy accuracy;
  const double w = ref_size.width - 1.0;
  const double h = ref_size.height - 1.0;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0), Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)}) {
    const double e = transfer_distance(cur_H_ref, true_cur_H_ref, c);
    accuracy.corner_mean_px += 0.25 * e;
    accuracy.corner_max_px = std::max(accuracy.corner_max_px, e);
    if (inside(true_cur_H_ref, c, cur_size)) {
      ++accuracy.corners_inside;
      accuracy.inside_corner_mean_px += e;
    }
  }
  if (accuracy.corners_inside > 0) {
    accuracy.inside_corner_mean_px /= accuracy.corners_inside;
  }
  double sum = 0.0;
  for (int y = 0; y < ref_size.height; y += grid_step_px) {
    for (int x = 0; x < ref_size.width; x += grid_step_px) {
      const Eigen::Vector2d p(x, y);
      if (!inside(true_cur_H_ref, p, cur_size)) {
        continue;
      }
      const double e = transfer_distance(cur_H_ref, true_cur_H_ref, p);
      sum += e;
      accuracy.overlap_max_px = std::max(accuracy.overlap_max_px, e);
      ++accuracy.overlap_samples;
    }
  }
  accuracy.overlap_mean_px = accuracy.overlap_samples > 0 ? sum / accuracy.overlap_samples : 0.0;
  return accuracy;
}

Eigen::Matrix3d load_homography(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("homography file '" + path + "' does not exist or is not a file");
  }
  std::optional<Eigen::Matrix3d> H;
  if (is_storage_file(path)) {
    try {
      const cv::FileStorage storage(path, cv::FileStorage::READ);
      if (storage.isOpened()) {
        H = first_3x3_matrix(storage.root());
      }
    } catch (const cv::Exception&) {
      H.reset();  // reported below as unreadable
    }
  } else {
    std::ifstream in(path);
    std::vector<double> values;
    double v = 0.0;
    while (values.size() < 10 && in >> v) {
      values.push_back(v);
    }
    // Exactly nine numbers and nothing after them.
    in.clear();
    in >> std::ws;
    if (values.size() == 9 && in.eof()) {
      H = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(values.data());
    }
  }
  if (!H || !H->allFinite() || std::abs(H->determinant()) < 1e-15) {
    throw InputError("homography file '" + path +
                     "' holds no invertible 3×3 matrix (expected an OpenCV .xml/.yml matrix or nine numbers)");
  }
  return *H;
}

}  // namespace vsnav::vision
