// The one translation unit that includes Simbody. It builds as C++17 with -UNDEBUG
// (CMakeLists.txt): Debian's Simbody is built with asserts on, and a TU with NDEBUG sees
// other class layouts (a segfault in realizeTopology).
#include "physics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "Simbody.h"
#include "contact.h"

namespace lithe::simbody {

namespace {

SimTK::Transform to_simtk(const Frame& f) {
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = f.R.r[static_cast<size_t>(i)][j];
  // Frames come from rotations we built (or Simbody returned), so they are orthonormal.
  return SimTK::Transform(SimTK::Rotation(m, true), SimTK::Vec3(f.p.x, f.p.y, f.p.z));
}

Frame from_simtk(const SimTK::Transform& X) {
  Frame f;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) f.R.r[static_cast<size_t>(i)][j] = X.R().asMat33()(i, j);
  f.p = {X.p()[0], X.p()[1], X.p()[2]};
  return f;
}

V3 from_simtk(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Vec3 to_simtk(V3 v) { return {v.x, v.y, v.z}; }

SimTK::MassProperties mass_properties(const Body& b) {
  const Part& base = b.parts.front();
  SimTK::UnitInertia unit;
  if (b.sphere_radius > 0) {
    unit = SimTK::UnitInertia::sphere(b.sphere_radius);
  } else if (base.solids.size() == 1 && base.solids[0].type == SolidType::Cylinder) {
    unit = SimTK::UnitInertia::cylinderAlongZ(base.solids[0].half.x, base.solids[0].half.z);
  } else {
    // Several solids (open containers): the solid box of the same size, close enough for
    // settling and never degenerate.
    const V3 h = 0.5 * b.local_aabb().size();
    unit = SimTK::UnitInertia::brick(h.x, h.y, h.z);
  }
  return SimTK::MassProperties(b.mass, SimTK::Vec3(0), unit);
}

// Penalty contact between the awake bodies and everything else (contact.h), with a
// Kelvin-Voigt normal force and regularized Coulomb friction.
class ContactForce : public SimTK::Force::Custom::Implementation {
 public:
  struct Mover {
    int body;
    SimTK::MobilizedBodyIndex mbx;
  };
  struct Still {
    int body;
    Collider collider;
  };

  ContactForce(const SimTK::SimbodyMatterSubsystem& matter, const std::vector<Body>& bodies,
               std::vector<Mover> movers, std::vector<Still> still, const PhysicsConfig& config,
               std::vector<char>* woken)
      : matter_(matter),
        bodies_(bodies),
        movers_(std::move(movers)),
        still_(std::move(still)),
        config_(config),
        woken_(woken),
        colliders_(movers_.size()),
        poses_(movers_.size()),
        velocities_(movers_.size()) {}

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    for (size_t k = 0; k < movers_.size(); ++k) {
      const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(movers_[k].mbx);
      poses_[k] = from_simtk(mb.getBodyTransform(state));
      velocities_[k] = mb.getBodyVelocity(state);
      place_collider(bodies_[static_cast<size_t>(movers_[k].body)], poses_[k], colliders_[k]);
    }
    for (size_t k = 0; k < movers_.size(); ++k) {
      const double mass_k = bodies_[static_cast<size_t>(movers_[k].body)].mass;
      for (size_t j = 0; j < still_.size(); ++j) {
        contacts_.clear();
        collide(colliders_[k], still_[j].collider, 0.0, contacts_);
        if (contacts_.empty()) continue;
        const Body& other = bodies_[static_cast<size_t>(still_[j].body)];
        // A sleeping body wakes when pushed sideways or from below; pressed down onto what
        // already holds it, it stays asleep (so a stack does not resettle for every plate).
        if (other.movable)
          for (const ContactPoint& c : contacts_)
            if (c.normal.z < config_.wake_normal) (*woken_)[j] = 1;
        const double mass = other.movable ? std::min(mass_k, other.mass) : mass_k;
        for (const ContactPoint& c : contacts_) apply(c, mass, k, -1, body_forces);
      }
      for (size_t l = k + 1; l < movers_.size(); ++l) {
        contacts_.clear();
        collide(colliders_[k], colliders_[l], 0.0, contacts_);
        const double mass = std::min(mass_k, bodies_[static_cast<size_t>(movers_[l].body)].mass);
        for (const ContactPoint& c : contacts_) apply(c, mass, k, static_cast<int>(l), body_forces);
      }
    }
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  double sphere_radius(size_t k) const {
    return bodies_[static_cast<size_t>(movers_[k].body)].sphere_radius;
  }

  V3 point_velocity(size_t k, V3 p) const {
    const V3 w = from_simtk(velocities_[k][0]), v = from_simtk(velocities_[k][1]);
    return v + cross(w, p - poses_[k].p);
  }

  void add_force(size_t k, V3 p, V3 f, V3 couple,
                 SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
    const V3 torque = cross(p - poses_[k].p, f) + couple;
    body_forces[movers_[k].mbx] += SimTK::SpatialVec(to_simtk(torque), to_simtk(f));
  }

  // Force on mover k (and the opposite on mover `other`, if any) from one contact.
  void apply(const ContactPoint& c, double mass, size_t k, int other,
             SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
    V3 vrel = point_velocity(k, c.point);
    if (other >= 0) vrel -= point_velocity(static_cast<size_t>(other), c.point);
    const double radius =
        std::max(sphere_radius(k), other >= 0 ? sphere_radius(static_cast<size_t>(other)) : 0.0);
    const double vn = dot(vrel, c.normal);
    const double damping = radius > 0 ? config_.sphere_damping : config_.damping;
    const double fn = mass * (config_.stiffness * c.depth - damping * vn);
    if (fn <= 0) return;
    const V3 vt = vrel - vn * c.normal;
    const double speed = norm(vt);
    // Below the slip speed friction is viscous; its rate on the lighter body is capped, so a
    // light cloth under a heavy bin does not force microsecond steps.
    const double slip =
        std::max(config_.slip_speed, config_.friction * fn / (config_.friction_rate * mass));
    const V3 ft = (-config_.friction * fn / std::max(speed, slip)) * vt;
    const V3 f = fn * c.normal + ft;
    // Rolling resistance for spheres, which would otherwise roll on forever: a couple
    // against the relative spin, at most rolling * fn * radius.
    V3 couple;
    if (radius > 0) {
      V3 spin = from_simtk(velocities_[k][0]);
      if (other >= 0) spin -= from_simtk(velocities_[static_cast<size_t>(other)][0]);
      couple =
          (-config_.rolling * fn * radius / std::max(norm(spin), config_.slip_speed / radius)) *
          spin;
    }
    add_force(k, c.point, f, couple, body_forces);
    if (other >= 0) add_force(static_cast<size_t>(other), c.point, -f, -couple, body_forces);
  }

  const SimTK::SimbodyMatterSubsystem& matter_;
  const std::vector<Body>& bodies_;
  std::vector<Mover> movers_;
  std::vector<Still> still_;
  PhysicsConfig config_;
  std::vector<char>* woken_;
  // Scratch reused across calls (calcForce is const; the integrator calls it per stage).
  mutable std::vector<Collider> colliders_;
  mutable std::vector<Frame> poses_;
  mutable std::vector<SimTK::SpatialVec> velocities_;
  mutable std::vector<ContactPoint> contacts_;
};

struct Motion {
  V3 angular, linear;
};

// One Simbody system over the current awake set; runs until rest, max time or a wake-up.
// Returns the bodies to wake (empty when the settle is over).
std::vector<int> run(std::vector<Body>& bodies, const std::vector<int>& awake,
                     const std::vector<bool>& ignored, const PhysicsConfig& config,
                     std::vector<Motion>& motion, SettleReport& report, double& rest_for) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::UniformGravity gravity(forces, matter, SimTK::Vec3(0, 0, -config.gravity));

  std::vector<ContactForce::Mover> movers;
  std::vector<char> is_awake(bodies.size(), 0);
  for (int id : awake) {
    const Body& b = bodies[static_cast<size_t>(id)];
    SimTK::Body::Rigid rigid(mass_properties(b));
    SimTK::MobilizedBody::Free mb(matter.Ground(), SimTK::Transform(), rigid, SimTK::Transform());
    movers.push_back({id, mb.getMobilizedBodyIndex()});
    is_awake[static_cast<size_t>(id)] = 1;
  }
  std::vector<ContactForce::Still> still;
  std::vector<int> still_ids;
  for (size_t i = 0; i < bodies.size(); ++i) {
    if (is_awake[i] || ignored[i]) continue;
    still.push_back({static_cast<int>(i), make_collider(bodies[i])});
    still_ids.push_back(static_cast<int>(i));
  }
  std::vector<char> woken(still.size(), 0);
  SimTK::Force::Custom contact(
      forces, new ContactForce(matter, bodies, movers, std::move(still), config, &woken));

  system.realizeTopology();
  // A fresh default state every time: re-posing a realized state with contacts aborts in
  // Simbody 3.7 (docs/simbody.md).
  SimTK::State state = system.getDefaultState();
  for (const auto& m : movers) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(m.mbx);
    mb.setQToFitTransform(state, to_simtk(bodies[static_cast<size_t>(m.body)].pose));
    const Motion& v = motion[static_cast<size_t>(m.body)];
    mb.setUToFitVelocity(state, SimTK::SpatialVec(to_simtk(v.angular), to_simtk(v.linear)));
  }

