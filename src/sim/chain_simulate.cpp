#include "impnav/sim/chain_simulate.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include "impnav/control/flags.hpp"
#include "impnav/control/joint_stops.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "loop_checks.hpp"

namespace impnav {
namespace {

using namespace sim_detail;  // NOLINT: the checks both loops share

class VectorSink final : public ChainTrajectorySink {
 public:
  explicit VectorSink(std::vector<ChainStepRecord>& rows) : rows_(rows) {}
  void record(const ChainStepRecord& row) override { rows_.push_back(row); }

 private:
  std::vector<ChainStepRecord>& rows_;
};

// The target's acceleration [m/s^2] (a circle's centripetal one; 0 otherwise).
Vec3 targetAcceleration(const Target<3>& t, double time) {
  Vec3 a = Vec3::Zero();
  if (t.motion == TargetMotion::circle) {
    const double w2 = t.omega * t.omega;
    a[0] = -t.radius * w2 * std::cos(t.omega * time);
    a[1] = -t.radius * w2 * std::sin(t.omega * time);
  }
  return a;
}

// The plant's acceleration at (q, q̇) under τ, through `data` (a full dynamics evaluation).
void plantAcceleration(const Chain& chain, ChainData& data, const ChainVec& q, const ChainVec& qd,
                       const ChainVec& tau, ChainVec& qdd) {
  chainForwardDynamics(chain, data, q, qd, tau);
  qdd = data.qdd;
}

// Trap detection and escape (control/arm_navigation.hpp), after the impedance and the repulsion
// of this state: in a tool episode the impedance is evaluated again with the tool's navigation
// force given as a target at rest, x + F_s / K (so its position force is F_s − B ẋ; the
// orientation part, the null space and the joint-limit dampers are unchanged); in a link episode
// the link force's torque is in loop.navigation.tau (added to the command by the caller).
void navigationStep(const ChainScenario& sc, ChainLoop& l, double t, const JointLock* lock) {
  const ChainImpedanceData& c = l.control;
  ArmNavigationState& nav = l.navigation;
  armNavigationStep(*sc.chain, l.nav_params, nav, c.model, l.arm_data, l.obstacles.size(), l.qd,
                    c.x, c.xdot, l.target.position, c.singular || c.limits_active, sc.dt, lock);
  if (nav.nav.mode != ControlMode::navigation || !nav.tool_target) return;
  const Vec3 x = c.x;
  l.target.position = x + nav.tool_force / sc.controller.stiffness;
  l.target.velocity.setZero();
  l.target.acceleration.setZero();
  chainImpedanceTerms(*sc.chain, sc.controller, l.control, l.q, l.qd, l.target, lock);
  l.target.position = sc.target.positionAt(t);  // the record keeps the real target
}

}  // namespace

bool applyJointStops(const Chain& chain, ChainData& work, ChainVec& q, ChainVec& qd) {
  const int n = chain.dof;
  bool stopped = false, into = false;
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = chain.joints[i];
    if (q[i] > j.q_max) {
      q[i] = j.q_max;
      stopped = true;
      into |= qd[i] > 0.0;
    } else if (q[i] < j.q_min) {
      q[i] = j.q_min;
      stopped = true;
      into |= qd[i] < 0.0;
    }
  }
  if (!into) return stopped;
  // M⁻¹ at the new posture (work.M is overwritten with it; the factor stays in work.llt)
  chainKinematics(chain, work, q);
  chainMassMatrix(chain, work);
  work.llt.compute(work.M);
  work.M.setIdentity();
  work.llt.solveInPlace(work.M);
  const ChainMat& Minv = work.M;
  // +1: on the upper stop, −1: on the lower one, 0: free
  std::array<int, kMaxChainJoints> sides{};
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = chain.joints[i];
    sides[static_cast<std::size_t>(i)] = q[i] >= j.q_max ? 1 : (q[i] <= j.q_min ? -1 : 0);
  }
  auto side = [&](int i) { return sides[static_cast<std::size_t>(i)]; };
  // the stops that push (control/joint_stops.hpp: the plastic impact's active set)
  std::array<bool, kMaxChainJoints> in{};
  projectOntoStops(Minv, std::span<const int>(sides.data(), static_cast<std::size_t>(n)), qd, in);
  for (int i = 0; i < n; ++i)  // round-off only (the set above is exact)
    if (side(i) * qd[i] > 0.0) qd[i] = 0.0;
  return true;
}

