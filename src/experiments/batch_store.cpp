#include "vsnav/experiments/batch_store.hpp"

#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "output_files.hpp"
#include "vsnav/error.hpp"

namespace vsnav::experiments {

namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes `text` whole or not at all: a batch killed while writing leaves the old file or none.
void write_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path partial = path;
  partial += ".partial";
  {
    std::ofstream out = detail::open_for_writing(partial);
    out << text;
    out.flush();
    if (!out) {
      throw InputError("cannot write '" + partial.string() + "'");
    }
  }
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error) {
    throw InputError("cannot write '" + path.string() + "': " + error.message());
  }
}

}  // namespace

BatchStore::BatchStore(std::filesystem::path out_dir) : runs_dir_(std::move(out_dir) / "runs") {
  detail::ensure_directory(runs_dir_);
}

std::filesystem::path BatchStore::file(const BatchRun& run, const char* suffix) const {
  return runs_dir_ / (run.id() + suffix);
}

std::optional<BatchRecord> BatchStore::finished(const BatchRun& run) const {
  if (const std::filesystem::path crash = file(run, ".crash.txt"); std::filesystem::exists(crash)) {
    return BatchRecord{run, std::nullopt, read_text(crash)};
  }
  const std::filesystem::path metrics_file = file(run, ".json");
  if (!std::filesystem::exists(metrics_file)) {
    return std::nullopt;
  }
  report::MissionMetrics metrics = report::read_mission_metrics(metrics_file);
  if (metrics.interrupted) {
    return std::nullopt;
  }
  return BatchRecord{run, std::move(metrics), {}};
}

int BatchStore::unfinished_starts(const BatchRun& run) const {
  const std::filesystem::path marker = file(run, ".started");
  if (!std::filesystem::exists(marker) || finished(run)) {
    return 0;
  }
  try {
    return std::stoi(read_text(marker));
  } catch (const std::exception&) {
    return 1;  // a mark cut short when the process died writing it
  }
}

void BatchStore::start(const BatchRun& run) {
  write_atomically(file(run, ".started"), std::to_string(unfinished_starts(run) + 1) + "\n");
}

void BatchStore::save(const BatchRecord& record) {
  if (record.metrics) {
    report::write_mission_metrics(*record.metrics, file(record.run, ".json"));
  } else {
    write_atomically(file(record.run, ".crash.txt"), record.crash);
  }
  abandon(record.run);
}

void BatchStore::abandon(const BatchRun& run) {
  std::error_code ignored;  // no mark is what we want
  std::filesystem::remove(file(run, ".started"), ignored);
}

void BatchStore::clear(const BatchRun& run) {
  for (const char* suffix : {".json", ".crash.txt", ".started"}) {
    std::error_code ignored;  // a file that is not there is already cleared
    std::filesystem::remove(file(run, suffix), ignored);
  }
  std::error_code ignored;
  std::filesystem::remove_all(outputs_dir(run), ignored);
}

BatchResume resume_batch(std::span<const BatchRun> runs, const BatchStore& store, int max_attempts) {
  if (max_attempts < 1) {
    throw InputError("resume_batch: max_attempts must be >= 1, got " + std::to_string(max_attempts));
  }
  BatchResume resume;
  for (const BatchRun& run : runs) {
    if (std::optional<BatchRecord> record = store.finished(run)) {
      resume.done.push_back(std::move(*record));
    } else if (const int starts = store.unfinished_starts(run); starts >= max_attempts) {
      resume.done.push_back({run, std::nullopt,
                             "the batch process died during this run " + std::to_string(starts) +
                                 " times (a crash of the process itself, or it was killed); run it alone with "
                                 "`vsnav run` to see why"});
    } else {
      resume.to_run.push_back(run);
    }
  }
  return resume;
}

}  // namespace vsnav::experiments
