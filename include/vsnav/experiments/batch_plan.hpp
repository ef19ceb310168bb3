#pragma once

// Which missions a `vsnav batch` runs: a suite file (scenario files with their seeds, or random scenarios) or
// `--random N`, times the methods, in a fixed order; and the share of that list one shard runs. The order
// and the shards depend only on the suite, so any scheduler can spread a batch over machines and
// `vsnav batch --merge` gets the same summary as one big run.
//
// Suite file (YAML):
//   scenarios:
//     - file: ../scenarios/thesis_experiment.yaml   # relative to the suite file
//       seeds: [0, 1, 2]                            # or {first: 0, count: 10}; default [0]
//     - random: {first: 0, count: 50}               # generate_scenario(seed); the run's seed is the same
//       layout: corridor                            # optional: room (default), corridor, doorway, office, route,
//                                                   # people
//   methods: [full, straight-line]                  # optional; --method on the command line replaces it

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace vsnav::experiments {

/// One mission of a batch.
struct BatchRun {
  std::size_t index = 0;              //!< position in the whole batch (the same in every shard)
  std::size_t mission = 0;            //!< position of its (scenario, seed) pair; the pair's methods share it
  std::filesystem::path scenario_file;  //!< the scenario file; empty for a random scenario
  std::optional<std::uint64_t> random_scenario;  //!< generate_random_scenario's seed, for a random scenario
  std::string random_layout = "room";            //!< … and its layout (sim::random_layout_names)
  std::uint64_t seed = 0;             //!< seed of the run's sensor noise
  std::string method;                 //!< navigation method

  /// A name for the run's files, unique in its batch: `0007_thesis_experiment_s3_full`.
  std::string id() const;
  /// The scenario as a person names it: the file's stem, `random:SEED` (the room layout) or `LAYOUT:SEED`.
  std::string scenario_label() const;
};

/// A suite file's contents.
struct Suite {
  struct Entry {
    std::filesystem::path file;                 //!< empty for random scenarios
    std::vector<std::uint64_t> seeds;           //!< run seeds (for random ones: the scenario seeds)
    std::string layout = "room";                //!< random ones: sim::generate_random_scenario's layout
  };
  std::vector<Entry> entries;
  std::vector<std::string> methods;             //!< empty: the caller's default
};

/// Reads a suite file. Throws ConfigError naming the key path (`scenarios[1].seeds`) for an unknown key, a bad
/// value or a scenario file that does not exist; InputError when the file cannot be read.
Suite load_suite(const std::filesystem::path& file);

/// `--random N [--layout L]`: generate_random_scenario with the seeds 0 … N − 1 (N ≥ 1, a known layout, else
/// InputError).
Suite random_suite(int count, const std::string& layout = "room");

/// The methods a batch runs when the command line names none: the suite's `methods`; for random routes only, the
/// comparison of issue #22 (full, stop-at-each-key, no-loss-handling); for random rooms with people only, issue
/// #23's (full, static-obstacles); else every navigation method but those two (stop-at-each-key is full for a
/// mission to one goal, static-obstacles for a scenario that does not track).
std::vector<std::string> default_methods(const Suite& suite);

/// Every run of the suite with each of `methods` (not empty, no repeats, else InputError): for each entry, for
/// each seed, for each method, numbered from 0.
std::vector<BatchRun> plan_batch(const Suite& suite, std::span<const std::string> methods);

/// Shard `index` of `count` (1 ≤ index ≤ count).
struct Shard {
  int index = 1;
  int count = 1;
};

/// "I/N" as a Shard; InputError saying the expected form for anything else.
Shard parse_shard(const std::string& text);

/// The runs of `shard`: those whose mission ≡ shard.index − 1 (mod shard.count). Every method of a
/// (scenario, seed) pair runs in the same shard, so each shard compares the methods on the same missions.
std::vector<BatchRun> select_shard(std::span<const BatchRun> runs, const Shard& shard);

}  // namespace vsnav::experiments
