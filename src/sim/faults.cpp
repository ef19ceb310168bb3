#include "vsnav/sim/faults.hpp"

#include <algorithm>
#include <cmath>

#include "fault_fields.hpp"
#include "vsnav/error.hpp"
#include "vsnav/parameter_checks.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/simulation.hpp"

namespace vsnav::sim {

namespace {

const detail::Range kTime{0.0, 1e6, false, false, "s"};
const detail::Range kRate{0.0, 1.0, true, false, ""};

// The items of a fault entry: a single map is one item, a list is several.
std::vector<detail::Field> entries(const detail::Field& field) {
  if (field.node().IsMap()) {
    return {field};
  }
  return field.items();
}

FaultInterval read_interval(const detail::Field& field) {
  FaultInterval when;
  when.start_s = detail::number_or(field, "start_s", when.start_s, kTime);
  if (const auto end = field.find("end_s")) {
    when.end_s = end->number(kTime);
    if (when.end_s <= when.start_s) {
      throw ConfigError(end->path(), "must be > start_s (" + format_number(when.start_s) + " s)");
    }
  }
  return when;
}

template <typename Fault, typename ReadExtra>
std::vector<Fault> read_list(const detail::Field& faults, std::string_view key,
                             std::initializer_list<std::string_view> keys, ReadExtra read_extra) {
  std::vector<Fault> list;
  if (const auto field = faults.find(key)) {
    for (const detail::Field& item : entries(*field)) {
      item.expect_map(keys);
      Fault fault;
      read_extra(item, fault);
      list.push_back(fault);
    }
  }
  return list;
}

void write_interval(YAML::Emitter& out, const FaultInterval& when) {
  out << YAML::Key << "start_s" << YAML::Value << when.start_s;
  if (std::isfinite(when.end_s)) {
    out << YAML::Key << "end_s" << YAML::Value << when.end_s;
  }
}

template <typename Fault, typename WriteExtra>
void write_list(YAML::Emitter& out, std::string_view key, const std::vector<Fault>& list, WriteExtra write_extra) {
  if (list.empty()) {
    return;
  }
  out << YAML::Key << std::string(key) << YAML::Value << YAML::BeginSeq;
  for (const Fault& fault : list) {
    out << YAML::Flow << YAML::BeginMap;
    write_extra(fault);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

template <typename Fault>
bool any_active(const std::vector<Fault>& list, double t) {
  return std::any_of(list.begin(), list.end(), [t](const Fault& fault) { return fault.when.contains(t); });
}

}  // namespace

bool FaultsConfig::empty() const { return names().empty(); }

std::vector<std::string> FaultsConfig::names() const {
  std::vector<std::string> out;
  const auto add = [&out](bool present, const char* name) {
    if (present) {
      out.emplace_back(name);
    }
  };
  add(!camera_blackout.empty(), "camera_blackout");
  add(!frame_drops.empty(), "frame_drops");
  add(!laser_dropout.empty(), "laser_dropout");
  add(!laser_stale.empty(), "laser_stale");
  add(!laser_frozen.empty(), "laser_frozen");
  add(!spurious_returns.empty(), "spurious_returns");
  add(!odometry_slip.empty(), "odometry_slip");
  add(!odometry_drift.empty(), "odometry_drift");
  add(!person.empty(), "person");
  return out;
}

namespace detail {

FaultsConfig read_faults(const Field& field) {
  field.expect_map({"camera_blackout", "frame_drops", "laser_dropout", "laser_stale", "laser_frozen",
                    "spurious_returns", "odometry_slip", "odometry_drift", "person"});
  FaultsConfig faults;
  faults.camera_blackout = read_list<CameraBlackout>(field, "camera_blackout", {"start_s", "end_s"},
                                                     [](const Field& f, CameraBlackout& x) { x.when = read_interval(f); });
  faults.frame_drops = read_list<FrameDrops>(field, "frame_drops", {"start_s", "end_s", "rate"},
                                             [](const Field& f, FrameDrops& x) {
                                               x.when = read_interval(f);
                                               x.rate = number_or(f, "rate", x.rate, kRate);
                                             });
  faults.laser_dropout = read_list<LaserDropout>(field, "laser_dropout", {"start_s", "end_s"},
                                                 [](const Field& f, LaserDropout& x) { x.when = read_interval(f); });
  faults.laser_stale = read_list<LaserStale>(field, "laser_stale", {"start_s", "end_s"},
                                             [](const Field& f, LaserStale& x) { x.when = read_interval(f); });
  faults.laser_frozen = read_list<LaserFrozen>(field, "laser_frozen", {"start_s", "end_s"},
                                               [](const Field& f, LaserFrozen& x) { x.when = read_interval(f); });
  faults.spurious_returns = read_list<SpuriousReturns>(
      field, "spurious_returns", {"start_s", "end_s", "rate", "max_range"}, [](const Field& f, SpuriousReturns& x) {
        x.when = read_interval(f);
        x.rate = number_or(f, "rate", x.rate, kRate);
        x.max_range = number_or(f, "max_range", x.max_range, {0.0, 1000.0, true, false, "m"});
      });
  faults.odometry_slip = read_list<OdometrySlip>(
      field, "odometry_slip", {"at_s", "x", "y", "heading_deg"}, [](const Field& f, OdometrySlip& x) {
        x.at_s = f.get("at_s").number({0.0, 1e6, true, false, "s"});  // after the first reading
        x.jump = {number_or(f, "x", 0.0, {-10.0, 10.0, false, false, "m"}),
                  number_or(f, "y", 0.0, {-10.0, 10.0, false, false, "m"}),
                  degrees_or(f, "heading_deg", 0.0, {-180.0, 180.0, false, false, "deg"})};
      });
  faults.odometry_drift = read_list<OdometryDrift>(
      field, "odometry_drift", {"start_s", "end_s", "yaw_rate_deg_s", "speed_scale"},
      [](const Field& f, OdometryDrift& x) {
        x.when = read_interval(f);
        x.yaw_rate = degrees_or(f, "yaw_rate_deg_s", x.yaw_rate, {-90.0, 90.0, false, false, "deg/s"});
        x.speed_scale = number_or(f, "speed_scale", x.speed_scale, {-0.9, 0.9, true, true, ""});
      });
  faults.person = read_list<PersonAppears>(
      field, "person", {"at_s", "leave_s", "distance", "radius", "height"}, [](const Field& f, PersonAppears& x) {
        x.at_s = f.get("at_s").number(kTime);
        if (const auto leave = f.find("leave_s")) {
          x.leave_s = leave->number(kTime);
          if (*x.leave_s <= x.at_s) {
            throw ConfigError(leave->path(), "must be > at_s (" + format_number(x.at_s) + " s)");
          }
        }
        x.radius = number_or(f, "radius", x.radius, {0.0, 2.0, true, false, "m"});
        x.height = number_or(f, "height", x.height, {0.0, 10.0, true, false, "m"});
        x.distance = number_or(f, "distance", x.distance, {0.0, 100.0, true, false, "m"});
      });
  return faults;
}

void write_faults(YAML::Emitter& out, const FaultsConfig& faults) {
  out << YAML::BeginMap;
  write_list(out, "camera_blackout", faults.camera_blackout, [&](const CameraBlackout& x) { write_interval(out, x.when); });
  write_list(out, "frame_drops", faults.frame_drops, [&](const FrameDrops& x) {
    write_interval(out, x.when);
    out << YAML::Key << "rate" << YAML::Value << x.rate;
  });
  write_list(out, "laser_dropout", faults.laser_dropout, [&](const LaserDropout& x) { write_interval(out, x.when); });
  write_list(out, "laser_stale", faults.laser_stale, [&](const LaserStale& x) { write_interval(out, x.when); });
  write_list(out, "laser_frozen", faults.laser_frozen, [&](const LaserFrozen& x) { write_interval(out, x.when); });
  write_list(out, "spurious_returns", faults.spurious_returns, [&](const SpuriousReturns& x) {
    write_interval(out, x.when);
    out << YAML::Key << "rate" << YAML::Value << x.rate << YAML::Key << "max_range" << YAML::Value << x.max_range;
  });
  write_list(out, "odometry_slip", faults.odometry_slip, [&](const OdometrySlip& x) {
    out << YAML::Key << "at_s" << YAML::Value << x.at_s << YAML::Key << "x" << YAML::Value << x.jump.x << YAML::Key
        << "y" << YAML::Value << x.jump.y << YAML::Key << "heading_deg" << YAML::Value
        << geometry::rad_to_deg(x.jump.theta);
  });
  write_list(out, "odometry_drift", faults.odometry_drift, [&](const OdometryDrift& x) {
    write_interval(out, x.when);
    out << YAML::Key << "yaw_rate_deg_s" << YAML::Value << geometry::rad_to_deg(x.yaw_rate) << YAML::Key
        << "speed_scale" << YAML::Value << x.speed_scale;
  });
  write_list(out, "person", faults.person, [&](const PersonAppears& x) {
    out << YAML::Key << "at_s" << YAML::Value << x.at_s;
    if (x.leave_s) {
      out << YAML::Key << "leave_s" << YAML::Value << *x.leave_s;
    }
    out << YAML::Key << "distance" << YAML::Value << x.distance << YAML::Key << "radius" << YAML::Value << x.radius
        << YAML::Key << "height" << YAML::Value << x.height;
  });
  out << YAML::EndMap;
}

}  // namespace detail

SensorFaults::SensorFaults(FaultsConfig config, const LaserConfig& laser, std::uint64_t seed)
    : config_(std::move(config)), laser_range_min_(laser.range_min), rng_(seed) {}

void SensorFaults::apply(SimulatedReadings& readings) {
  apply_to_camera(readings);
  apply_to_laser(readings);
  if (readings.odometry) {
    apply_to_odometry(*readings.odometry);
  }
}

void SensorFaults::apply_to_camera(SimulatedReadings& readings) {
  if (!readings.image_stamp) {
    return;
  }
  const double t = *readings.image_stamp;
  for (const FrameDrops& drops : config_.frame_drops) {
    // One draw per frame and fault whether or not it acts, so that the stream does not depend on the interval.
    const bool dropped = std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < drops.rate;
    if (drops.when.contains(t) && dropped) {
      readings.image.reset();
      readings.right_image.reset();
      readings.image_stamp.reset();
      return;
    }
  }
  if (any_active(config_.camera_blackout, t)) {
    // A fresh black frame: the simulator's buffer may still be held by whoever read the last one.
    for (std::optional<cv::Mat>* image : {&readings.image, &readings.right_image}) {
      if (*image) {
        **image = cv::Mat::zeros((*image)->size(), (*image)->type());
      }
    }
  }
}

void SensorFaults::apply_to_laser(SimulatedReadings& readings) {
  if (!readings.scan) {
    return;
  }
  const double t = readings.scan->stamp;
  if (any_active(config_.laser_dropout, t)) {
    readings.scan.reset();
    return;
  }
  if (any_active(config_.laser_stale, t)) {
    if (last_good_scan_) {
      readings.scan = last_good_scan_;  // the old scan, old stamp and all
    } else {
      readings.scan.reset();  // a driver that never published has nothing to repeat
    }
    return;
  }
  if (any_active(config_.laser_frozen, t)) {
    if (last_good_scan_) {
      readings.scan->ranges = last_good_scan_->ranges;  // the old ranges under the new stamp
    } else {
      last_good_scan_ = readings.scan;  // hung on its first scan: the one it repeats
    }
    return;
  }
  for (const SpuriousReturns& phantoms : config_.spurious_returns) {
    if (!phantoms.when.contains(t)) {
      continue;
    }
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (float& range : readings.scan->ranges) {
      const double draw = unit(rng_);
      const double position = unit(rng_);
      if (draw < phantoms.rate) {
        // In front of what the beam really hits: a laser sees dust, not through walls.
        const double far_end = std::isfinite(range) && range > 0.0
                                   ? std::min(static_cast<double>(range), phantoms.max_range)
                                   : phantoms.max_range;
        range = static_cast<float>(laser_range_min_ + position * std::max(0.0, far_end - laser_range_min_));
      }
    }
  }
  last_good_scan_ = readings.scan;
}

void SensorFaults::apply_to_odometry(OdometryReading& reading) {
  if (!last_true_odometry_) {
    // The first reading: the faulty odometry starts where the true one does.
    odom_T_robot_reported_ = reading.odom_T_robot;
  } else {
    const double from = last_true_odometry_->stamp;
    const double dt = reading.stamp - from;
    geometry::Pose2 step = last_true_odometry_->odom_T_robot.inverse() * reading.odom_T_robot;
    for (const OdometryDrift& drift : config_.odometry_drift) {
      if (drift.when.contains(reading.stamp)) {
        step = {step.x * (1.0 + drift.speed_scale), step.y * (1.0 + drift.speed_scale),
                geometry::wrap_angle(step.theta + drift.yaw_rate * dt)};
      }
    }
    odom_T_robot_reported_ = odom_T_robot_reported_ * step;
    for (const OdometrySlip& slip : config_.odometry_slip) {
      if (slip.at_s > from && slip.at_s <= reading.stamp) {
        odom_T_robot_reported_ = odom_T_robot_reported_ * slip.jump;
      }
    }
  }
  last_true_odometry_ = reading;
  for (const OdometryDrift& drift : config_.odometry_drift) {
    if (drift.when.contains(reading.stamp)) {
      reading.velocity.linear *= 1.0 + drift.speed_scale;
      reading.velocity.angular += drift.yaw_rate;
    }
  }
  reading.odom_T_robot = odom_T_robot_reported_;
}

}  // namespace vsnav::sim
