// Timings of the settling core on a small hand-built scene (table, cabinet, floor): how long
// one placed object takes to settle and how long a whole initial scene takes, per integrator
// setting. Not a test; run it to see what a change costs:
//   build/release/bin/lithe_simbody_physics_bench
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "body.h"
#include "physics.h"
#include "test_bodies.h"

using namespace lithe::simbody;
using namespace lithe::simbody::test;

namespace {

std::vector<Body> scene() {
  std::vector<Body> s;
  Body floor = fixed("floor");
  add_box(floor.parts[0], Frame::at({0, 0, -0.25}), {5, 5, 0.25}, 1.0);
  s.push_back(floor);
  Body table = fixed("table");
  table.pose = Frame::at({0, 0, 0});
  add_box(table.parts[0], Frame::at({0, 0, 0.73}), {0.5, 0.3, 0.02}, 0.15);
  for (int i = -1; i <= 1; i += 2)
    for (int j = -1; j <= 1; j += 2)
      add_box(table.parts[0], Frame::at({0.45 * i, 0.25 * j, 0.36}), {0.02, 0.02, 0.35}, 0.15);
  s.push_back(table);
  Body cab = fixed("cabinet");
  cab.pose = Frame::at({2, 0, 0});
  const double w = 0.4, d = 0.3, h = 0.45, t = 0.01;
  add_box(cab.parts[0], Frame::at({0, 0, t}), {w, d, t}, 0.15);                  // bottom
  add_box(cab.parts[0], Frame::at({0, 0, 2 * h - t}), {w, d, t}, 0.15);          // top
  add_box(cab.parts[0], Frame::at({0, d - t, h}), {w, t, h}, 0.15);              // back
  add_box(cab.parts[0], Frame::at({-w + t, 0, h}), {t, d, h}, 0.15);             // left
  add_box(cab.parts[0], Frame::at({w - t, 0, h}), {t, d, h}, 0.15);              // right
  add_box(cab.parts[0], Frame::at({0, 0, h}), {w - 2 * t, d - 2 * t, t}, 0.15);  // shelf
  s.push_back(cab);
  return s;
}

std::vector<Body> objects(int n) {
  std::vector<Body> out;
  for (int i = 0; i < n; ++i) {
    switch (i % 4) {
      case 0:
        out.push_back(box({0.04, 0.03, 0.08}, 0.4));
        break;
      case 1:
        out.push_back(cylinder(0.04, 0.06, 0.3));
        break;
      case 2:
        out.push_back(cylinder(0.12, 0.01, 0.4));
        break;  // a plate
      default:
        out.push_back(ball(0.06, 0.5));
        break;
    }
  }
  return out;
}

// Places object i at a grid spot on the table top (or cabinet shelf), dropped from 2 mm.
void put(Body& b, int i, double yaw) {
  const double half_z = 0.5 * b.local_aabb().size().z;
  if (i % 2 == 0) {
    b.pose = Frame::at(
        {-0.35 + 0.25 * ((i / 2) % 4), -0.15 + 0.3 * ((i / 8) % 2), 0.75 + half_z + 0.002}, yaw);
  } else {
    b.pose = Frame::at(
        {2 - 0.25 + 0.22 * ((i / 2) % 3), -0.05, 0.02 + half_z + 0.002 + 0.45 * ((i / 6) % 2)},
        yaw);
  }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run(const char* label, PhysicsConfig cfg) {
  std::mt19937 rng(7);
  std::vector<Body> bodies = scene();
  const size_t first = bodies.size();
  for (Body& b : objects(12)) bodies.push_back(b);
  std::uniform_real_distribution<double> yaw(-3.14, 3.14);
  for (size_t i = first; i < bodies.size(); ++i)
    put(bodies[i], static_cast<int>(i - first), yaw(rng));
  std::vector<bool> ignored(bodies.size(), false);

  // Whole scene at once.
  std::vector<int> all;
  for (size_t i = first; i < bodies.size(); ++i) all.push_back(static_cast<int>(i));
  auto t0 = std::chrono::steady_clock::now();
  SettleReport whole = settle(bodies, all, ignored, cfg);
  const double t_whole = seconds_since(t0);
  for (int m : whole.moving)
    std::printf("  still moving: %d %s\n", m, bodies[static_cast<size_t>(m)].name.c_str());
  // Where each object ended relative to where it was put: a settle should barely move it.
  int resting = 0;
  double worst = 0;
  for (size_t i = first; i < bodies.size(); ++i) {
    Body placed = bodies[i];
    put(placed, static_cast<int>(i - first), 0);
    const double moved = norm(bodies[i].pose.p - placed.pose.p);
    const bool upright = bodies[i].pose.R.r[2].z > 0.99 || bodies[i].sphere_radius > 0;
    resting += moved < 0.02 && upright;
    worst = std::max(worst, moved);
  }

  // One object at a time, the others asleep (the PLACE case).
  std::vector<double> lat;
  double sim = 0;
  int64_t steps = 0;
  for (int rep = 0; rep < 3; ++rep)
    for (size_t i = first; i < bodies.size(); ++i) {
      put(bodies[i], static_cast<int>(i - first), yaw(rng));
      auto t1 = std::chrono::steady_clock::now();
      SettleReport r = settle(bodies, {static_cast<int>(i)}, ignored, cfg);
      lat.push_back(seconds_since(t1));
      sim += r.sim_time;
      steps += r.steps;
    }
  std::sort(lat.begin(), lat.end());
  double mean = 0;
  for (double x : lat) mean += x;
  mean /= static_cast<double>(lat.size());
  std::printf(
      "%-34s whole: %6.1f ms (%.2f s sim, %lld steps, %s, %d/12 kept, worst %.3f m)  one: mean "
      "%5.2f ms p50 %5.2f p90 %5.2f max %5.2f  (%.3f s sim, %.0f steps avg)\n",
      label, 1e3 * t_whole, whole.sim_time, static_cast<long long>(whole.steps),
      whole.at_rest ? "rest" : "moving", resting, worst, 1e3 * mean, 1e3 * lat[lat.size() / 2],
      1e3 * lat[lat.size() * 9 / 10], 1e3 * lat.back(), sim / static_cast<double>(lat.size()),
      static_cast<double>(steps) / static_cast<double>(lat.size()));
}

}  // namespace

int main() {
  PhysicsConfig base;
  std::printf("%s\n", physics_description(base).c_str());
  run("default", base);
  PhysicsConfig c = base;
  c.accuracy = 1e-3;
  run("accuracy 1e-3", c);
  c = base;
  c.max_step = 2e-3;
  run("max step 2 ms", c);
  return 0;
}
