#include "evaluator/episode/trace.hpp"

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <streambuf>

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include "tests/test_support.hpp"

using namespace eros;

namespace {

// A stream buffer that takes `capacity` bytes and then refuses every byte, as a full disk.
class FullAfter : public std::streambuf {
 public:
  explicit FullAfter(std::size_t capacity) : capacity_(capacity) {}
  const std::string& taken() const { return taken_; }

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    if (taken_.size() >= capacity_) return traits_type::eof();
    taken_.push_back(traits_type::to_char_type(c));
    return c;
  }

 private:
  std::size_t capacity_;
  std::string taken_;
};

}  // namespace

TEST_CASE("trace: a failed write throws, and the complete lines before it are counted exactly") {
  evaluator::EpisodeSettings settings;
  settings.seconds = 0.2;  // 50 ticks
  const evaluator::EpisodeModel model(test::eros_model(), settings);
  // First the whole trace, to know where its lines end.
  std::ostringstream whole;
  {
    evaluator::TraceWriter writer(whole, model);
    evaluator::run_episode(model, evaluator::WalkingProblem::default_genome(),
                           [&](const evaluator::EpisodeData& d) { writer.tick(d); });
    CHECK(writer.complete_lines() == 1 + 50);
    CHECK(writer.complete_bytes() == whole.str().size());
  }
  // Then onto a "disk" that fills in the middle of the fourth line.
  std::size_t third_line_end = 0;
  for (int i = 0; i < 3; ++i) third_line_end = whole.str().find('\n', third_line_end) + 1;
  FullAfter full(third_line_end + 100);
  std::ostream out(&full);
  evaluator::TraceWriter writer(out, model);
  CHECK_THROWS_AS(evaluator::run_episode(model, evaluator::WalkingProblem::default_genome(),
                                         [&](const evaluator::EpisodeData& d) { writer.tick(d); }),
                  evaluator::TraceWriteFailed);
  CHECK(writer.complete_lines() == 3);
  CHECK(writer.complete_bytes() == third_line_end);
  CHECK(full.taken().substr(0, third_line_end) == whole.str().substr(0, third_line_end));
}

TEST_CASE("trace: the header and every tick have exactly the fields docs/events.md documents") {
  // The doc's "## Traces" tables: "### trace_header" and "### a tick", rows "| field | type | meaning |"
  // (a row may name several fields, "a, b").
  std::map<std::string, std::set<std::string>> documented;
  std::ifstream doc(EROS_SOURCE_DIR "/docs/events.md");
  REQUIRE(doc);
  std::string line, kind;
  bool in_traces = false;
  while (std::getline(doc, line)) {
    if (line.rfind("## ", 0) == 0) in_traces = line.rfind("## Traces", 0) == 0;
    if (!in_traces) continue;
    if (line.rfind("### ", 0) == 0) kind = line.substr(4);
    else if (!kind.empty() && line.rfind("| ", 0) == 0) {
      std::string fields = line.substr(2, line.find(" |", 2) - 2);
      if (fields == "field" || fields.find("---") != std::string::npos) continue;
      for (std::size_t start = 0; start <= fields.size();) {
        const std::size_t comma = std::min(fields.find(", ", start), fields.size());
        documented[kind].insert(fields.substr(start, comma - start));
        start = comma + 2;
      }
    }
  }
  REQUIRE(documented.count("trace_header") == 1);
  REQUIRE(documented.count("a tick") == 1);
  for (const auto& [roughness_m, task] : {std::pair{0.0, false}, std::pair{0.005, false}, std::pair{0.0, true}}) {
    INFO("roughness " << roughness_m << ", task " << task);
    evaluator::EpisodeSettings settings;
    settings.seconds = 0.1;
    settings.terrain.roughness_m = roughness_m;
    if (task) settings.task.kind = evaluator::TaskKind::go_to;
    const evaluator::EpisodeModel model(test::eros_model(), settings);
    std::ostringstream out;
    evaluator::TraceWriter writer(out, model);
    evaluator::run_episode(model, evaluator::WalkingProblem::default_genome(),
                           [&](const evaluator::EpisodeData& d) { writer.tick(d); });
    std::istringstream lines(out.str());
    std::string text;
    int count = 0;
    while (std::getline(lines, text)) {
      const auto j = nlohmann::json::parse(text);
      std::set<std::string> keys;
      for (const auto& [key, value] : j.items()) keys.insert(key);
      std::set<std::string> expected = documented[count == 0 ? "trace_header" : "a tick"];
      if (count == 0 && roughness_m == 0) expected.erase("terrain");  // only on uneven ground
      if (!task) {  // only with a task
        expected.erase(count == 0 ? "task" : "command");
        expected.erase("reference_m");
      }
      CHECK(keys == expected);
      ++count;
    }
    CHECK(count == 1 + 25);
  }
}
