// vsnav config: the navigator's parameters from their one table, as a YAML file that reads back, as keys, and as
// the docs' Markdown tables, which must be the generated ones (scripts/update-parameter-tables.sh writes them).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_vsnav.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::run_vsnav;

std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vsnav_config_cli_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  return lines;
}

TEST(ConfigCli, PrintsEveryParameterAsAYamlFileThatReadsBack) {
  const std::filesystem::path dir = fresh_dir("yaml");
  const auto defaults = run_vsnav("config");
  ASSERT_EQ(defaults.exit_code, 0) << defaults.output;
  EXPECT_THAT(defaults.output, HasSubstr("avoidance:\n  enabled: true"));
  EXPECT_THAT(defaults.output, HasSubstr("  d0: 0.6  # [m] > 0: "));
  EXPECT_THAT(defaults.output, HasSubstr("      compressions: [1, 0.8]  # a list, each in (0, 1]: "));
  write(dir / "defaults.yaml", defaults.output);
  const auto again = run_vsnav("config --config '" + (dir / "defaults.yaml").string() + "'");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output, defaults.output);

  const auto changed = run_vsnav("config avoidance --set avoidance.d0=0.7 --set tracker.detector.max_features=900");
  ASSERT_EQ(changed.exit_code, 0) << changed.output;
  EXPECT_THAT(changed.output, HasSubstr("  d0: 0.7  #"));
  EXPECT_THAT(changed.output, ::testing::Not(HasSubstr("tracker:")));
  write(dir / "changed.yaml", run_vsnav("config --set avoidance.d0=0.7").output);
  EXPECT_THAT(run_vsnav("config avoidance --config '" + (dir / "changed.yaml").string() + "'").output,
              HasSubstr("  d0: 0.7  #"));
}

TEST(ConfigCli, ListsTheKeysOfASectionAndRefusesWhatIsNotAParameterWithExit2) {
  const auto keys = run_vsnav("config --keys");
  ASSERT_EQ(keys.exit_code, 0);
  const std::vector<std::string> all = lines_of(keys.output);
  EXPECT_GT(all.size(), 120u);
  EXPECT_THAT(all, ::testing::Contains("avoidance.d0"));
  EXPECT_THAT(all, ::testing::Contains("laser.merge.small_gap_distance"));
  EXPECT_THAT(all, ::testing::Contains("tracker.detector.far_search.compressions"));
  EXPECT_THAT(lines_of(run_vsnav("config laser.merge --keys").output),
              ::testing::ElementsAre("laser.merge.small_gap_max_angle", "laser.merge.small_gap_distance",
                                     "laser.merge.large_gap_distance"));
  const auto section = run_vsnav("config avoid");
  EXPECT_EQ(section.exit_code, 2);
  EXPECT_THAT(section.output, HasSubstr("avoid: no navigator parameter in this section"));
  const auto value = run_vsnav("config --set avoidance.d0=-1");
  EXPECT_EQ(value.exit_code, 2);
  EXPECT_THAT(value.output, HasSubstr("navigator.avoidance.d0: must be > 0 m (got -1)"));
  const auto key = run_vsnav("config --set avoidance.d1=1");
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_THAT(key.output, HasSubstr("navigator.avoidance.d1: unknown parameter (known keys: avoidance.enabled"));
}

TEST(ConfigCli, TheMarkdownTableHasARowPerKeyWithItsDefaultUnitRangeAndMeaning) {
  const auto table = run_vsnav("config laser.merge --markdown");
  ASSERT_EQ(table.exit_code, 0);
  const std::vector<std::string> rows = lines_of(table.output);
  ASSERT_EQ(rows.size(), 5u) << table.output;
  EXPECT_EQ(rows[0], "| key | default | unit | range | meaning |");
  EXPECT_THAT(rows[3], ::testing::StartsWith("| `laser.merge.small_gap_distance` | 0.6 | m | > 0 | "));
  EXPECT_THAT(run_vsnav("config laser.merge --markdown --set laser.merge.small_gap_distance=0.5").output,
              HasSubstr("| key | value | unit | range | meaning |\n"));
}

// Every block `<!-- vsnav config SECTION --markdown -->` … `<!-- end vsnav config -->` of docs/*.md.
struct DocsTable {
  std::string doc;
  std::string section;
  std::string table;
};

std::vector<DocsTable> docs_tables() {
  std::vector<DocsTable> tables;
  const std::regex begin("^<!-- vsnav config ([a-z0-9_.]*) ?--markdown -->$");
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(VSNAV_SOURCE_DIR) / "docs")) {
    if (entry.path().extension() != ".md") {
      continue;
    }
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      std::smatch match;
      if (!std::regex_match(line, match, begin)) {
        continue;
      }
      DocsTable table{entry.path().filename().string(), match[1], ""};
      while (std::getline(in, line) && line != "<!-- end vsnav config -->") {
        table.table += line + "\n";
      }
      tables.push_back(table);
    }
  }
  return tables;
}

TEST(ConfigCli, TheDocsParameterTablesAreTheGeneratedOnes) {
  const std::vector<DocsTable> tables = docs_tables();
  ASSERT_GE(tables.size(), 8u) << "docs/*.md should hold the navigator's parameter tables";
  std::vector<std::string> documented;
  for (const DocsTable& table : tables) {
    const auto generated = run_vsnav("config " + table.section + " --markdown");
    ASSERT_EQ(generated.exit_code, 0) << table.doc << ": " << generated.output;
    EXPECT_EQ(table.table, generated.output) << "docs/" << table.doc << ", the table of '" << table.section
                                             << "' is not the generated one: run scripts/update-parameter-tables.sh";
    const auto keys = lines_of(run_vsnav("config " + table.section + " --keys").output);
    documented.insert(documented.end(), keys.begin(), keys.end());
  }
  for (const std::string& key : lines_of(run_vsnav("config --keys").output)) {
    EXPECT_THAT(documented, ::testing::Contains(key)) << key << " is in no table of docs/*.md";
  }
}

}  // namespace
