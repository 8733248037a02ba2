// Every bad input of tests/bad_inputs/cases.tsv through the real `oabench` binary, run from that
// folder as a user would: exit code 2, one message on stderr that starts with the place
// (file:line:column: key, or the command and flag) and says what was expected, nothing on stdout
// and nothing written (the case's {out} folder stays empty, the inputs' folder unchanged). And
// tests/README.md's table of these messages is the one the binary prints today:
// scripts/bad-input-table rewrites it (OABENCH_UPDATE_BAD_INPUT_TABLE=1 makes this test do so).
// The table writes the registries' lists of names as placeholders, so that registering an
// avoider or a generator changes no line of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/registry.h"
#include "environments/scene_source.h"
#include "tests/experiments/spawned_process.h"

namespace oabench {
namespace {

namespace fs = std::filesystem;
using testing::SpawnOabench;
using testing::SpawnOptions;

const fs::path kInputs = fs::path(OABENCH_SOURCE_DIR) / "tests" / "bad_inputs";
const fs::path kReadme = fs::path(OABENCH_SOURCE_DIR) / "tests" / "README.md";
constexpr const char* kBegin = "<!-- bad-input-table:begin -->";
constexpr const char* kEnd = "<!-- bad-input-table:end -->";

struct Case {
  std::string name;
  std::string arguments;  // with {out}
  std::string place;
  std::string fragment;
  bool no_expected = false;         // the message does not say what was expected (reported)
  bool creates_out_folder = false;  // known runner bug: an empty --out folder is made (reported)
};

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) {
    if (separator != ' ' || !part.empty()) parts.push_back(part);
  }
  return parts;
}

