#pragma once
// The settings of a world, apart from the world itself: what settings code (JSON, the
// field registry, the command line) needs without pulling in Bullet's headers.

#include <optional>
#include <string>

namespace eros::engine {

struct WorldSettings {
  /// sequential_impulse: Bullet's solver, every servo and contact a row, a fixed number of
  /// iterations. joint_space: servos folded into the mass matrix, contacts iterated until
  /// converged (engine/joint_space_solver.hpp; the servos must follow a PD law).
  enum class Solver { sequential_impulse, joint_space };

  double time_step_s = 0.001;       ///< fixed physics step (s)
  Solver solver = Solver::sequential_impulse;
  int solver_iterations = 10;       ///< sequential-impulse iterations per step; joint_space: the cap on contact sweeps
  double solver_tolerance_ns = 1e-9;  ///< joint_space: contact sweeps stop when no impulse changes by more (N·s)
  double gravity_mps2 = 9.81;       ///< magnitude, pointing to -z (m/s^2)
  double ground_friction = 1.0;     ///< ground's friction coefficient; a contact's is the product with the body's
  int collision_pool_size = 32;     ///< persistent-manifold and algorithm pools: small pools keep a world light
  /// Torsional (spinning) friction of the ground's contacts, torque per newton of normal load
  /// (m); a contact's is this times the body's friction. 0: point contacts, no twist resisted.
  double ground_spinning_friction_m = 0;
};

std::string to_string(WorldSettings::Solver solver);
/// nullopt for a name that is not a solver.
std::optional<WorldSettings::Solver> solver_from(const std::string& name);

/// Returns an empty string when the settings are usable, else what is wrong with them.
std::string validate(const WorldSettings& settings);

}  // namespace eros::engine
