motion: odometry
robot: {radius: 0.25}
servo: {law: goal-reaching, features: perspective}
heading: {gain: 0.5, termination_threshold: 0.02}
avoidance: {enabled: true, method: path-following, d0: 0.6, d_plus: 1.1, switching: smooth, release_step: 0.02, linear_velocity: 0.2, envelope_gain: 4.0, deactivation: escape, line_gain: 1.0, blocked_timeout: 4.0, margin_slide_band: 0.03}
safety: {laser_timeout: 0.35, prediction_margin: 0.1, emergency_time: 0.8, prediction: {horizon: 4.0, control_period: 0.1, contact_tolerance: 0.001}}
memory: {loss_handling: true, model: unknown-plane, initial_plane_distance: 2.0, min_baseline: 0.4, max_baseline: 2.0, goal_filter_gain: 0.1}
behavior: {search_timeout: 30, lost_timeout: 60}
search: {turn_rate: 0.3}
tracker: {detector: {features: orb, min_inliers: 15}}
--set
avoidance.d0=0.7
servo.law=pbvs
memory.model=known-target
