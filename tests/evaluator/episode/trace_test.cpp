#include "evaluator/episode/trace.hpp"

#include <sstream>
#include <streambuf>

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
