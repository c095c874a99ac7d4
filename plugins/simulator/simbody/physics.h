// Settling by simulation: the only part of the simulator that includes Simbody (physics.cpp).
//
// settle() simulates the given awake bodies as free rigid bodies under gravity, in contact
// (contact.h) with every other body held where it is. A sleeping movable body that an awake
// one pushes sideways or from below wakes up and joins the simulation. It ends when every
// awake body has been at rest for `rest_time`, or after `max_time` of simulated time.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_PHYSICS_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_PHYSICS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "body.h"

namespace lithe::simbody {

struct PhysicsConfig {
  // Contact per probe, scaled by the mass of the movable body in the pair (the lighter one
  // for two movable bodies), so every object rings at about the same frequency.
  double stiffness = 2e4;  // N/m per kg
  double damping = 60;     // N s/m per kg
  // A sphere rests on one contact instead of several probes, so it needs more damping per
  // contact to stop bouncing as quickly.
  double sphere_damping = 200;  // N s/m per kg
  double friction = 0.6;        // Coulomb coefficient
  double slip_speed = 0.01;     // m/s: friction is viscous below this (regularized Coulomb)
  double friction_rate = 50;    // 1/s: the most one contact's viscous friction damps per kg
  double rolling = 0.05;        // rolling resistance of spheres (couple / (normal force * radius))
  double gravity = 9.81;
  // Integration: Simbody's SemiExplicitEuler2 with error control at `accuracy`. The step is
  // at most max_step, and short enough that no probe travels more than max_travel in one
  // (so nothing tunnels through a 2 cm panel), but not below min_step.
  double accuracy = 1e-2;
  double max_step = 5e-3;     // s
  double max_travel = 0.004;  // m
  double min_step = 2e-4;     // s
  // At rest: every awake body slower than rest_speed (and rest_spin) for rest_time.
  double rest_speed = 0.01;       // m/s
  double rest_spin = 0.1;         // rad/s
  double rest_time = 0.02;        // s
  double max_time = 1.0;          // s of simulated time per settle
  double check_interval = 0.005;  // s between rest and wake checks
  // A sleeping body wakes when a contact pushes it less steeply downward than this (the z
  // component of the direction that separates the awake body from it): cos(30 deg).
  double wake_normal = 0.87;
};

struct SettleReport {
  double sim_time = 0;      // simulated seconds
  int64_t steps = 0;        // integrator steps taken
  bool at_rest = false;     // false: stopped at max_time while something still moved
  std::vector<int> awake;   // every body that was simulated (the given ones plus woken)
  std::vector<int> moving;  // bodies still above the rest thresholds at the end
};

// Simulates and writes the final poses into bodies[i].pose. `ignored` bodies (the one in the
// robot's hand) take no part in contact. Deterministic: same input, same output.
SettleReport settle(std::vector<Body>& bodies, const std::vector<int>& awake,
                    const std::vector<bool>& ignored, const PhysicsConfig& config);

// Integrator and build facts that change results; recorded in metrics and docs.
std::string physics_description(const PhysicsConfig& config);

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_PHYSICS_H_