ChainLoop makeChainLoop(const ChainScenario& sc) {
  const Chain& chain = *sc.chain;
  const int n = chain.dof;
  ChainLoop l;
  l.control = makeChainImpedanceData(chain);
  l.plant = makeChainData(chain);
  for (ChainVec* v : {&l.q, &l.qd, &l.commanded, &l.tau, &l.qdd, &l.q0, &l.v0, &l.a2, &l.a3, &l.a4,
                      &l.qt, &l.vt})
    *v = ChainVec::Zero(n);
  l.q = sc.start_q;
  l.whole_arm = sc.hasShapes();
  l.obstacles = movingShapes(sc.obstacles);
  if (l.whole_arm) {
    std::vector<ChainVec> reference;
    if (sc.home.size() == n) reference.push_back(sc.home);
    l.arm = makeArmRepulsionModel(chain, l.obstacles.size(), reference, selfPairNear(sc));
    l.arm_data = makeArmRepulsionData(chain, l.arm);
    l.repel = (sc.repulsion.obstacles.enabled && !l.obstacles.empty()) ||
              (sc.repulsion.self.enabled && !l.arm.self_pairs.empty());
  }
  l.joint_repel = sc.joint_limit_repulsion.enabled;
  l.joint_limits = makeJointLimitRepulsionData(chain);
  l.detect_traps = l.whole_arm && sc.repulsion.obstacles.enabled && !l.obstacles.empty();
  l.navigation = makeArmNavigationState(chain, l.obstacles.size());
  l.nav_params.law = sc.navigation;
  l.nav_params.range = sc.repulsion.obstacles.range;
  l.nav_params.tolerance = sc.tolerance;
  l.nav_params.stiffness = sc.controller.stiffness;
  l.nav_params.singular_threshold = sc.repulsion.singular_threshold;
  l.nav_params.max_damping2 = sc.repulsion.max_damping2;
  l.nav_params.every_held_link = sc.navigation_every_held_link;
  l.stop_model = sc.joint_stops && sc.stop_model;
  l.lock = makeJointLock(n);
  l.nav_params.stall_by_progress = sc.navigation_stall_by_progress;
  l.nav_params.link_attraction = sc.navigation_link_attraction;
  if (sc.target_orientation)
    l.target.orientation = ChainOrientationTarget{sc.target_orientation->normalized().toRotationMatrix(),
                                                  Vec3::Zero(), Vec3::Zero()};
  return l;
}

