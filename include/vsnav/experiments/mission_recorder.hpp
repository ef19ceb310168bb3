#pragma once

// A mission's outputs, made as it runs (`vsnav run`): the observer of run_mission turns each tick's
// TickReport and ground truth into the report module's records, streams trajectory.csv (and camera.mp4),
// keeps a metrics.json that says the run is unfinished (interrupted) up to date every checkpoint period, and
// at the end writes the final metrics.json, map.png/.svg (with where and when a person stood in the way),
// timeseries.png and report.html. Whatever stops the
// process, the folder holds every tick made and metrics.json says whether the run ended. Without an output
// folder it only keeps the records, for the metrics (`vsnav batch`).

#include <cstdint>
#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/experiments/mission.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/tick_report.hpp"
#include "vsnav/report/mission_metrics.hpp"
#include "vsnav/report/mission_record.hpp"
#include "vsnav/report/mission_video.hpp"
#include "vsnav/report/trajectory_csv.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/simulation.hpp"

namespace vsnav::experiments {

struct MissionOutputOptions {
  std::filesystem::path out_dir;  //!< where the files go (created); empty: no files, records only
  bool video = false;             //!< also camera.mp4 (needs out_dir)
};

/// The report module's view of one tick. The visual error is the RMS pixel distance of the tracked (or
/// virtual) corners to the reference corners `reference_px`; the target is `lost` when absent after it was
/// tracked (`seen_before`); the estimated pose is the odometry put in the world at the start pose.
report::MissionTick mission_tick(const navigation::TickReport& tick, const sim::GroundTruth& truth,
                                 const geometry::Pose2& world_T_start, const vision::Quad& reference_px,
                                 bool seen_before);

/// [m] the true gap from the robot's footprint to the nearest person walking; none without people.
std::optional<double> people_clearance(const sim::Scenario& scenario, const sim::GroundTruth& truth);

/// The snapshot of a tick for the map, in the world with the true pose: the B-spline (from the report's de Boor
/// points) of the obstacle being avoided, else of the one a collision is predicted with; and, while the target
/// is estimated, the goal where the virtual target puts it.
report::MissionSnapshot mission_snapshot(const navigation::TickReport& tick, const sim::GroundTruth& truth);

class MissionRecorder {
 public:
  /// [s] simulated time between two unfinished metrics.json: what a killed run can lose of its metrics.
  static constexpr double kCheckpointPeriod = 1.0;

  /// Opens trajectory.csv (and camera.mp4) in options.out_dir. `scenario` must outlive the recorder. Throws
  /// InputError when the folder cannot be made or a file written, or when the video cannot be encoded (before the
  /// mission starts).
  MissionRecorder(const sim::Scenario& scenario, const MissionOutputOptions& options);

  /// The seed and method that the unfinished metrics.json written while the run goes carry (0 and "" else).
  void name_run(std::uint64_t seed, const std::string& method);

  /// Records one tick (run_mission's observer); camera.mp4 shows `frame`'s image, the one the navigator saw;
  /// every simulated second (kCheckpointPeriod) an unfinished metrics.json.
  void observe(const navigation::TickReport& tick, const sim::GroundTruth& truth, const navigation::SensorFrame& frame);

  /// The metrics of the run that ended with `outcome`, with the shortest collision-free path for the robot's
  /// radius; with an output folder also writes metrics.json, the plots and report.html.
  report::MissionMetrics finish(const MissionOutcome& outcome, std::uint64_t seed, const std::string& method);

  /// For a run that cannot finish (an error in a later step): the metrics of the ticks so far, marked
  /// interrupted with `reason`, written to metrics.json with an output folder (the plots are not made).
  /// Nothing when no tick was made.
  std::optional<report::MissionMetrics> abandon(const std::string& reason);

  const std::vector<report::MissionTick>& ticks() const { return ticks_; }
  /// The people of the scenario's `person` faults who stood in the way so far, one entry per stay.
  const std::vector<report::PersonOnMap>& people() const { return people_; }
  /// Every file written so far.
  const std::vector<std::filesystem::path>& files() const { return files_; }

 private:
  void record_moving_tracks(const navigation::TickReport& tick, const sim::GroundTruth& truth);

  const sim::Scenario& scenario_;
  MissionOutputOptions options_;
  vision::Quad reference_px_{};
  std::vector<report::MissionTick> ticks_;
  std::vector<report::MissionSnapshot> snapshots_;
  std::vector<report::PersonOnMap> people_;
  std::vector<report::TrackPath> track_paths_;  // the moving tracks' paths, for the map
  double contact_approach_speed_ = 0.0;  // [m/s] of the first contact (sim::Contact), once there is one
  std::vector<std::optional<std::size_t>> person_stay_;  // per person of the faults: their entry in people_ while there
  bool seen_ = false;
  std::optional<report::TrajectoryCsvWriter> csv_;
  std::optional<report::MissionVideoWriter> video_;
  cv::Mat last_image_;  // the last camera image, for the video's ticks without one
  std::vector<std::filesystem::path> files_;
  double last_checkpoint_ = -1.0;  // [s] tick time of the last unfinished metrics.json; < 0: none yet
  std::uint64_t seed_ = 0;
  std::string method_;

  report::MissionMetrics metrics_so_far(const report::MissionVerdict& verdict, std::uint64_t seed,
                                        const std::string& method) const;
};

}  // namespace vsnav::experiments