  // The step is capped so that no probe moves more than max_travel in one: a fast body could
  // otherwise pass the middle of a thin panel within a step and be pushed out through it.
  std::vector<double> radius;
  radius.reserve(movers.size());
  for (const auto& m : movers)
    radius.push_back(0.5 * norm(bodies[static_cast<size_t>(m.body)].local_aabb().size()));
  auto step_cap = [&](const SimTK::State& st) {
    double speed = 0;
    for (size_t k = 0; k < movers.size(); ++k) {
      const SimTK::SpatialVec& v = matter.getMobilizedBody(movers[k].mbx).getBodyVelocity(st);
      speed = std::max(speed, v[1].norm() + v[0].norm() * radius[k]);
    }
    return std::clamp(config.max_travel / std::max(speed, 1e-9), config.min_step, config.max_step);
  };
  SimTK::SemiExplicitEuler2Integrator integ(system);
  integ.setAccuracy(config.accuracy);
  system.realize(state, SimTK::Stage::Velocity);
  integ.setMaximumStepSize(step_cap(state));
  integ.initialize(state);

  std::vector<int> wake;
  double t = 0;
  while (true) {
    t += config.check_interval;
    integ.stepTo(t);
    const SimTK::State& now = integ.getState();
    system.realize(now, SimTK::Stage::Velocity);
    report.moving.clear();
    for (const auto& m : movers) {
      const SimTK::SpatialVec& v = matter.getMobilizedBody(m.mbx).getBodyVelocity(now);
      if (v[1].norm() > config.rest_speed || v[0].norm() > config.rest_spin)
        report.moving.push_back(m.body);
    }
    const bool resting = report.moving.empty();
    integ.setMaximumStepSize(step_cap(now));
    rest_for = resting ? rest_for + config.check_interval : 0;
    for (size_t j = 0; j < woken.size(); ++j)
      if (woken[j]) wake.push_back(still_ids[j]);
    const bool done =
        rest_for >= config.rest_time - 1e-12 || report.sim_time + t >= config.max_time - 1e-12;
    if (done || !wake.empty()) break;
  }
  const SimTK::State& end = integ.getState();
  for (const auto& m : movers) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(m.mbx);
    bodies[static_cast<size_t>(m.body)].pose = from_simtk(mb.getBodyTransform(end));
    const SimTK::SpatialVec& v = mb.getBodyVelocity(end);
    motion[static_cast<size_t>(m.body)] = {from_simtk(v[0]), from_simtk(v[1])};
  }
  report.sim_time += t;
  report.steps += integ.getNumStepsTaken();
  return wake;
}

}  // namespace

