#include "vsnav/sim/people_scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "random_draws.hpp"
#include "vsnav/error.hpp"
#include "vsnav/sim/scenario_generator.hpp"

namespace vsnav::sim {

namespace {

using detail::Rng;
using detail::uniform;
using detail::uniform_int;

// The straight way from the start to the goal: the point `along` [m] of it from the start, `aside` [m] to its left.
struct StraightWay {
  Eigen::Vector2d start;
  Eigen::Vector2d direction;  // unit, towards the goal
  double length;              // [m]

  Eigen::Vector2d at(double along, double aside = 0.0) const {
    const Eigen::Vector2d left(-direction.y(), direction.x());
    return start + along * direction + aside * left;
  }
};

double either_side(Rng& rng) { return uniform(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0; }

// A person crossing the way `off` [m] or more from the start and the goal, from one side to the other, on the way
// when the robot gets there (give or take 2 s); three times in ten it stops there 1–4 s. Nothing on a way too short.
std::optional<Walker> across(Rng& rng, const StraightWay& way, double off, double speed, double robot_speed) {
  if (way.length < 2.0 * off) {
    return std::nullopt;
  }
  Walker walker;
  walker.speed = speed;
  const double along = uniform(rng, off, way.length - off);
  const double side = either_side(rng);
  const double reach = uniform(rng, 1.5, 3.0);  // [m] from the way to each end
  walker.path = {way.at(along, side * reach), way.at(along), way.at(along, -side * reach)};
  const double stop = uniform(rng, 0.0, 1.0) < 0.3 ? uniform(rng, 1.0, 4.0) : 0.0;
  walker.pause_s = {0.0, stop, 0.0};
  walker.start_s = std::max(0.0, along / robot_speed - reach / speed + uniform(rng, -2.0, 2.0));
  return walker;
}

// A person coming towards the robot along the way, up to 0.4 m aside, from near the goal, `off` [m] or more from it,
// then turning off the way 1.5–2.5 m to one side, `off` or more from the start. Nothing on a way too short for a
// walk of 1 m.
std::optional<Walker> towards(Rng& rng, const StraightWay& way, double off, double speed) {
  const double from = way.length - off - uniform(rng, 0.0, 1.0);
  if (from - off < 1.0) {
    return std::nullopt;
  }
  Walker walker;
  walker.speed = speed;
  const double to = uniform(rng, off, from - 1.0);  // where it turns off: short of the obstacle across the way, or not
  const double aside = uniform(rng, -0.4, 0.4);
  walker.path = {way.at(from, aside), way.at(to, aside), way.at(to, aside + either_side(rng) * uniform(rng, 1.5, 2.5))};
  walker.start_s = uniform(rng, 0.0, 4.0);
  return walker;
}

// A person walking the robot's way 0.7–1.2 m to one side, overtaking it from behind or ahead of it, to beside the
// goal, `off` [m] or more from the start and the goal. Nothing on a way too short for a walk of 1 m.
std::optional<Walker> alongside(Rng& rng, const StraightWay& way, double off, double speed) {
  const double aside = uniform(rng, 0.7, 1.2);
  const double beside = std::sqrt(std::max(0.0, off * off - aside * aside));  // [m] along: off from a point on the way
  const double from = uniform(rng, 0.0, 1.0) < 0.5 ? -beside - uniform(rng, 0.0, 1.5) : beside + uniform(rng, 0.0, 1.0);
  const double to = way.length - beside - uniform(rng, 0.0, 1.0);
  if (to - from < 1.0) {
    return std::nullopt;
  }
  Walker walker;
  walker.speed = speed;
  const double side = either_side(rng) * aside;
  walker.path = {way.at(from, side), way.at(to, side)};
  walker.start_s = uniform(rng, 0.0, 3.0);
  return walker;
}

// Whether every waypoint of `walker` keeps `keep_off` from the start and the goal, beyond the two bodies' radii.
bool keeps_off(const Walker& walker, const Scenario& scenario, double keep_off) {
  return std::all_of(walker.path.begin(), walker.path.end(), [&](const Eigen::Vector2d& point) {
    const double bodies = walker.radius + scenario.robot.radius + keep_off;
    return (point - scenario.robot.start.translation()).norm() >= bodies &&
           (point - scenario.mission.goal.translation()).norm() >= bodies;
  });
}

// Whether validate_scenario accepts `scenario` (each person's way clear of the walls and obstacles).
bool keeps_the_file_rules(const Scenario& scenario) {
  try {
    validate_scenario(scenario);
  } catch (const ConfigError&) {
    return false;
  }
  return true;
}

// [m] a person standing where its walk ends leaves at least this much room to every wall, obstacle and other
// person: a passage wider than the navigator's narrowest, 2·(robot.radius + safety.min_clearance), with room to
// spare.
constexpr double kRoomLeft = 0.8;

// Whether every person of `scenario`, standing where its walk ends (where they stay: the paths do not repeat),
// leaves kRoomLeft to everything else.
bool leaves_room_where_they_stop(const Scenario& scenario) {
  const std::vector<Walker>& people = scenario.world.people;
  for (std::size_t i = 0; i < people.size(); ++i) {
    const Eigen::Vector2d& resting = people[i].path.back();
    if (distance_to_nearest_surface(scenario.world, resting) - people[i].radius < kRoomLeft) {
      return false;
    }
    for (std::size_t j = 0; j < i; ++j) {
      if ((people[j].path.back() - resting).norm() - people[j].radius - people[i].radius < kRoomLeft) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

std::string_view to_string(WalkerCourse course) {
  switch (course) {
    case WalkerCourse::across:
      return "across";
    case WalkerCourse::towards:
      return "towards";
    case WalkerCourse::alongside:
      return "alongside";
  }
  return "across";
}

void PeopleOptions::validate() const {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) {
      throw InputError("people scenario options: " + what);
    }
  };
  require(people_min >= 0, "people_min must be ≥ 0");
  require(people_max >= people_min, "people_max must be ≥ people_min");
  require(speed_min > 0.0, "speed_min must be > 0 m/s");
  require(speed_max >= speed_min && speed_max <= 3.0, "speed_max must be in [speed_min, 3] m/s");
  require(robot_speed > 0.0, "robot_speed must be > 0 m/s");
  require(keep_off >= 0.0, "keep_off must be ≥ 0 m");
  require(attempts_per_person >= 1, "attempts_per_person must be ≥ 1");
  require(distracted_share >= 0.0 && distracted_share <= 1.0, "distracted_share must be in [0, 1]");
}

WalkerCourse course_of(const Walker& walker, const Scenario& scenario) {
  const Eigen::Vector2d way = scenario.mission.goal.translation() - scenario.robot.start.translation();
  const Eigen::Vector2d walk =
      walker.path.size() > 1 ? Eigen::Vector2d(walker.path[1] - walker.path[0]) : Eigen::Vector2d::Zero();
  if (way.norm() == 0.0 || walk.norm() == 0.0) {
    return WalkerCourse::across;
  }
  const double cosine = way.normalized().dot(walk.normalized());
  if (cosine > 0.5) {
    return WalkerCourse::alongside;
  }
  return cosine < -0.5 ? WalkerCourse::towards : WalkerCourse::across;
}

Scenario generate_people_scenario(std::uint64_t seed, const PeopleOptions& options) {
  options.validate();
  Scenario scenario = generate_scenario(seed);
  scenario.name = "people_" + std::to_string(seed);
  scenario.navigator_yaml += "tracking: {enabled: true}\n";  // the people are tracked and yielded to
  Rng rng(seed ^ 0x9e0b1e5ULL);  // a stream of its own: the room is generate_scenario's for the same seed
  Rng attention(seed ^ 0xa77e47ULL);  // and one for who looks where they walk: the paths do not depend on it
  const Eigen::Vector2d start = scenario.robot.start.translation();
  const Eigen::Vector2d to_goal = scenario.mission.goal.translation() - start;
  const StraightWay way{start, to_goal.normalized(), to_goal.norm()};
  const int people = uniform_int(rng, options.people_min, options.people_max);
  for (int person = 0; person < people; ++person) {
    const int course = uniform_int(rng, 0, 2);
    for (int attempt = 0; attempt < options.attempts_per_person; ++attempt) {
      const double speed = uniform(rng, options.speed_min, options.speed_max);
      const double radius = uniform(rng, 0.2, 0.3);
      const double off = radius + scenario.robot.radius + options.keep_off;
      std::optional<Walker> walker = course == 0   ? across(rng, way, off, speed, options.robot_speed)
                                     : course == 1 ? towards(rng, way, off, speed)
                                                   : alongside(rng, way, off, speed);
      if (!walker) {
        continue;
      }
      walker->radius = radius;
      walker->attentive = uniform(attention, 0.0, 1.0) >= options.distracted_share;
      Scenario draft = scenario;
      draft.world.people.push_back(*walker);
      if (keeps_off(*walker, scenario, options.keep_off) && keeps_the_file_rules(draft) &&
          leaves_room_where_they_stop(draft)) {
        scenario = std::move(draft);
        break;
      }
    }
  }
  return scenario;
}

}  // namespace vsnav::sim
