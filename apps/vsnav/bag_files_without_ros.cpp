// vsnav built without ROS: the bag functions of ros/include/vsnav_ros/bag_files.hpp say how to get them.

#include "vsnav/error.hpp"
#include "vsnav_ros/bag_files.hpp"

namespace vsnav::ros_adapter {

namespace {

[[noreturn]] void no_ros(const std::string& what) {
  throw InputError(what + " needs ROS, and this vsnav was built without it: install it (scripts/install-deps.sh --ros) "
                          "and configure again (cmake --preset ci -DVSNAV_ROS=ON)");
}

}  // namespace

bool bag_support_built() { return false; }

struct MissionBagWriter::Impl {};

MissionBagWriter::MissionBagWriter(const std::filesystem::path& bag, const sim::Scenario& /*scenario*/,
                                   std::uint64_t /*seed*/, const navigation::NavigatorConfig& /*config*/,
                                   BagCompression /*compression*/)
    : path_(bag) {
  no_ros("--bag");
}

MissionBagWriter::~MissionBagWriter() = default;

void MissionBagWriter::observe(const navigation::TickReport& /*tick*/, const sim::GroundTruth& /*truth*/,
                               const navigation::SensorFrame& /*frame*/) {
  no_ros("--bag");
}

void MissionBagWriter::close() {}

ReplaySummary replay_bag(const ReplayOptions& /*options*/) { no_ros("vsnav replay"); }

BagTeachResult teach_from_bag(const BagTeachOptions& /*options*/) { no_ros("vsnav teach --bag"); }

}  // namespace vsnav::ros_adapter