SettleReport settle(std::vector<Body>& bodies, const std::vector<int>& awake,
                    const std::vector<bool>& ignored, const PhysicsConfig& config) {
  SettleReport report;
  for (int id : awake)
    if (!ignored[static_cast<size_t>(id)] && bodies[static_cast<size_t>(id)].movable)
      report.awake.push_back(id);
  std::sort(report.awake.begin(), report.awake.end());
  report.awake.erase(std::unique(report.awake.begin(), report.awake.end()), report.awake.end());
  if (report.awake.empty()) {
    report.at_rest = true;
    return report;
  }
  std::vector<Motion> motion(bodies.size());
  double rest_for = 0;
  while (true) {
    std::vector<int> wake = run(bodies, report.awake, ignored, config, motion, report, rest_for);
    if (wake.empty()) break;
    // Woken bodies join from rest; the rest clock restarts because they have not settled.
    report.awake.insert(report.awake.end(), wake.begin(), wake.end());
    std::sort(report.awake.begin(), report.awake.end());
    rest_for = 0;
  }
  report.at_rest = rest_for >= config.rest_time - 1e-12;
  return report;
}

std::string physics_description(const PhysicsConfig& c) {
  int major = 0, minor = 0, build = 0;
  SimTK_version_simbody(&major, &minor, &build);
  std::ostringstream out;
  out << "Simbody " << major << "." << minor << ", "
      << "SemiExplicitEuler2 accuracy " << c.accuracy << ", max step " << c.max_step
      << " s, penalty contact k=" << c.stiffness << " N/m/kg c=" << c.damping
      << " N s/m/kg mu=" << c.friction;
  return out.str();
}

}  // namespace lithe::simbody