std::vector<Case> ReadCases() {
  std::vector<Case> cases;
  std::istringstream in(ReadText(kInputs / "cases.tsv"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells = Split(line, '\t');
    EXPECT_GE(cells.size(), 4u) << "cases.tsv: " << line;
    if (cells.size() < 4) continue;
    Case c{cells[0], cells[1], cells[2], cells[3]};
    const std::string flags = cells.size() > 4 ? cells[4] : "";
    for (const std::string& flag : Split(flags, ',')) {
      if (flag == "no-expected") {
        c.no_expected = true;
      } else if (flag == "creates-out-folder") {
        c.creates_out_folder = true;
      } else {
        ADD_FAILURE() << "cases.tsv: " << c.name << ": unknown flag '" << flag << "'";
      }
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at)) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

// Every path under `root`, relative, folders included.
std::set<std::string> Listing(const fs::path& root) {
  std::set<std::string> paths;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    paths.insert(fs::relative(entry.path(), root).string());
  }
  return paths;
}

struct Outcome {
  int status = 0;
  std::string out;
  std::string err;
};

// Runs the cases two at a time (each process spends most of its time loading libraries).
std::vector<Outcome> RunAll(const std::vector<Case>& cases, const fs::path& scratch) {
  std::vector<Outcome> outcomes(cases.size());
  constexpr std::size_t kParallel = 2;
  for (std::size_t first = 0; first < cases.size(); first += kParallel) {
    std::vector<std::pair<std::size_t, pid_t>> running;
    for (std::size_t i = first; i < std::min(cases.size(), first + kParallel); ++i) {
      const fs::path out = scratch / std::to_string(i);
      fs::create_directories(out);
      SpawnOptions options;
      options.cwd = kInputs.string();
      options.stdout_path = (scratch / (std::to_string(i) + ".stdout")).string();
      options.stderr_path = (scratch / (std::to_string(i) + ".stderr")).string();
      const std::string arguments = Replace(cases[i].arguments, "{out}", out.string());
      running.emplace_back(i, SpawnOabench(Split(arguments, ' '), options));
    }
    for (const auto& [i, pid] : running) {
      outcomes[i].status = testing::WaitForChild(pid);
      outcomes[i].out = ReadText(scratch / (std::to_string(i) + ".stdout"));
      outcomes[i].err = ReadText(scratch / (std::to_string(i) + ".stderr"));
    }
  }
  return outcomes;
}

std::string MarkdownCell(const std::string& text) { return Replace(text, "|", "\\|"); }

// A message as the table shows it: the registries' lists of names as placeholders.
std::string TableMessage(const std::string& message) {
  return Replace(Replace(message, RegisteredAvoiderNames(), "{registered avoiders}"),
                 SceneGeneratorNames(), "{scene generators}");
}

// The lines of one table missing from the other, at most `limit` of each, "-" for a stale line
// of `current` and "+" for a line it lacks: a short diff whatever the size of the table.
std::string TableDiff(const std::string& current, const std::string& today, std::size_t limit) {
  const std::vector<std::string> old_lines = Split(current, '\n');
  const std::vector<std::string> new_lines = Split(today, '\n');
  const std::set<std::string> old_set(old_lines.begin(), old_lines.end());
  const std::set<std::string> new_set(new_lines.begin(), new_lines.end());
  std::string diff;
  const auto add = [&](const std::vector<std::string>& lines, const std::set<std::string>& other,
                       const char* sign) {
    std::size_t shown = 0, missing = 0;
    for (const std::string& line : lines) {
      if (other.count(line) != 0) continue;
      ++missing;
      if (shown < limit) {
        diff += std::string(sign) + " " + line + "\n";
        ++shown;
      }
    }
    if (missing > shown)
      diff += std::string(sign) + " ... and " + std::to_string(missing - shown) + " more\n";
  };
  add(old_lines, new_set, "-");
  add(new_lines, old_set, "+");
  return diff.empty() ? "(the same lines in another order)\n" : diff;
}

TEST(BadInputs, EveryCaseExitsTwoNamesThePlaceAndWritesNothing) {
  const std::vector<Case> cases = ReadCases();
  ASSERT_GE(cases.size(), 100u);
  const fs::path scratch =
      fs::temp_directory_path() / ("oabench_bad_input_test_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const std::set<std::string> inputs_before = Listing(kInputs);

  const std::vector<Outcome> outcomes = RunAll(cases, scratch);
  std::string table =
      "| case | command (run in tests/bad_inputs/) | message (stderr; exit code 2) |\n"
      "|---|---|---|\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const Outcome& o = outcomes[i];
    const fs::path out = scratch / std::to_string(i);
    const std::string err = Replace(o.err, out.string(), "{out}");
    SCOPED_TRACE(c.name + ": oabench " + c.arguments + "\nstderr: " + err);
    EXPECT_EQ(testing::ExitCode(o.status), 2);
    EXPECT_EQ(o.out, "") << "bad input must print nothing on stdout";
    // One line: the message.
    ASSERT_FALSE(err.empty());
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "expected one line on stderr";
    std::string message = err.substr(0, err.find('\n'));
    const std::string prefix = "error: ";
    if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
    EXPECT_EQ(message.rfind(c.place, 0), 0u)
        << "expected the message to start with the place '" << c.place << "'";
    EXPECT_NE(message.find(c.fragment), std::string::npos) << "expected '" << c.fragment << "'";
    // What was expected: said in so many words, unless the case is listed as not yet doing so.
    EXPECT_EQ(message.find("expected") != std::string::npos, !c.no_expected)
        << (c.no_expected ? "now says what was expected: drop the no-expected flag"
                          : "expected the message to say what was expected");
    // Nothing written: no output file, no half file, no temporary.
    if (c.creates_out_folder) {
      // The runner makes the --out folder before it checks the scenes (reported); it must still
      // hold no file. Once fixed, the folder is not made: drop the flag.
      const fs::path made = out / "run";
      EXPECT_TRUE(fs::is_directory(made)) << "the --out folder is no longer made: drop the flag";
      if (fs::is_directory(made)) {
        EXPECT_TRUE(fs::is_empty(made)) << "files in " << made;
        fs::remove_all(made);
      }
    }
    for (const auto& entry : fs::recursive_directory_iterator(out)) {
      ADD_FAILURE() << "left behind: " << entry.path();
    }
    table += "| `" + c.name + "` | `oabench " + MarkdownCell(c.arguments) + "` | " +
             MarkdownCell(TableMessage(message)) + " |\n";
  }
  EXPECT_EQ(Listing(kInputs), inputs_before) << "a case wrote into tests/bad_inputs/";
  fs::remove_all(scratch);

  // The README's table is the one these messages make.
  std::string readme = ReadText(kReadme);
  const std::size_t begin = readme.find(kBegin);
  const std::size_t end = readme.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << kReadme << " has no " << kBegin;
  ASSERT_NE(end, std::string::npos) << kReadme << " has no " << kEnd;
  const std::size_t body = begin + std::string(kBegin).size() + 1;
  const std::string current = readme.substr(body, end - body);
  if (std::getenv("OABENCH_UPDATE_BAD_INPUT_TABLE") != nullptr) {
    readme.replace(body, end - body, table);
    std::ofstream(kReadme, std::ios::binary) << readme;
    std::cout << "rewrote the bad-input table in " << kReadme << "\n";
    return;
  }
  if (current != table) {
    ADD_FAILURE() << "tests/README.md's bad-input table is out of date: run "
                     "scripts/bad-input-table\n"
                  << TableDiff(current, table, 5);
  }
}

// Every file under tests/bad_inputs/ is used by a case, so that none sits there untried.
TEST(BadInputs, EveryInputFileHasACase) {
  std::string all;
  for (const Case& c : ReadCases()) all += " " + c.arguments + " " + c.place;
  for (const auto& entry : fs::recursive_directory_iterator(kInputs)) {
    if (!entry.is_regular_file()) continue;
    const std::string relative = fs::relative(entry.path(), kInputs).string();
    if (relative == "cases.tsv") continue;
    // A file is used when a case names it, or (meshes) a scene that a case names holds it.
    bool used = all.find(relative) != std::string::npos;
    if (!used && entry.path().extension() == ".obj") {
      for (const auto& scene : fs::directory_iterator(kInputs / "scene")) {
        used = used ||
               ReadText(scene.path()).find(entry.path().filename().string()) != std::string::npos;
      }
    }
    if (!used && relative.rfind("ok_", 0) == 0) {
      // The valid files: used by other inputs or by the command-line cases.
      used = all.find(entry.path().filename().string()) != std::string::npos;
      for (const auto& suite : fs::directory_iterator(kInputs / "suite")) {
        used = used || ReadText(suite.path()).find(relative) != std::string::npos;
      }
    }
    EXPECT_TRUE(used) << relative << " is in no case of cases.tsv";
  }
}

}  // namespace
}  // namespace oabench
