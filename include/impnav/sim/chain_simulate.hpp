// The closed loop of an arm from a file (sim/chain_scenario.hpp): sense → chain impedance
// (control/chain_impedance.hpp) + whole-arm repulsion (control/arm_repulsion.hpp: every link
// shape against every obstacle at the step's time, and the self pairs) + joint-limit repulsion
// (control/joint_limit_repulsion.hpp, when enabled) → actuators (clipped to the joints' effort limits) → chain forward
// dynamics (the true model, model/chain_forward_dynamics.hpp) → integrate → joint stops → check.
//
// The same loop as the thesis arms' (sim/simulate.hpp): the same integrators, the same joint
// stops, the same metrics (RunMetrics), the same blow-up handling (a state that stops being finite,
// or a joint rate beyond kMaxJointRate, ends the run with status 3 and a reason; a non-finite
// torque is replaced by 0 and flagged `clamped`; nothing non-finite is recorded), the same
// streaming sink and stop / progress options. The controller's model is the plant's: its mass
// matrix factor and bias at the step's state give the plant's acceleration (one dynamics
// evaluation a step; rk4 adds three).
//
// A step (chainControl + chainAdvance on a ChainLoop made once) allocates nothing.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "impnav/control/arm_navigation.hpp"
#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/chain_impedance.hpp"
#include "impnav/control/joint_limit_repulsion.hpp"
#include "impnav/control/joint_stops.hpp"
#include "impnav/control/navigation.hpp"
#include "impnav/core/rotation.hpp"
#include "impnav/sim/chain_scenario.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav {

struct ChainStepRecord {
  double t = 0.0;                       // [s]
  Vec3 x = Vec3::Zero();                // tool point [m]
  Vec3 target = Vec3::Zero();           // target point [m]
  ChainVec q, qd, tau;                  // joints [rad], rates [rad/s], applied τ [N m] (n each)
  bool has_obstacles = false;
  // With collision shapes (Chain::shapes): the smallest distance between any link shape and any
  // obstacle (negative: penetration depth), and the obstacle's point of that closest pair;
  // without: the tool point's distance to the nearest obstacle and its closest surface point.
  double clearance = 0.0;               // [m] (when has_obstacles)
  Vec3 sensed = Vec3::Zero();           // [m] (when has_obstacles)
  // The link (its name in the file) of the closest pair; points into the scenario's chain
  // (empty without collision shapes).
  std::string_view closest_link;
  bool has_self = false;                // the arm has self pairs (collision shapes)
  double self_clearance = 0.0;          // the smallest distance of any two self pairs [m]
  ControlMode mode = ControlMode::impedance;
  std::uint32_t flags = 0;              // StepFlag bits
  // With an orientation in the target (6-D pose impedance, docs/poses.md):
  bool has_orientation = false;
  Quat quat = Quat(1.0, 0.0, 0.0, 0.0);         // tool frame [w, x, y, z] (w ≥ 0), base frame
  Quat target_quat = Quat(1.0, 0.0, 0.0, 0.0);  // target orientation [w, x, y, z]
  double rot_error = 0.0;               // angle between them, |log(R_d Rᵀ)| ∈ [0, π] [rad]
};

class ChainTrajectorySink {
 public:
  virtual ~ChainTrajectorySink() = default;
  virtual void record(const ChainStepRecord& row) = 0;
};

struct ChainSimResult {
  std::vector<ChainStepRecord> records;
  RunMetrics metrics;
};

// The loop's workspace, sized once for the scenario's chain.
struct ChainLoop {
  ChainImpedanceData control;   // the controller's workspace (its model data: M, bias at q, q̇)
  ChainData plant;              // the plant's own evaluations (rk4, partial compensation)
  ChainTarget target;           // x_d, ẋ_d, ẍ_d at the step's time
  ChainVec q, qd;               // state [rad], [rad/s]
  ChainVec commanded, tau;      // the controller's torque before / after the actuators' clip [N m]
  ChainVec qdd;                 // plant acceleration at the start of the step [rad/s^2]
  ChainVec q0, v0, a2, a3, a4, qt, vt;  // rk4 stages
  // Whole-arm repulsion and clearance (arms with collision shapes, docs/whole-arm.md):
  bool whole_arm = false;                       // the chain has collision shapes
  bool repel = false;                           // a repulsion law acts (obstacles or self)
  std::vector<geometry::MovingShape> obstacles; // the scenario's obstacles, in order
  ArmRepulsionModel arm;                        // shapes, bounds, self pairs
  ArmRepulsionData arm_data;                    // the step's poses, contacts, torque
  // Joint-limit repulsion (control/joint_limit_repulsion.hpp), with scenario.joint_limit_repulsion:
  bool joint_repel = false;                     // the law is enabled
  JointLimitRepulsionData joint_limits;         // its torque (added as the whole-arm repulsion's)
  // Trap detection and escape (control/arm_navigation.hpp): with the obstacle repulsion on.
  bool detect_traps = false;                    // obstacles and their repulsion
  ArmNavigationParams nav_params;               // the scenario's navigation, R, tolerance, K
  ArmNavigationState navigation;                // the episode's state and the step's force
  // The joints held on their stops (control/joint_stops.hpp), decided once a step from the state
  // and the torque of the last step (tau), given to the impedance, repulsion and navigation.
  bool stop_model = false;                      // scenario.joint_stops && scenario.stop_model
  JointLock lock;
};

ChainLoop makeChainLoop(const ChainScenario& scenario);

// The control part of a step at time t and the state (loop.q, loop.qd): loop.commanded, loop.tau
// and the record (everything but t's bookkeeping of the caller). Allocates nothing.
void chainControl(const ChainScenario& scenario, ChainLoop& loop, double t, ChainStepRecord& out);

// Advances (loop.q, loop.qd) by the scenario's dt with loop.tau held (after chainControl at that
// state). Allocates nothing.
void chainAdvance(const ChainScenario& scenario, ChainLoop& loop);

// The joint stops simulate() applies after each step (with scenario.joint_stops): a joint past
// its limit is put back on it, and the joints' rates get the plastic impulse of the stops: the
// impulse τ̂ acting on the stopped joints only (q̇ ← q̇ + M⁻¹ τ̂, each stop's impulse pushing
// inward) that leaves no stopped joint moving outward: the projection of q̇ in the metric M onto
// {q̇_A = 0} for the active set A of stops that push (found by adding a stop joint that moves
// outward and dropping one whose impulse would pull). A projection in the metric M never raises
// ½ q̇ᵀ M q̇, so a stop never adds energy; the other joints get the stop's reaction, as a real
// mechanical stop gives them. (Zeroing q̇_i alone,
// the law before, leaves the rest of the arm moving as if joint i still moved and can raise
// ½ q̇ᵀ M q̇: by 11 W in the Panda trap scene box 24 with joint 2 on its stop, docs/trap-escape.md.)
// `work` holds M at the new q (its kinematics, M and factor are overwritten; the loop's
// `plant`). True if a stop acted. Allocates nothing.
bool applyJointStops(const Chain& chain, ChainData& work, ChainVec& q, ChainVec& qd);

// Runs the scenario, streaming each recorded row to `sink` (the first step, every
// record_every-th, the last, and a failing step).
RunMetrics simulate(const ChainScenario& scenario, ChainTrajectorySink& sink,
                    const SimOptions& options = {});

// Runs the scenario keeping every recorded row in memory (library users, tests).
ChainSimResult simulate(const ChainScenario& scenario,
                        const std::function<void(double)>& progress = {});

// The number of rows a run records when it reaches its end (header not counted).
long recordedRows(const ChainScenario& scenario);

}  // namespace impnav
