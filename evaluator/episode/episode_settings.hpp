#pragma once
// What an episode is run with: every setting, as plain numbers and names. Settings code
// (the field registry, JSON, extra genes, the command line) sees the episode through this
// header alone, without the episode's Bullet world (episode.hpp).

#include <string>

#include "engine/terrain.hpp"
#include "engine/world_settings.hpp"
#include "evaluator/episode/default_physics.hpp"
#include "evaluator/episode/disturbance_settings.hpp"
#include "evaluator/episode/fall.hpp"
#include "evaluator/episode/fitness.hpp"
#include "evaluator/episode/problem.hpp"
#include "evaluator/episode/stability_settings.hpp"
#include "evaluator/episode/task_settings.hpp"
#include "robot_model/cpg/balance_feedback_settings.hpp"
#include "robot_model/cpg/walking_design.hpp"
#include "robot_model/servo_settings.hpp"

namespace eros::evaluator {

struct EpisodeSettings {
  double seconds = 9.0;  ///< the paper's episode length (s)
  engine::WorldSettings world = default_world();  ///< default_physics.hpp
  engine::TerrainSettings terrain;    ///< the ground (flat by default; engine/terrain.hpp)
  robot_model::ServoSettings servos;
  cpg::WalkingDesign walking;
  cpg::BalanceFeedback feedback;      ///< balance pathways around the walk (off by default)
  FitnessSettings fitness;
  FallCriteria fall;
  GeneRange genes;                    ///< the walking problem's range (problem.hpp)
  StabilitySettings sls;              ///< the stability learning system (off by default)
  DisturbanceSettings disturbance;    ///< pushes and sensor noise (none by default)
  TaskSettings task;                  ///< what the walk is asked for (the paper's straight walk by default)
  int physics_steps_per_control_tick = 1;  ///< the CPG and controller run every this many physics steps
  double runaway_speed_mps = 50;  ///< a torso faster than this means the simulation diverged
};

/// Empty when the settings are usable (each part, the parts together and the extra genes),
/// else what is wrong.
std::string validate(const EpisodeSettings& settings);

}  // namespace eros::evaluator
