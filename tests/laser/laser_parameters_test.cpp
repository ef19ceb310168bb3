#include "vsnav/laser/laser_parameters.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using vsnav::ConfigError;
using vsnav::laser::collision_prediction_parameters;
using vsnav::laser::obstacle_model_parameters;
using vsnav::laser::ObstacleModelParams;

TEST(LaserParameters, EveryKeyTakesBackTheValueItShows) {
  const ObstacleModelParams defaults;
  for (const auto& binding : obstacle_model_parameters().bindings()) {
    ObstacleModelParams params;
    binding.set(params, vsnav::ParameterText("laser." + binding.key, binding.show(defaults)));
    EXPECT_EQ(binding.show(params), binding.show(defaults)) << binding.key;
    EXPECT_FALSE(binding.meaning.empty()) << binding.key;
    EXPECT_FALSE(binding.range.empty()) << binding.key;
  }
  EXPECT_NO_THROW(obstacle_model_parameters().validate(defaults, "laser"));
}

TEST(LaserParameters, SetsTheFieldOfItsKey) {
  ObstacleModelParams params;
  const auto& table = obstacle_model_parameters();
  table.set(params, "merge.small_gap_distance", "0.45", "laser");
  table.set(params, "segmentation.min_points", "5", "laser");
  table.set(params, "polygonal_chain.least_squares_refinement", "true", "laser");
  table.set(params, "spline_method", "tangents", "laser");
  EXPECT_EQ(params.merge.small_gap_distance, 0.45);
  EXPECT_EQ(params.segmentation.min_points, 5u);
  EXPECT_TRUE(params.polygonal_chain.least_squares_refinement);
  EXPECT_EQ(params.spline_method, vsnav::geometry::SplineMethod::tangents);
}

TEST(LaserParameters, AValueOutOfItsRangeNamesItsKeyPathAndTheRange) {
  ObstacleModelParams params;
  params.merge.small_gap_distance = -1.0;
  EXPECT_THAT(
      [&] { obstacle_model_parameters().validate(params, "navigator.laser"); },
      ThrowsMessage<ConfigError>(HasSubstr("navigator.laser.merge.small_gap_distance: must be > 0 m (got -1)")));
  params = {};
  params.segmentation.min_points = 0;
  EXPECT_THAT([&] { obstacle_model_parameters().validate(params, "laser"); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.segmentation.min_points: must be >= 1 (got 0)")));
}

TEST(LaserParameters, TextThatIsNotAValueOfTheKeyIsRefusedNamingIt) {
  ObstacleModelParams params;
  const auto& table = obstacle_model_parameters();
  EXPECT_THAT([&] { table.set(params, "segmentation.min_points", "2.5", "laser"); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.segmentation.min_points: must be a whole number (got 2.5)")));
  EXPECT_THAT([&] { table.set(params, "segmentation.min_points", "-3", "laser"); },
              ThrowsMessage<ConfigError>(HasSubstr("must be a whole number")));
  EXPECT_THAT([&] { table.set(params, "polygonal_chain.least_squares_refinement", "yes", "laser"); },
              ThrowsMessage<ConfigError>(HasSubstr("must be true or false (got 'yes')")));
  EXPECT_THAT([&] { table.set(params, "spline_method", "bezier", "laser"); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.spline_method: must be de_boor_points or tangents")));
  EXPECT_THAT([&] { table.set(params, "merge.small_gap_distance", "far", "laser"); },
              ThrowsMessage<ConfigError>(HasSubstr("'far' is not a number")));
}

TEST(LaserParameters, AnUnknownKeyListsTheKnownOnesOfItsSectionOrTheSections) {
  ObstacleModelParams params;
  const auto& table = obstacle_model_parameters();
  EXPECT_THAT(
      [&] { table.set(params, "merge.gap", "1", "laser"); },
      ThrowsMessage<ConfigError>(HasSubstr(
          "laser.merge.gap: unknown parameter (known keys: merge.small_gap_max_angle, merge.small_gap_distance, "
          "merge.large_gap_distance)")));
  EXPECT_THAT([&] { table.set(params, "clustering.gap", "1", "laser"); },
              ThrowsMessage<ConfigError>(HasSubstr("known sections: convex_chain, filter, merge, polygonal_chain, "
                                                   "segmentation, spline_method")));
}

TEST(LaserParameters, TheDocsTableHasARowPerKeyWithItsDefaultUnitAndRange) {
  const std::string table = obstacle_model_parameters().markdown("laser", "merge");
  EXPECT_THAT(table, HasSubstr("| key | default | unit | range | meaning |"));
  EXPECT_THAT(table,
              HasSubstr("| `laser.merge.small_gap_distance` | 0.6 | m | > 0 | merge distance across a small gap"));
  EXPECT_THAT(table, ::testing::Not(HasSubstr("segmentation")));
  const std::string all = obstacle_model_parameters().markdown("laser");
  EXPECT_THAT(all, HasSubstr("| `laser.segmentation.min_points` | 3 | 1 | whole, >= 1 |"));
  EXPECT_THAT(all, HasSubstr("| `laser.spline_method` | de_boor_points | — | de_boor_points or tangents |"));
}

// A table of another module's parameters, taken under a prefix: the key paths compose.
struct Safety {
  vsnav::laser::CollisionPredictionParams prediction;
};

TEST(LaserParameters, ATableIncludedUnderAPrefixComposesItsKeyPaths) {
  const auto table = vsnav::ParameterTable<Safety>().include(
      "prediction", [](auto& s) -> auto& { return s.prediction; }, collision_prediction_parameters());
  Safety safety;
  table.set(safety, "prediction.horizon", "2.5", "navigator.safety");
  EXPECT_EQ(safety.prediction.horizon, 2.5);
  safety.prediction.control_period = 0.0;
  EXPECT_THAT(
      [&] { table.validate(safety, "navigator.safety"); },
      ThrowsMessage<ConfigError>(HasSubstr("navigator.safety.prediction.control_period: must be > 0 s (got 0)")));
}

}  // namespace