void chainControl(const ChainScenario& sc, ChainLoop& l, double t, ChainStepRecord& out) {
  const Chain& chain = *sc.chain;
  const int n = chain.dof;
  l.target.position = sc.target.positionAt(t);
  l.target.velocity = sc.target.velocityAt(t);
  l.target.acceleration = targetAcceleration(sc.target, t);
  // The terms only: the torque is clipped or rescaled once, below, with the repulsion's.
  // Between the model terms and the task: the joints held on their stops, from this state and
  // the torque the arm was last given (l.tau, not yet overwritten), once for every part.
  chainImpedanceModel(chain, l.control, l.q, l.qd);
  const JointLock* lock =
      l.stop_model && lockJointStops(chain, l.control.model, l.q, l.qd, l.tau, l.lock) ? &l.lock
                                                                                       : nullptr;
  chainImpedanceTask(chain, sc.controller, l.control, l.q, l.qd, l.target, lock);
  const ChainImpedanceData& c = l.control;

  // The whole arm: repulsion (its torque added before the actuators' clip) and the clearances.
  if (l.whole_arm) {
    if (l.repel)
      armRepulsionTorque(chain, l.arm, sc.repulsion, l.arm_data, c.model, l.qd, l.obstacles, t,
                         lock);
    else
      poseArm(chain, l.arm, l.arm_data, c.model);
    armClearance(l.arm, l.arm_data, l.obstacles, t);
  }
  if (l.detect_traps) navigationStep(sc, l, t, lock);
  // The joints kept off their limits (the same state, model terms and lock as the repulsion).
  if (l.joint_repel)
    jointLimitRepulsionTorque(chain, sc.joint_limit_repulsion, l.joint_limits, c.model, l.q, l.qd,
                              lock);

  std::uint32_t flags = 0;
  l.commanded = c.tau_task + c.tau_bias + c.tau_null + c.tau_limits;  // before the controller's clip
  if (l.repel) l.commanded += l.arm_data.tau;
  if (l.detect_traps) l.commanded += l.navigation.tau;  // a link episode's force (else 0)
  if (l.joint_repel) l.commanded += l.joint_limits.tau;
  const bool rescale = sc.controller.saturation == Saturation::rescale;
  if (!l.commanded.allFinite() || !c.tau.allFinite() || (rescale && !c.tau_force.allFinite())) {
    flags |= kFlagClamped;
    l.commanded.setZero();
    l.tau.setZero();
  } else {
    if (rescale) {
      // Cartesian Rescaling: the command, the null space, the repulsions (whole-arm, joint-limit)
      // and a held link's force scale together by one α (chain_impedance.hpp); the command is
      // then within the limits.
      l.tau.setZero();  // here: the torques that scale with the command beside τ_force + τ_null
      if (l.repel) l.tau += l.arm_data.tau;
      if (l.detect_traps) l.tau += l.navigation.tau;
      if (l.joint_repel) l.tau += l.joint_limits.tau;
      chainRescaleTorque(chain, l.control, l.tau, l.commanded);
      if (c.rescaled) flags |= kFlagRescaled;
      if (c.bias_saturated) flags |= kFlagBiasSaturated;
    }
    for (int i = 0; i < n; ++i) {
      const double lim = chain.joints[i].effort_limit;
      // the actuators can never do more
      l.tau[i] = std::clamp(l.repel || l.joint_repel || rescale ? l.commanded[i] : c.tau[i],
                            -lim, lim);
      if (std::abs(l.commanded[i]) > lim * (1.0 + 1e-12)) flags |= kFlagSaturated;
    }
  }
  if (c.lambda2 > 0.0) flags |= kFlagSingular;
  if (c.limits_active) flags |= kFlagJointLimit;

  out.x = c.x;
  out.target = l.target.position;
  out.q = l.q;
  out.qd = l.qd;
  out.tau = l.tau;
  out.mode = l.navigation.nav.mode;
  if (l.navigation.trap_now) flags |= kFlagTrap;
  out.has_obstacles = !sc.obstacles.empty();
  out.clearance = 0.0;
  out.sensed.setZero();
  out.closest_link = {};
  out.has_self = l.whole_arm && !l.arm.self_pairs.empty();
  out.self_clearance = out.has_self ? l.arm_data.self_clearance : 0.0;
  if (out.has_obstacles && l.whole_arm) {
    const ArmRepulsionData& a = l.arm_data;
    const auto i = static_cast<std::size_t>(a.closest_shape);
    const auto k = static_cast<std::size_t>(a.closest_obstacle);
    out.clearance = a.clearance;
    out.sensed = geometry::signedDistance(a.posed[i], a.obstacles[k]).point_b;
    out.closest_link = chain.shapes[i].link;
    if (a.clearance < 0.0) flags |= kFlagInsideObstacle;
  } else if (out.has_obstacles) {
    double best = std::numeric_limits<double>::infinity();
    for (const ChainObstacle& ob : sc.obstacles) {
      const auto* sp = std::get_if<geometry::Sphere>(&ob.shape.shape);
      if (sp && !ob.moving()) {  // as for the thesis arms
        const double d = (c.x - sp->center).norm() - sp->radius;
        if (d < best) {
          best = d;
          const Vec3 r = c.x - sp->center;
          const double rn = r.norm();
          out.sensed = sp->center + (rn > 0.0 ? Vec3(r / rn) : Vec3::UnitZ()) * sp->radius;
        }
      } else {
        const geometry::DistanceResult d = geometry::signedDistance(
            geometry::Sphere{c.x, 0.0}, geometry::shapeAt(ob.shape, t));
        if (d.distance < best) {
          best = d.distance;
          out.sensed = d.point_b;
        }
      }
    }
    out.clearance = best;
    if (best < 0.0) flags |= kFlagInsideObstacle;
  }
  out.has_orientation = c.pose_task;
  if (c.pose_task) {
    out.quat = quaternionFromRotation(c.model.tool_R);
    out.target_quat = quaternionFromRotation(l.target.orientation->rotation);
    out.rot_error = c.pose.rotation_angle;
  }
  out.flags = flags;
}

