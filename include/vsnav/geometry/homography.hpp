#pragma once

// The homography of a plane between two camera frames (THESIS §2, §2.1).
//
// Frames: a point X₁ of camera frame 1 is X₂ = R X₁ + t in camera frame 2; the plane is nᵀX₁ = d in
// frame 1 with n a unit vector pointing from camera 1 towards the plane and d > 0 its distance [m].
// Then X₂ = H X₁ on the plane, with H = R + t nᵀ/d, and normalized image points map as x₂ ∝ H x₁.
// In the robot's names H is `cam2_H_cam1`: it takes frame-1 coordinates to frame 2.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

namespace vsnav::geometry {

/// H = R + t nᵀ/d. Throws InputError for non-finite values, a non-unit n (to 1e-6) or d ≤ 0.
Eigen::Matrix3d homography_from_motion(const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
                                       const Eigen::Vector3d& n, double d);

/// The Euclidean homography from an estimate known up to scale and sign: H_N / σ₂(H_N), the sign chosen so
/// that det H > 0. (det(R + t nᵀ/d) = d₂/d, the ratio of the plane's distances from the two cameras, is
/// positive whenever the plane is in front of both.) Throws InputError for a non-finite or singular H_N
/// (σ₃/σ₁ < 1e-12).
Eigen::Matrix3d normalize_homography(const Eigen::Matrix3d& H_N);

/// The pixel homography G = K₂ H K₁⁻¹ of a normalized-coordinate homography H.
Eigen::Matrix3d pixel_homography(const Eigen::Matrix3d& K2, const Eigen::Matrix3d& H, const Eigen::Matrix3d& K1);

/// The normalized-coordinate homography H = K₂⁻¹ G K₁ of a pixel homography G.
Eigen::Matrix3d normalized_homography(const Eigen::Matrix3d& K2, const Eigen::Matrix3d& G, const Eigen::Matrix3d& K1);

/// The image of the point x₁ through H: x₂ = π(H (x₁, 1)), in whatever coordinates H works in (pixels
/// for G, normalized for H). Nothing when the image lies on the line at infinity.
std::optional<Eigen::Vector2d> transfer(const Eigen::Matrix3d& H, const Eigen::Vector2d& x1);

/// One solution (R, t/d, n) of H = R + (t/d) nᵀ.
struct HomographyDecomposition {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();        //!< rotation, frame 1 → frame 2
  Eigen::Vector3d t_over_d = Eigen::Vector3d::Zero();     //!< t/d [1] (translation over plane distance)
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();           //!< unit plane normal in frame 1
};

/// Every physically valid decomposition of a homography known up to scale and sign (it is normalized
/// first). The SVD construction (Faugeras; Ma, Soatto, Košecká & Sastry §5.3) gives four solutions in two
/// (R, t/d, n), (R, −t/d, −n) pairs; the visibility filter keeps those that put the plane in front of
/// camera 1: nᵀm > 0 for every reference ray m = (x, y, 1) given, or for the optical axis (n_z > 0)
/// when none is. Usually two solutions remain. For a pure rotation (σ₁ = σ₃) the normal cannot be
/// observed: the single solution has t/d = 0 and n = optical axis. Throws InputError as
/// normalize_homography does.
std::vector<HomographyDecomposition> decompose_homography(const Eigen::Matrix3d& H);
std::vector<HomographyDecomposition> decompose_homography(const Eigen::Matrix3d& H,
                                                          std::span<const Eigen::Vector2d> reference_points);

/// What the robot knows before it decomposes (THESIS §2): the camera moves parallel to the floor and the
/// poster hangs on a wall, so R is a rotation about the vertical and n is horizontal. For an exactly planar
/// motion both solutions that survive visibility meet those two priors (decompose_planar_homography shows
/// why), so the expected normal and, when odometry gives it, the direction of travel are what tell them
/// apart. The two solutions are then as far apart in n as in t/d; when they are close, either is close to
/// the truth.
struct DecompositionPriors {
  Eigen::Vector3d camera_up{0.0, -1.0, 0.0};       //!< vertical direction in frame 1 (a level camera: −y)
  Eigen::Vector3d expected_normal{0.0, 0.0, 1.0};  //!< plane normal expected in frame 1 (poster faced)
  std::optional<Eigen::Vector3d> expected_translation;  //!< direction of t in frame 2, e.g. from odometry
  double planarity_weight = 10.0;    //!< [1/rad] weight of the planar-motion residuals against angles
  double normal_weight = 1.0;        //!< [1] weight of the angle to the expected normal (a guess)
  double translation_weight = 10.0;  //!< [1] weight of the angle to the expected translation (a measurement)
};

/// The solution that best fits the priors: the smallest weighted sum of the planar-motion residuals
/// (‖R u − u‖ + |n·u| for the vertical u), the angle between n and the expected normal [rad] and, when
/// given, the angle between t/d and the expected translation [rad]. Throws InputError for no solutions.
HomographyDecomposition select_decomposition(std::span<const HomographyDecomposition> solutions,
                                             const DecompositionPriors& priors = {});

/// The planar-motion homography of THESIS §2.1: the camera turns by θ about its y axis and moves by
/// (t_x, 0, t_z); the plane is vertical, n = (n_x, 0, n_z).
struct PlanarHomographyMotion {
  double theta = 0.0;       //!< [rad] rotation about camera y (R = rotation_y(θ))
  double tx_over_d = 0.0;   //!< t_x/d [1]
  double tz_over_d = 0.0;   //!< t_z/d [1]
  double nx = 0.0;          //!< plane normal, x component
  double nz = 1.0;          //!< plane normal, z component (n_x² + n_z² = 1)
};

/// H = [[cosθ + t_x n_x/d, 0, sinθ + t_x n_z/d], [0, 1, 0], [−sinθ + t_z n_x/d, 0, cosθ + t_z n_z/d]].
/// Throws InputError for non-finite values or a normal that is not unit (to 1e-6).
Eigen::Matrix3d planar_homography(const PlanarHomographyMotion& motion);

/// True when H, known up to scale and sign, has the planar form: h12, h21, h23, h32 vanish relative to
/// |h22| (to `tolerance`). False for a non-finite H.
bool has_planar_form(const Eigen::Matrix3d& H, double tolerance = 1e-9);

/// The closed-form decomposition of a planar-form homography known up to scale and sign (it is divided by
/// h22, which is the scale for this form). With M = [[h11, h13], [h31, h33]] and R₂(θ) = [[c, s], [−s, c]],
/// M − R₂(θ) = (t/d) nᵀ has rank one, so det(M − R₂(θ)) = 0, i.e. A cosθ − B sinθ = det M + 1 with
/// A = h11 + h33, B = h31 − h13: θ = −atan2(B, A) ± acos((det M + 1)/√(A² + B²)). Each θ gives n from the
/// rank-one residual, signed so that n_z > 0 (the visibility filter of decompose_homography). Noise that
/// pushes the cosine past 1 is clamped (one solution). Throws InputError when H lacks the planar form (to
/// 1e-6) or is non-finite.
std::vector<PlanarHomographyMotion> decompose_planar_homography(const Eigen::Matrix3d& H);

}  // namespace vsnav::geometry
