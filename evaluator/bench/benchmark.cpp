#include "evaluator/bench/benchmark.hpp"

#include <malloc.h>
#if defined(__SANITIZE_ADDRESS__)
extern "C" std::size_t __sanitizer_get_current_allocated_bytes();  // libasan's allocator statistics
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>

#include "evaluator/episode/episode.hpp"
#include "evaluator/episode/fall.hpp"
#include "evaluator/pool/pool.hpp"
#include "robot_model/posture.hpp"

namespace eros::evaluator {
namespace {

using Clock = std::chrono::steady_clock;

double microseconds_since(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

// Heap bytes in use; AddressSanitizer replaces malloc, so ask it instead of glibc.
double heap_bytes_in_use() {
#if defined(__SANITIZE_ADDRESS__)
  return static_cast<double>(__sanitizer_get_current_allocated_bytes());
#else
  return static_cast<double>(mallinfo2().uordblks);
#endif
}

struct StandingRobot {
  engine::World world;
  robot_model::Robot robot;
  StandingRobot(const robot_model::RobotModel& model, const engine::WorldSettings& w, const robot_model::ServoSettings& s,
                std::shared_ptr<const engine::Heightfield> terrain = nullptr)
      : world(w, std::move(terrain)), robot(world, model, s, placement(model)) {}
  static robot_model::Placement placement(const robot_model::RobotModel& model) {
    robot_model::Placement p;
    p.joint_angles_rad = robot_model::standing_posture(model);
    return p;
  }
  void step(long long steps) { robot.step(static_cast<int>(steps)); }
};

EpisodeCost measure_episode(const robot_model::RobotModel& model, const BenchSettings& settings,
                            const std::function<void(int)>& before_repeat) {
  EpisodeSettings episode;
  episode.seconds = settings.episode_seconds;
  const Genome genome = WalkingProblem::default_genome();
  std::vector<std::vector<double>> targets;
  run_episode(EpisodeModel(model, episode), genome,
              [&](const EpisodeData& d) { targets.push_back(d.robot.joint_targets()); });
  const cpg::WalkingController controller(model, episode.walking);
  robot_model::Placement placement;
  placement.joint_angles_rad = controller.initial_posture();

  EpisodeCost cost;
  cost.physics_step_s = episode.world.time_step_s;
  std::vector<double> full, replay, ratio;
  for (int r = 0; r < settings.repeats; ++r) {
    before_repeat(r);  // outside the timed part
    auto start = Clock::now();
    run_episode(model, genome, episode);
    full.push_back(microseconds_since(start) / 1000);
    start = Clock::now();
    {
      engine::World world(episode.world);
      robot_model::Robot robot(world, model, episode.servos, placement);
      for (const auto& tick : targets) {
        robot.set_joint_targets(tick);
        robot.step();
      }
    }
    replay.push_back(microseconds_since(start) / 1000);
    ratio.push_back(full.back() / replay.back() - 1);
  }
  cost.episode_ms = stat_of(full);
  cost.replay_ms = stat_of(replay);
  cost.overhead_ratio = stat_of(ratio);
  return cost;
}

PoolScaling measure_pool(const robot_model::RobotModel& model, const BenchSettings& settings,
                         const std::function<void(int)>& before_repeat) {
  EpisodeSettings episode;
  episode.seconds = 2.0;
  std::vector<EvaluationJob> jobs;
  for (int i = 0; i < settings.pool_evaluations; ++i) {
    std::vector<double> genome(cpg::kWeightGroups, 1.0 + 1.5 * (i % 7 + 1) / 8.0);
    jobs.push_back({genome, &episode});
  }
  PoolScaling out;
  out.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  out.evaluations = settings.pool_evaluations;
  EvaluationPool one(model, 1), all(model, out.threads);
  std::vector<double> rate1, rate_all, ratio;
  for (int r = 0; r < settings.repeats; ++r) {
    before_repeat(r);
    auto start = Clock::now();
    one.evaluate(jobs);
    rate1.push_back(settings.pool_evaluations / (microseconds_since(start) * 1e-6));
    start = Clock::now();
    all.evaluate(jobs);
    rate_all.push_back(settings.pool_evaluations / (microseconds_since(start) * 1e-6));
    ratio.push_back(rate_all.back() / rate1.back());
  }
  out.one_thread_eval_per_s = stat_of(rate1);
  out.all_threads_eval_per_s = stat_of(rate_all);
  out.ratio = stat_of(ratio);
  return out;
}

}  // namespace

std::string validate(const BenchSettings& s) {
  if (s.repeats < 1 || s.repeats > 1000) return "repeats must be in [1, 1000], got " + std::to_string(s.repeats);
  // Below 0.01 s a repeat times no step, and below 0.1 s the walk has not started.
  if (!(s.timed_seconds >= 0.01 && s.timed_seconds <= 600)) return "timed_seconds must be in [0.01, 600]";
  if (!(s.settle_seconds >= 0 && s.settle_seconds <= 60)) return "settle_seconds must be in [0, 60]";
  if (s.builds_per_repeat < 1 || s.builds_per_repeat > 100000) return "builds_per_repeat must be in [1, 100000]";
  if (s.time_steps_s.empty()) return "time_steps_s must not be empty";
  if (!(s.episode_seconds >= 0.1 && s.episode_seconds <= 600)) return "episode_seconds must be in [0.1, 600]";
  if (s.pool_evaluations < 1 || s.pool_evaluations > 10000) return "pool_evaluations must be in [1, 10000]";
  for (double dt : s.time_steps_s) {
    engine::WorldSettings w;
    w.time_step_s = dt;
    if (std::string why = engine::validate(w); !why.empty()) return why;
  }
  return {};
}

int bench_stages(const BenchSettings& settings) { return 2 * static_cast<int>(settings.time_steps_s.size()) + 5; }

BenchResult run_benchmark(const robot_model::RobotModel& model, const BenchSettings& settings,
                          const BenchProgressSink& progress) {
  if (const std::string why = validate(settings); !why.empty()) throw std::invalid_argument("bench settings: " + why);
  // Stages: a step cost per servo mode and time step, then the five figures below.
  const int stages = bench_stages(settings);
  int stage = 0;
  std::string stage_what;
  auto tell = [&](const std::string& what) {
    ++stage;
    stage_what = what;
  };
  auto before_repeat = [&](int r) {
    if (progress) progress({stage, stages, stage_what, r + 1, settings.repeats});
  };
  BenchResult result;
  result.repeats = settings.repeats;
  const FallCriteria fall;

  for (const auto mode : {robot_model::ServoSettings::Mode::motor, robot_model::ServoSettings::Mode::pd}) {
    for (const double dt : settings.time_steps_s) {
      char step[32];
      std::snprintf(step, sizeof step, "%.3g ms", dt * 1000);
      tell("step cost: " + robot_model::to_string(mode) + " servos, " + step + " step");
      engine::WorldSettings w;
      w.time_step_s = dt;
      w.solver_iterations = settings.solver_iterations;
      robot_model::ServoSettings s;
      s.mode = mode;
      StepCost cost;
      cost.servo = mode;
      cost.time_step_s = dt;
      std::vector<double> us;
      for (int r = 0; r < settings.repeats; ++r) {
        before_repeat(r);
        StandingRobot standing(model, w, s);
        const double start_height = standing.robot.read_sensors().torso_position_m.z();
        standing.step(std::llround(settings.settle_seconds / dt));
        const long long steps = std::max(1LL, std::llround(settings.timed_seconds / dt));
        const auto start = Clock::now();
        standing.step(steps);
        us.push_back(microseconds_since(start) / static_cast<double>(steps));
        const auto sensors = standing.robot.read_sensors();
        if (!sensors.torso_position_m.allFinite() ||
            has_fallen(fall, sensors.torso_position_m.z(), start_height, sensors.torso_pitch_rad, sensors.torso_roll_rad))
          cost.stood = false;
      }
      cost.us_per_step = stat_of(us);
      std::vector<double> rates;
      for (double u : us) rates.push_back(1e6 / u);
      cost.steps_per_s = stat_of(rates);
      result.step_costs.push_back(cost);
    }
  }

  tell("walking episode vs replaying its joint targets");
  result.episode = measure_episode(model, settings, before_repeat);

  tell("evaluation pool: one thread vs all");
  result.pool = measure_pool(model, settings, before_repeat);

  tell("world build + teardown");
  const engine::WorldSettings default_world;
  const robot_model::ServoSettings default_servos;
  std::vector<double> build_us, bytes;
  for (int r = 0; r < settings.repeats; ++r) {
    before_repeat(r);
    const auto start = Clock::now();
    for (int b = 0; b < settings.builds_per_repeat; ++b) StandingRobot standing(model, default_world, default_servos);
    build_us.push_back(microseconds_since(start) / settings.builds_per_repeat);

    const double before = heap_bytes_in_use();
    auto standing = std::make_unique<StandingRobot>(model, default_world, default_servos);
    standing->step(10);  // contact manifolds and solver buffers exist once stepping starts
    bytes.push_back(heap_bytes_in_use() - before);
  }
  result.build_teardown_us = stat_of(build_us);
  result.bytes_per_world = stat_of(bytes);

  tell("uneven ground: drawing it, and a world on it");
  std::vector<double> make_us, terrain_build_us;
  for (int r = 0; r < settings.repeats; ++r) {
    before_repeat(r);
    auto start = Clock::now();
    std::shared_ptr<const engine::Heightfield> terrain;
    for (int b = 0; b < settings.builds_per_repeat; ++b) terrain = engine::make_terrain(bench_terrain());
    make_us.push_back(microseconds_since(start) / settings.builds_per_repeat);
    start = Clock::now();
    for (int b = 0; b < settings.builds_per_repeat; ++b) StandingRobot standing(model, default_world, default_servos, terrain);
    terrain_build_us.push_back(microseconds_since(start) / settings.builds_per_repeat);
  }
  result.terrain_make_us = stat_of(make_us);
  tell("the walking episode on uneven ground");
  EpisodeSettings rough;
  rough.seconds = settings.episode_seconds;
  rough.terrain = bench_terrain();
  std::vector<double> rough_ms;
  for (int r = 0; r < settings.repeats; ++r) {
    before_repeat(r);
    const auto start = Clock::now();
    run_episode(model, WalkingProblem::default_genome(), rough);
    rough_ms.push_back(microseconds_since(start) / 1000);
  }
  result.terrain_episode_ms = stat_of(rough_ms);
  result.terrain_build_teardown_us = stat_of(terrain_build_us);
  return result;
}


}  // namespace eros::evaluator
