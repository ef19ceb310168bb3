#include "vsnav/geometry/homography.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::geometry {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using vsnav::testutil::property_cases;
using vsnav::testutil::random_rotation;
using vsnav::testutil::random_unit_vector;
using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

// A camera motion and a plane that both cameras see in front of them.
struct PlaneScene {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  Eigen::Vector3d n;
  double d;
};

// General 3-D motions; the plane crosses camera 1's optical axis in front of it (n_z ≥ 0.3) and stays at
// least 0.2 d in front of camera 2; t/d is not so small that the decomposition becomes ill-conditioned.
PlaneScene random_scene(Rng& rng) {
  while (true) {
    PlaneScene s;
    s.R = random_rotation(rng, deg_to_rad(60.0));
    s.n = random_unit_vector(rng);
    if (s.n.z() < 0.3) {
      continue;
    }
    s.d = uniform(rng, 0.5, 5.0);
    s.t = uniform(rng, 0.05, 1.0) * s.d * random_unit_vector(rng);
    const double d2 = s.d + (s.R * s.n).dot(s.t);
    if (d2 > 0.2 * s.d) {
      return s;
    }
  }
}

// A camera moving on the floor (rotation about its y axis, translation in x–z) towards a vertical poster.
PlaneScene random_planar_scene(Rng& rng) {
  while (true) {
    PlaneScene s;
    s.R = rotation_y(uniform(rng, -deg_to_rad(45.0), deg_to_rad(45.0)));
    const double normal_angle = uniform(rng, -deg_to_rad(60.0), deg_to_rad(60.0));
    s.n = {std::sin(normal_angle), 0.0, std::cos(normal_angle)};
    s.d = uniform(rng, 1.0, 8.0);
    const double heading = uniform(rng, -std::numbers::pi, std::numbers::pi);
    s.t = uniform(rng, 0.05, 0.8) * s.d * Eigen::Vector3d(std::sin(heading), 0.0, std::cos(heading));
    if (s.d + (s.R * s.n).dot(s.t) > 0.2 * s.d) {
      return s;
    }
  }
}

bool matches(const HomographyDecomposition& solution, const PlaneScene& scene, double tolerance) {
  return (solution.R - scene.R).norm() < tolerance && (solution.t_over_d - scene.t / scene.d).norm() < tolerance &&
         (solution.n - scene.n).norm() < tolerance;
}

double nonzero_scale(Rng& rng) {
  const double magnitude = std::exp(uniform(rng, std::log(0.1), std::log(10.0)));
  return uniform(rng, 0.0, 1.0) < 0.5 ? -magnitude : magnitude;
}

TEST(Homography, MiddleSingularValueOfAPlaneHomographyIsOne) {
  Rng rng(1);
  for (int i = 0; i < property_cases(); ++i) {
    const auto s = random_scene(rng);
    const Eigen::Matrix3d H = homography_from_motion(s.R, s.t, s.n, s.d);
    EXPECT_NEAR(Eigen::JacobiSVD<Eigen::Matrix3d>(H).singularValues()(1), 1.0, 1e-12);
  }
}

