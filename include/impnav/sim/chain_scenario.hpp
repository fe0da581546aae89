// A scenario of an arm from a file (a URDF / MJCF, or a bundled robots/panda.urdf, ur5e.urdf) as
// plain data: the chain, the resolved start, the target, the obstacles, the controller and the
// simulation settings. chainSimulate (sim/chain_simulate.hpp) runs it; io/scenario.hpp loads one
// from a file (the section `robot: {model: panda | ur5e}` or `robot: {file: ...}`); code may also
// build one by hand (docs/arms-from-files.md, docs/scenario-format.md).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/chain_impedance.hpp"
#include "impnav/control/joint_limit_repulsion.hpp"
#include "impnav/control/params.hpp"
#include "impnav/control/target.hpp"
#include "impnav/core/types.hpp"
#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain.hpp"
#include "impnav/sim/integrators.hpp"

namespace impnav {

// `controller.orientation` as read: the gains of the tool frame's orientation (6-D impedance when
// the target has an orientation, docs/poses.md); the controller uses their copy in
// ChainScenario::controller.orientation.
struct ChainOrientationGains {
  bool given = false;        // the key was in the file
  double stiffness = 4.0;    // [1/s^2]
  double damping = 4.0;      // [1/s]
};

// One obstacle of `obstacles`: a sphere, box, capsule, cylinder or plane (half-space), in the
// base frame at t = 0, moving at a constant velocity (docs/scenario-format.md). Its place in the
// file's list is `index`; `label` ("obstacles[2]") is how messages and outputs name it.
struct ChainObstacle {
  geometry::MovingShape shape;   // the shape at t = 0 [m] and its velocity [m/s]
  int index = 0;                 // position in the file's `obstacles` list
  std::string label;             // "obstacles[<index>]"
  geometry::ShapeKind kind() const { return geometry::kindOf(shape.shape); }
  bool moving() const { return shape.velocity != Vec3::Zero(); }
};

// A chain obstacle from a shape (label from the index).
ChainObstacle chainObstacle(const geometry::Shape& shape, int index,
                            const Vec3& velocity = Vec3::Zero());

// The obstacles' moving shapes, in order (the span armRepulsionTorque takes).
std::vector<geometry::MovingShape> movingShapes(const std::vector<ChainObstacle>& obstacles);

struct ChainScenario {
  std::string name;          // `name`, default: the file's stem
  std::string description;   // `description`
  std::string source;        // the scenario file it came from ("" when built in code)

  // The arm. `robot` is what summary.json says: the bundled name ("panda", "ur5e") or the
  // file's stem; robot_file the URDF / MJCF it was read from.
  std::string robot;
  std::string robot_file;
  std::shared_ptr<const Chain> chain;  // the plant and the controller's model (never null)
  bool joint_stops = true;   // `robot.joint_stops`: inelastic stops at the joint limits
  // `controller.joint_stops` (true | false; true needs robot.joint_stops): with joint_stops, the
  // controller's model has them too: a joint on its stop that the torque pushes outward is locked in the impedance, the
  // repulsion and the navigation (control/joint_stops.hpp; docs/trap-escape.md, "Collisions").
  // Off by default.
  bool stop_model = false;
  ChainVec home;             // `robot.home` [rad] (empty: none): the IK seed

  ChainVec start_q;          // resolved start joints (n) [rad] (IK when `start` is a point)
  Vec3 start_x = Vec3::Zero();  // the start tool point [m]
  Target<3> target;          // `target` (position and motion)
  // `target.orientation` as a unit quaternion (w, x, y, z), base frame; absent: position only.
  // With it the controller holds the full pose (6-D, control/chain_pose_impedance.hpp).
  std::optional<Eigen::Quaterniond> target_orientation;
  std::vector<ChainObstacle> obstacles;  // `obstacles` (any shape, static or moving)

  // `controller`: stiffness, damping, joint_limit_damping, nullspace {posture, stiffness,
  // damping}, orientation {stiffness, damping} (in controller.orientation), compensation
  // {gravity, coriolis}.
  ChainImpedanceParams controller;
  ChainOrientationGains orientation_gains;  // `controller.orientation`
  // Whole-arm repulsion (control/arm_repulsion.hpp, docs/whole-arm.md):
  //   repulsion.obstacles = `controller.repulsion {gain, range, damping}` (Ko, R, Bo as for the
  //   thesis arms, acting on every link's collision shapes; enabled when the key is given);
  //   repulsion.self = `controller.self_collision` (true | false | {gain, range, damping}; on by
  //   default for an arm with collision geometry, with the defaults below);
  //   repulsion.coupling = `controller.repulsion.coupling` (summed | stacked).
  ArmRepulsionParams repulsion = defaultArmRepulsion();
  // `controller.navigation {gain, trap_speed, trap_time}` (control/arm_navigation.hpp,
  // docs/trap-escape.md): trap escape for the whole arm (enabled when the key is given; it needs
  // controller.repulsion). Traps are detected (trap_detected) with the default trap_speed and
  // trap_time whenever the obstacle repulsion acts, as for the thesis arms.
  NavigationParams navigation;
  // `controller.navigation.held_links` (closest | every): every = the link episode's force on
  // every body within R of the holder (ArmNavigationParams::every_held_link), off by default.
  bool navigation_every_held_link = false;
  // `controller.navigation.stall` (speed | progress): progress = a stall is also an episode's point
  // without net progress over trap_time (ArmNavigationParams::stall_by_progress), off by default.
  bool navigation_stall_by_progress = false;
  // `controller.navigation.link_attraction` (true | false): a link episode keeps the tool's
  // attraction (ArmNavigationParams::link_attraction), on by default; off: the tool's target at
  // rest where it is.
  bool navigation_link_attraction = true;

  // Joint-limit repulsion (control/joint_limit_repulsion.hpp): every revolute joint repelled
  // from its limits within Rq, {enabled, Kq [1/(rad s^2)], Rq [rad], Bq [1/s]}; the key
  // `controller.joint_limit_repulsion` (true | false | {gain, range, damping}). Off by default.
  RepulsionParams joint_limit_repulsion = defaultJointLimitRepulsion();

  static ArmRepulsionParams defaultArmRepulsion() {
    ArmRepulsionParams p;
    p.self = {false, 3000.0, 0.03, 10.0};  // Ko [1/(m s^2)], R [m], Bo [1/s]
    return p;
  }

  double dt = 0.004;                // `simulation.dt` [s] (the defaults are the thesis arms')
  double duration = 15.0;           // `simulation.duration` [s]
  Integrator integrator = Integrator::euler;  // `simulation.integrator`
  int record_every = 1;             // `simulation.record_every`

  double tolerance = 0.002;         // `success.tolerance` [m]
  double rotation_tolerance = 0.01; // `success.rotation_tolerance` [rad] (with an orientation)

  int dof() const { return chain ? chain->dof : 0; }
  // The arm has collision shapes (Chain::shapes): clearance is the whole arm's.
  bool hasShapes() const { return chain && !chain->shapes.empty(); }
};

// The distance below which a self pair at a reference posture (zero, robot.home) is left out
// (makeArmRepulsionModel's `near`): twice the self range R when self-collision is on — such a
// pair is kinematically always near (the UR5e's base and upper arm, ~1 cm apart whatever the
// joints; its wrist 1 and wrist 3, 2–4 cm) and would push at rest, fighting the task — else 0.
double selfPairNear(const ChainScenario& s);

}  // namespace impnav