void chainAdvance(const ChainScenario& sc, ChainLoop& l) {
  const Chain& chain = *sc.chain;
  const double dt = sc.dt;
  // The controller's model is the plant's: with full compensation its mass-matrix factor and
  // bias at this state are the plant's, so q̈ comes without another dynamics evaluation.
  if (sc.controller.gravity && sc.controller.coriolis) {
    chainAccelerationFromTerms(chain, l.control.model, l.qd, l.tau);
    l.qdd = l.control.model.qdd;
  } else {
    plantAcceleration(chain, l.plant, l.q, l.qd, l.tau, l.qdd);
  }
  switch (sc.integrator) {
    case Integrator::euler:
      l.q = l.q + l.qd * dt + 0.5 * l.qdd * dt * dt;
      l.qd = l.qd + l.qdd * dt;
      break;
    case Integrator::semi_implicit:
      l.qd = l.qd + l.qdd * dt;
      l.q = l.q + l.qd * dt;
      break;
    case Integrator::rk4: {
      l.q0 = l.q;
      l.v0 = l.qd;
      // stage 2
      l.qt = l.q0 + 0.5 * dt * l.v0;
      l.vt = l.v0 + 0.5 * dt * l.qdd;
      plantAcceleration(chain, l.plant, l.qt, l.vt, l.tau, l.a2);
      l.a4 = l.vt;  // v2, kept for the sums below (a4 is written last)
      // stage 3
      l.qt = l.q0 + 0.5 * dt * l.a4;
      l.vt = l.v0 + 0.5 * dt * l.a2;
      plantAcceleration(chain, l.plant, l.qt, l.vt, l.tau, l.a3);
      // q' = q0 + dt/6 (v1 + 2 v2 + 2 v3 + v4), v4 = v0 + dt a3
      l.q = l.q0 + (dt / 6.0) * (l.v0 + 2.0 * l.a4 + 2.0 * l.vt + (l.v0 + dt * l.a3));
      // stage 4
      l.qt = l.q0 + dt * l.vt;
      l.vt = l.v0 + dt * l.a3;
      plantAcceleration(chain, l.plant, l.qt, l.vt, l.tau, l.a4);
      l.qd = l.v0 + (dt / 6.0) * (l.qdd + 2.0 * l.a2 + 2.0 * l.a3 + l.a4);
      break;
    }
  }
}

namespace {

// The joint speeds of one state against the joints' velocity limits (RunMetrics::
// max_joint_speed_ratio ..); joints without a limit (infinite) are left out.
void observeJointSpeeds(const Chain& chain, const ChainVec& qd, RunMetrics& m) {
  double peak = -1.0;
  int joint = -1;
  for (int i = 0; i < chain.dof; ++i) {
    const double limit = chain.joints[i].velocity_limit;
    if (!std::isfinite(limit)) continue;
    const double ratio = std::abs(qd[i]) / limit;
    if (ratio > peak) {
      peak = ratio;
      joint = i;
    }
  }
  if (joint < 0) return;
  if (!m.max_joint_speed_ratio || peak > *m.max_joint_speed_ratio) {
    m.max_joint_speed_ratio = peak;
    m.max_joint_speed_joint = joint;
  }
  if (peak > 1.0) ++m.joint_speed_limit_steps;
}

}  // namespace

long recordedRows(const ChainScenario& sc) {
  const long n_steps = stepCount(sc.duration, sc.dt);
  const long every = std::max(1, sc.record_every);
  return n_steps / every + 1 + (n_steps % every != 0 ? 1 : 0);
}

