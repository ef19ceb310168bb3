// Example 1: the homography of a poster between two camera poses, and the motion recovered from it.
//
// The robot's camera sees a poster on a wall 3 m ahead. The robot then drives 0.8 m forward and 0.3 m to
// the left while turning 15° to the left. The plane-induced homography H = R + t nᵀ/d (THESIS §2) is
// built from that motion, known only up to scale as an estimator would give it, decomposed, and the
// robot priors pick the true solution.

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <vsnav/geometry/angle.hpp>
#include <vsnav/geometry/homography.hpp>
#include <vsnav/geometry/se3.hpp>

int main() {
  namespace geo = vsnav::geometry;

  // Camera 1 (reference) and camera 2 (current) are level cameras: optical z forward, x right, y down.
  // Turning left by 15° is a turn about the camera's −y axis (up); the matrix that takes frame-1
  // coordinates into the turned frame 2 is then rotation_y(+15°).
  const double turn = geo::deg_to_rad(15.0);
  const Eigen::Matrix3d cam2_R_cam1 = geo::rotation_y(turn);
  // The camera centre moves by c = (−0.3 right, 0 down, 0.8 forward) in frame 1; t = −R c.
  const Eigen::Vector3d centre_motion(-0.3, 0.0, 0.8);
  const Eigen::Vector3d t = -cam2_R_cam1 * centre_motion;
  const Eigen::Vector3d n(0.0, 0.0, 1.0);  // the poster faces the reference camera
  const double d = 3.0;                    // [m] distance of the poster from camera 1

  const Eigen::Matrix3d H = geo::homography_from_motion(cam2_R_cam1, t, n, d);
  const Eigen::Matrix3d estimated = -4.2 * H;  // an estimator knows H only up to scale and sign

  std::cout << "planar-motion form: " << (geo::has_planar_form(estimated) ? "yes" : "no") << "\n";
  const auto solutions = geo::decompose_homography(estimated);
  std::cout << solutions.size() << " physically valid solutions\n";

  geo::DecompositionPriors priors;
  priors.expected_translation = t;  // the direction of travel, as odometry would report it
  const geo::HomographyDecomposition best = geo::select_decomposition(solutions, priors);

  const double recovered_turn = geo::theta_u(best.R).y();
  const Eigen::Vector3d recovered_centre_motion = -best.R.transpose() * best.t_over_d * d;
  std::cout << std::fixed << std::setprecision(6);
  std::cout << "turn:   " << geo::rad_to_deg(recovered_turn) << " deg (true 15)\n"
            << "motion: right " << recovered_centre_motion.x() << " m, forward " << recovered_centre_motion.z()
            << " m (true -0.3, 0.8)\n"
            << "normal: " << best.n.transpose() << " (true 0 0 1)\n";

  const bool recovered = std::abs(recovered_turn - turn) < 1e-9 && (recovered_centre_motion - centre_motion).norm() < 1e-9 &&
                         (best.n - n).norm() < 1e-9;
  std::cout << (recovered ? "recovered the motion" : "FAILED to recover the motion") << "\n";
  return recovered ? EXIT_SUCCESS : EXIT_FAILURE;
}
