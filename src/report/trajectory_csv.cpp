#include "vsnav/report/trajectory_csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::report {

namespace {

constexpr int kColumns = 14;

void append_number(std::string& row, double value) {
  char text[32];
  if (std::isnan(value)) {
    row += "nan";
    return;
  }
  std::snprintf(text, sizeof(text), "%.9g", value);
  row += text;
}

double parse_number(const std::string& text, const std::filesystem::path& path, int line) {
  if (text == "nan") {
    return std::nan("");
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) {
    throw InputError(path.string() + ":" + std::to_string(line) + ": '" + text + "' is not a number");
  }
  return value;
}

}  // namespace

const char* trajectory_csv_header() {
  return "t_s,x_m,y_m,theta_rad,est_x_m,est_y_m,est_theta_rad,v_mps,omega_radps,behavior,lambda,visual_error_px,"
         "target,clearance_m";
}

TrajectoryCsvWriter::TrajectoryCsvWriter(const std::filesystem::path& path) : path_(path), out_(path) {
  if (!out_) {
    throw InputError("cannot write '" + path.string() + "' (is the folder there and writable?)");
  }
  out_ << trajectory_csv_header() << "\n" << std::flush;
}

void TrajectoryCsvWriter::write(const MissionTick& tick) {
  std::string row;
  for (const double value : {tick.t, tick.world_T_robot.x, tick.world_T_robot.y, tick.world_T_robot.theta,
                             tick.world_T_robot_estimated.x, tick.world_T_robot_estimated.y,
                             tick.world_T_robot_estimated.theta, tick.v, tick.omega}) {
    append_number(row, value);
    row += ',';
  }
  row += tick.behavior;
  row += ',';
  append_number(row, tick.lambda);
  row += ',';
  append_number(row, tick.visual_error_px);
  row += ',';
  row += target_state_name(tick.target);
  row += ',';
  append_number(row, tick.clearance);
  out_ << row << "\n" << std::flush;
  if (!out_) {
    throw InputError("cannot write to '" + path_.string() + "'");
  }
}

std::vector<MissionTick> read_trajectory_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot read '" + path.string() + "'");
  }
  std::string line;
  if (!std::getline(in, line) || line != trajectory_csv_header()) {
    throw InputError(path.string() + ":1: not a vsnav trajectory.csv (expected the header " +
                     trajectory_csv_header() + ")");
  }
  std::vector<MissionTick> ticks;
  for (int number = 2; std::getline(in, line); ++number) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) {
      cells.push_back(cell);
    }
    if (static_cast<int>(cells.size()) != kColumns) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": expected " + std::to_string(kColumns) +
                       " columns, got " + std::to_string(cells.size()));
    }
    const auto number_at = [&](int column) { return parse_number(cells[column], path, number); };
    MissionTick tick;
    tick.t = number_at(0);
    tick.world_T_robot = {number_at(1), number_at(2), number_at(3)};
    tick.world_T_robot_estimated = {number_at(4), number_at(5), number_at(6)};
    tick.v = number_at(7);
    tick.omega = number_at(8);
    tick.behavior = cells[9];
    tick.lambda = number_at(10);
    tick.visual_error_px = number_at(11);
    try {
      tick.target = parse_target_state(cells[12]);
    } catch (const InputError& e) {
      throw InputError(path.string() + ":" + std::to_string(number) + ": " + e.what());
    }
    tick.clearance = number_at(13);
    ticks.push_back(tick);
  }
  return ticks;
}

}  // namespace vsnav::report