ChainSimResult simulate(const ChainScenario& sc, const std::function<void(double)>& progress) {
  ChainSimResult res;
  res.records.reserve(static_cast<std::size_t>(recordedRows(sc) + 1));
  VectorSink sink(res.records);
  SimOptions options;
  options.progress = progress;
  res.metrics = simulate(sc, sink, options);
  return res;
}

RunMetrics simulate(const ChainScenario& sc, ChainTrajectorySink& sink, const SimOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Chain& chain = *sc.chain;
  const int n = chain.dof;
  const std::function<void(double)>& progress = options.progress;

  RunMetrics m;
  const long n_steps = stepCount(sc.duration, sc.dt);
  const int every = std::max(1, sc.record_every);
  m.max_abs_torque.assign(static_cast<std::size_t>(n), 0.0);
  m.max_commanded_torque.assign(static_cast<std::size_t>(n), 0.0);

  PathMetrics<3> path(sc.target, sc.start_x, sc.dt, n_steps, m);

  ChainLoop loop = makeChainLoop(sc);
  ChainStepRecord rec;
  const long progress_every = std::max(1L, n_steps / 200);
  const std::string hint = blowUpHint(sc.target);

  for (long k = 0; k <= n_steps; ++k) {
    const double t = static_cast<double>(k) * sc.dt;
    chainControl(sc, loop, t, rec);
    rec.t = t;
    const bool clamped = (rec.flags & kFlagClamped) != 0;
    if (clamped) {
      m.status = 3;
      m.error = RunError{k, t, "the controller's torque is not finite (gains too large?)"};
    }
    if (rec.flags & kFlagSaturated) m.torque_limit_exceeded = true;
    if (rec.mode == ControlMode::navigation && k < n_steps && !clamped) m.navigation_time += sc.dt;
    for (int i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      m.max_commanded_torque[u] = std::max(m.max_commanded_torque[u], std::abs(loop.commanded[i]));
      m.max_abs_torque[u] = std::max(m.max_abs_torque[u], std::abs(loop.tau[i]));
      m.max_joint_limit_excursion = std::max({m.max_joint_limit_excursion,
                                              loop.q[i] - chain.joints[i].q_max,
                                              chain.joints[i].q_min - loop.q[i]});
    }
    for (int b = 0; b < kFlagCount; ++b)
      if (rec.flags & (1u << b)) ++m.flag_steps[static_cast<std::size_t>(b)];
    observeJointSpeeds(chain, loop.qd, m);

    const Vec3& x = rec.x;
    const double err = (x - rec.target).norm();
    // "reached" needs both tolerances when the target has an orientation
    const bool pose_ok = !rec.has_orientation || rec.rot_error <= sc.rotation_tolerance;
    path.observe(x, err, err <= sc.tolerance && pose_ok, t, m);
    if (rec.has_orientation) m.final_rotation_error = rec.rot_error;
    if (rec.has_obstacles)
      m.min_clearance = m.min_clearance ? std::min(*m.min_clearance, rec.clearance) : rec.clearance;
    if (rec.has_self)
      m.min_self_clearance = m.min_self_clearance ? std::min(*m.min_self_clearance, rec.self_clearance)
                                                  : rec.self_clearance;

    if (k % every == 0 || k == n_steps || clamped) sink.record(rec);
    if (k == n_steps || clamped) break;

    chainAdvance(sc, loop);
    m.steps = k + 1;
    if (auto fault = stateFault(loop.q, loop.qd, hint)) {
      m.status = 3;
      m.error = RunError{k + 1, static_cast<double>(k + 1) * sc.dt, *fault};
      break;
    }
    if (sc.joint_stops && applyJointStops(chain, loop.plant, loop.q, loop.qd)) ++m.joint_stop_steps;
    if (progress && k % progress_every == 0)
      progress(static_cast<double>(k) / static_cast<double>(n_steps));
    if (options.stop && k % kStopPollSteps == 0 && options.stop()) {
      m.stopped = true;
      break;
    }
  }
  path.finish(m);
  m.trap_detected = loop.navigation.nav.trap_detected;
  m.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (progress && !m.stopped) progress(1.0);
  return m;
}

}  // namespace impnav