TEST(Homography, NormalizationUndoesAnyScaleAndSign) {
  Rng rng(2);
  for (int i = 0; i < property_cases(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const auto s = random_scene(rng);
    const Eigen::Matrix3d H = homography_from_motion(s.R, s.t, s.n, s.d);
    const Eigen::Matrix3d normalized = normalize_homography(nonzero_scale(rng) * H);
    EXPECT_LT((normalized - H).norm(), 1e-12 * H.norm());
    EXPECT_GT(normalized.determinant(), 0.0);
  }
}

TEST(Homography, DecompositionRecoversTheMotionAndPlane) {
  Rng rng(3);
  for (int i = 0; i < property_cases(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const auto s = random_scene(rng);
    const Eigen::Matrix3d H = homography_from_motion(s.R, s.t, s.n, s.d);
    const auto solutions = decompose_homography(nonzero_scale(rng) * H);
    ASSERT_FALSE(solutions.empty());
    EXPECT_LE(solutions.size(), 2u);
    EXPECT_TRUE(std::any_of(solutions.begin(), solutions.end(),
                            [&](const auto& solution) { return matches(solution, s, 1e-9); }));
    for (const auto& solution : solutions) {
      // Every solution is a rigid motion that explains H exactly and sees the plane in front.
      EXPECT_LT((solution.R.transpose() * solution.R - Eigen::Matrix3d::Identity()).norm(), 1e-9);
      EXPECT_NEAR(solution.R.determinant(), 1.0, 1e-9);
      EXPECT_NEAR(solution.n.norm(), 1.0, 1e-12);
      EXPECT_GT(solution.n.z(), 0.0);
      EXPECT_LT((solution.R + solution.t_over_d * solution.n.transpose() - H).norm(), 1e-9);
    }
  }
}

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(Homography, RobotPriorsWithOdometrySelectTheTrueSolution) {
  Rng rng(4);
  const double odometry_error = deg_to_rad(3.0);
  int decided = 0;
  for (int i = 0; i < property_cases(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const auto s = random_planar_scene(rng);
    const auto solutions = decompose_homography(homography_from_motion(s.R, s.t, s.n, s.d));
    double separation = std::numbers::pi;  // between the true and the other solution's t/d
    for (const auto& solution : solutions) {
      if (!matches(solution, s, 1e-9)) {
        separation = std::min(separation, angle_between(solution.t_over_d, s.t));
      }
    }
    DecompositionPriors priors;
    priors.expected_translation = rotation_y(uniform(rng, -odometry_error, odometry_error)) * s.t;
    const HomographyDecomposition selected = select_decomposition(solutions, priors);
    if (separation > 3.0 * odometry_error) {
      ++decided;
      EXPECT_TRUE(matches(selected, s, 1e-9)) << "separation " << separation;
    } else {
      // Too close for odometry to tell apart: whichever is chosen is that close to the truth.
      EXPECT_LE(angle_between(selected.n, s.n), separation + 1e-9);
    }
  }
  EXPECT_GT(decided, property_cases() * 8 / 10);  // most random scenes are decidable
}

TEST(Homography, BothSurvivingSolutionsOfAPlanarMotionMeetThePlanarPriors) {
  // Why the expected normal or translation is needed: the planar priors alone cannot choose.
  Rng rng(5);
  for (int i = 0; i < 100; ++i) {
    const auto s = random_planar_scene(rng);
    for (const auto& solution : decompose_homography(homography_from_motion(s.R, s.t, s.n, s.d))) {
      EXPECT_NEAR(std::abs(solution.n.y()), 0.0, 1e-9);
      EXPECT_LT((solution.R * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY()).norm(), 1e-9);
    }
  }
}

TEST(Homography, AgreesWithOpenCvDecomposition) {
  Rng rng(6);
  for (int i = 0; i < property_cases(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const auto s = random_scene(rng);
    const Eigen::Matrix3d H = homography_from_motion(s.R, s.t, s.n, s.d);
    cv::Mat cv_H;
    cv::eigen2cv(H, cv_H);
    std::vector<cv::Mat> rotations, translations, normals;
    cv::decomposeHomographyMat(cv_H, cv::Mat::eye(3, 3, CV_64F), rotations, translations, normals);
    for (const auto& ours : decompose_homography(H)) {
      bool found = false;
      for (std::size_t k = 0; k < rotations.size(); ++k) {
        Eigen::Matrix3d R;
        Eigen::Vector3d t;
        Eigen::Vector3d n;
        cv::cv2eigen(rotations[k], R);
        cv::cv2eigen(translations[k], t);
        cv::cv2eigen(normals[k], n);
        found = found || ((R - ours.R).norm() < 1e-6 && (t - ours.t_over_d).norm() < 1e-6 && (n - ours.n).norm() < 1e-6);
      }
      EXPECT_TRUE(found) << "solution not among OpenCV's " << rotations.size();
    }
  }
}

TEST(Homography, ReferencePointsDecideVisibility) {
  // The poster is seen to the right of the optical axis, with its normal turned away from the axis: the
  // optical-axis rule and the reference-point rule both keep the true solution, and every kept solution
  // puts all reference points in front.
  Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    const auto s = random_scene(rng);
    const Eigen::Matrix3d H = homography_from_motion(s.R, s.t, s.n, s.d);
    std::vector<Eigen::Vector2d> corners;
    while (corners.size() < 4) {
      const Eigen::Vector2d m(uniform(rng, -0.5, 0.5), uniform(rng, -0.4, 0.4));
      if (s.n.dot(m.homogeneous()) > 0.0) {
        corners.push_back(m);
      }
    }
    const auto solutions = decompose_homography(H, corners);
    EXPECT_TRUE(std::any_of(solutions.begin(), solutions.end(), [&](const auto& x) { return matches(x, s, 1e-9); }));
    for (const auto& solution : solutions) {
      for (const auto& m : corners) {
        EXPECT_GT(solution.n.dot(m.homogeneous()), 0.0);
      }
    }
  }
}

TEST(Homography, PureRotationHasOneSolutionWithoutTranslation) {
  const Eigen::Matrix3d R = rotation_about(Eigen::Vector3d(0.2, 1.0, -0.1), 0.4);
  const auto solutions = decompose_homography(-3.0 * R);
  ASSERT_EQ(solutions.size(), 1u);
  EXPECT_LT((solutions[0].R - R).norm(), 1e-12);
  EXPECT_LT(solutions[0].t_over_d.norm(), 1e-12);
}

TEST(Homography, TransferMapsPlanePointsBetweenImages) {
  Rng rng(8);
  for (int i = 0; i < 200; ++i) {
    const auto s = random_scene(rng);
    const Eigen::Matrix3d H = homography_from_motion(s.R, s.t, s.n, s.d);
    // A point of the plane seen along the ray m in camera 1.
    Eigen::Vector2d m;
    do {
      m = {uniform(rng, -0.6, 0.6), uniform(rng, -0.5, 0.5)};
    } while (s.n.dot(m.homogeneous()) < 0.1);
    const Eigen::Vector3d X1 = s.d / s.n.dot(m.homogeneous()) * m.homogeneous();
    const Eigen::Vector3d X2 = s.R * X1 + s.t;
    const auto x2 = transfer(2.5 * H, m);
    ASSERT_TRUE(x2.has_value());
    EXPECT_LT((*x2 - X2.hnormalized()).norm(), 1e-9 * (1.0 + X2.hnormalized().norm()));
  }
}

TEST(Homography, PixelHomographyRoundTripsThroughIntrinsics) {
  Eigen::Matrix3d K1;
  K1 << 550.0, 0.5, 320.0, 0.0, 545.0, 240.0, 0.0, 0.0, 1.0;
  Eigen::Matrix3d K2;
  K2 << 600.0, 0.0, 310.0, 0.0, 600.0, 250.0, 0.0, 0.0, 1.0;
  Rng rng(9);
  const auto s = random_scene(rng);
  const Eigen::Matrix3d H = homography_from_motion(s.R, s.t, s.n, s.d);
  const Eigen::Matrix3d G = pixel_homography(K2, H, K1);
  EXPECT_LT((normalized_homography(K2, G, K1) - H).norm(), 1e-12);
  const Eigen::Vector2d x1(0.1, -0.05);
  const Eigen::Vector2d pixel1 = (K1 * x1.homogeneous()).hnormalized();
  const Eigen::Vector2d expected = (K2 * transfer(H, x1)->homogeneous()).hnormalized();
  EXPECT_LT((*transfer(G, pixel1) - expected).norm(), 1e-9);
}

TEST(Homography, PlanarFormRoundTrip) {
  Rng rng(10);
  for (int i = 0; i < property_cases(); ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const auto s = random_planar_scene(rng);
    const PlanarHomographyMotion motion{std::atan2(s.R(0, 2), s.R(0, 0)), s.t.x() / s.d, s.t.z() / s.d, s.n.x(),
                                        s.n.z()};
    const Eigen::Matrix3d H = planar_homography(motion);
    ASSERT_LT((H - homography_from_motion(s.R, s.t, s.n, s.d)).norm(), 1e-12);
    ASSERT_TRUE(has_planar_form(nonzero_scale(rng) * H));
    const auto motions = decompose_planar_homography(nonzero_scale(rng) * H);
    ASSERT_FALSE(motions.empty());
    const bool recovered = std::any_of(motions.begin(), motions.end(), [&](const PlanarHomographyMotion& m) {
      return std::abs(angle_difference(m.theta, motion.theta)) < 1e-9 &&
             std::abs(m.tx_over_d - motion.tx_over_d) < 1e-9 && std::abs(m.tz_over_d - motion.tz_over_d) < 1e-9 &&
             std::abs(m.nx - motion.nx) < 1e-9 && std::abs(m.nz - motion.nz) < 1e-9;
    });
    EXPECT_TRUE(recovered);
    // The closed form finds exactly the general decomposition's solutions.
    const auto general = decompose_homography(H);
    EXPECT_EQ(general.size(), motions.size());
    for (const auto& m : motions) {
      EXPECT_LT((planar_homography(m) - H).norm(), 1e-9);
      EXPECT_TRUE(std::any_of(general.begin(), general.end(), [&](const HomographyDecomposition& g) {
        return (g.R - rotation_y(m.theta)).norm() < 1e-8 && (g.n - Eigen::Vector3d(m.nx, 0.0, m.nz)).norm() < 1e-8;
      }));
    }
  }
}

TEST(Homography, GeneralMotionLacksThePlanarForm) {
  Rng rng(11);
  for (int i = 0; i < 100; ++i) {
    const auto s = random_scene(rng);
    EXPECT_FALSE(has_planar_form(homography_from_motion(s.R, s.t, s.n, s.d)));
  }
  EXPECT_FALSE(has_planar_form(Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN())));
}

TEST(Homography, NonFiniteMatrixIsAnInputError) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  H(0, 2) = std::numeric_limits<double>::infinity();
  EXPECT_THAT([&] { decompose_homography(H); }, ThrowsMessage<InputError>(HasSubstr("non-finite")));
  EXPECT_THAT([&] { normalize_homography(H); }, ThrowsMessage<InputError>(HasSubstr("homography")));
}

TEST(Homography, SingularMatrixIsAnInputError) {
  Eigen::Matrix3d H;
  H << 1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0;
  EXPECT_THAT([&] { decompose_homography(H); }, ThrowsMessage<InputError>(HasSubstr("singular")));
}

TEST(Homography, MotionWithBadPlaneIsAnInputError) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  EXPECT_THAT([&] { homography_from_motion(I, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 2), 1.0); },
              ThrowsMessage<InputError>(HasSubstr("unit vector")));
  EXPECT_THAT([&] { homography_from_motion(I, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.0); },
              ThrowsMessage<InputError>(HasSubstr("d must be > 0")));
}

TEST(Homography, NonPlanarMatrixIsRejectedByThePlanarDecomposition) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  H(0, 1) = 0.1;
  EXPECT_THAT([&] { decompose_planar_homography(H); }, ThrowsMessage<InputError>(HasSubstr("planar-motion form")));
}

TEST(Homography, SelectionNeedsSolutions) {
  EXPECT_THAT([&] { select_decomposition({}); }, ThrowsMessage<InputError>(HasSubstr("no homography decomposition")));
}

}  // namespace
}  // namespace vsnav::geometry
