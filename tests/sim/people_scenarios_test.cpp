#include "vsnav/sim/people_scenarios.hpp"

#include <gtest/gtest.h>

#include <set>

#include "vsnav/error.hpp"
#include "vsnav/geometry/polyline.hpp"
#include "vsnav/sim/indoor_scenarios.hpp"
#include "vsnav/sim/scenario_generator.hpp"

namespace {

using vsnav::sim::generate_people_scenario;
using vsnav::sim::WalkerCourse;

constexpr int kSeeds = 40;

TEST(PeopleScenarios, EverySeedIsTheRoomOfThatSeedWithUpToThreePeopleWalkingClearOfEverything) {
  std::set<std::size_t> counts;
  std::set<WalkerCourse> courses;
  int people = 0;
  int distracted = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const auto scenario = generate_people_scenario(seed);
    const auto room = vsnav::sim::generate_scenario(seed);
    EXPECT_EQ(scenario.world.walls, room.world.walls);
    EXPECT_EQ(scenario.world.obstacles.size(), room.world.obstacles.size());
    EXPECT_EQ(scenario.robot.start.translation(), room.robot.start.translation());
    EXPECT_EQ(scenario.mission.goal.translation(), room.mission.goal.translation());
    EXPECT_NO_THROW(vsnav::sim::validate_scenario(scenario));
    EXPECT_NE(scenario.navigator_yaml.find("tracking: {enabled: true}"), std::string::npos);
    EXPECT_LE(scenario.world.people.size(), 3u);
    counts.insert(scenario.world.people.size());
    for (std::size_t i = 0; i < scenario.world.people.size(); ++i) {
      const vsnav::sim::Walker& walker = scenario.world.people[i];
      ++people;
      distracted += walker.attentive ? 0 : 1;
      // Where it stops for good it leaves the robot 0.8 m to everything else.
      EXPECT_GE(vsnav::sim::distance_to_nearest_surface(scenario.world, walker.path.back()) - walker.radius, 0.8);
      for (std::size_t j = 0; j < i; ++j) {
        const vsnav::sim::Walker& other = scenario.world.people[j];
        EXPECT_GE((other.path.back() - walker.path.back()).norm() - other.radius - walker.radius, 0.8);
      }
      EXPECT_GE(walker.speed, 0.5);
      EXPECT_LE(walker.speed, 1.4);
      for (const Eigen::Vector2d& waypoint : walker.path) {
        const double off = walker.radius + scenario.robot.radius + 0.8;
        EXPECT_GE((waypoint - scenario.robot.start.translation()).norm(), off);
        EXPECT_GE((waypoint - scenario.mission.goal.translation()).norm(), off);
      }
      const WalkerCourse course = vsnav::sim::course_of(walker, scenario);
      courses.insert(course);
      if (course == WalkerCourse::across) {
        // Its middle waypoint is on the straight way, where it may stop.
        ASSERT_EQ(walker.path.size(), 3u);
        EXPECT_LT(vsnav::geometry::point_segment_distance(walker.path[1], scenario.robot.start.translation(),
                                                          scenario.mission.goal.translation()),
                  1e-9);
      }
    }
  }
  EXPECT_EQ(counts, (std::set<std::size_t>{0, 1, 2, 3}));
  // One in five does not look where it walks.
  EXPECT_GT(distracted, 0);
  EXPECT_LT(static_cast<double>(distracted) / people, 0.4);
  EXPECT_EQ(courses, (std::set<WalkerCourse>{WalkerCourse::across, WalkerCourse::towards, WalkerCourse::alongside}));
}

TEST(PeopleScenarios, TheSameSeedGivesTheSamePeopleAndIsTheRandomLayoutPeople) {
  const auto first = generate_people_scenario(7);
  const auto again = vsnav::sim::generate_random_scenario(7, "people");
  ASSERT_EQ(first.world.people.size(), again.world.people.size());
  for (std::size_t i = 0; i < first.world.people.size(); ++i) {
    EXPECT_EQ(first.world.people[i].path, again.world.people[i].path);
    EXPECT_EQ(first.world.people[i].start_s, again.world.people[i].start_s);
    EXPECT_EQ(first.world.people[i].speed, again.world.people[i].speed);
    EXPECT_EQ(first.world.people[i].attentive, again.world.people[i].attentive);
  }
}

TEST(PeopleScenarios, BadOptionsAreInputErrorsNamingTheField) {
  vsnav::sim::PeopleOptions options;
  options.people_max = -1;
  EXPECT_THROW(generate_people_scenario(1, options), vsnav::InputError);
  options = {};
  options.speed_max = 4.0;
  try {
    generate_people_scenario(1, options);
    ADD_FAILURE() << "no InputError";
  } catch (const vsnav::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("speed_max"), std::string::npos) << error.what();
  }
}

}  // namespace
