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

#include "impnav/control/chain_impedance.hpp"
#include "impnav/control/target.hpp"
#include "impnav/core/types.hpp"
#include "impnav/geometry/sphere.hpp"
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
  ChainVec home;             // `robot.home` [rad] (empty: none): the IK seed

  ChainVec start_q;          // resolved start joints (n) [rad] (IK when `start` is a point)
  Vec3 start_x = Vec3::Zero();  // the start tool point [m]
  Target<3> target;          // `target` (position and motion)
  // `target.orientation` as a unit quaternion (w, x, y, z), base frame; absent: position only.
  // With it the controller holds the full pose (6-D, control/chain_pose_impedance.hpp).
  std::optional<Eigen::Quaterniond> target_orientation;
  std::vector<Obstacle<3>> obstacles;  // `obstacles` (spheres)

  // `controller`: stiffness, damping, joint_limit_damping, nullspace {posture, stiffness,
  // damping}, orientation {stiffness, damping} (in controller.orientation), compensation
  // {gravity, coriolis}.
  ChainImpedanceParams controller;
  ChainOrientationGains orientation_gains;  // `controller.orientation`

  double dt = 0.004;                // `simulation.dt` [s] (the defaults are the thesis arms')
  double duration = 15.0;           // `simulation.duration` [s]
  Integrator integrator = Integrator::euler;  // `simulation.integrator`
  int record_every = 1;             // `simulation.record_every`

  double tolerance = 0.002;         // `success.tolerance` [m]
  double rotation_tolerance = 0.01; // `success.rotation_tolerance` [rad] (with an orientation)

  int dof() const { return chain ? chain->dof : 0; }
};

}  // namespace impnav
