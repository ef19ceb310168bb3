#include "vsnav/report/mission_record.hpp"

#include <string>

#include "vsnav/error.hpp"

namespace vsnav::report {

std::string_view target_state_name(TargetState state) {
  switch (state) {
    case TargetState::unseen:
      return "unseen";
    case TargetState::tracked:
      return "tracked";
    case TargetState::estimated:
      return "estimated";
    case TargetState::lost:
      return "lost";
  }
  throw InputError("target_state_name: not a TargetState value");
}

TargetState parse_target_state(std::string_view name) {
  for (const TargetState state : {TargetState::unseen, TargetState::tracked, TargetState::estimated, TargetState::lost}) {
    if (name == target_state_name(state)) {
      return state;
    }
  }
  throw InputError("unknown target state '" + std::string(name) + "' (expected unseen, tracked, estimated or lost)");
}

}  // namespace vsnav::report
