// 02: the control loop by hand: impedance control around a sphere, the thesis' Euler plant.
#include <cstdio>
#include <vector>

#include <impnav/control/controller.hpp>
#include <impnav/model/inverse_kinematics.hpp>
#include <impnav/model/kinematics.hpp>
#include <impnav/sim/integrators.hpp>

int main() {
  using namespace impnav;
  const Model<3> arm = elbow3Model();                     // shared/spec/robots.md
  ControllerParams ctrl;                                  // K = B = 4, full compensation
  ctrl.repulsion = {true, 5000.0, 0.05, 10.0};            // on, Ko, R, Bo (thesis Fig. 4.3.4)
  Target<3> target{TargetMotion::fixed, {0.5, -0.1, 0.25}};
  const std::vector<Obstacle<3>> obstacles = {{{0.4, 0.0, 0.25}, 0.05}};
  PlantState<3> s{inverseKinematics(arm, Vec<3>(0.25, 0.25, 0.30))};
  ControlState<3> memory;
  ArmTerms<3> terms;
  for (int k = 0; k < 5000; ++k) {                        // 20 s at 4 ms (integrate advances s.t)
    const auto out = controlStep<3>(arm, ctrl, target, obstacles, s.q, s.qd, s.t, 0.004, memory, terms);
    integrate(arm, s, clipTorque(arm.params, out.tau), 0.004, Integrator::euler);
  }
  const Vec<3> x = toolPosition(arm, s.q);
  std::printf("tool point after 20 s: %.4f %.4f %.4f m\n", x[0], x[1], x[2]);
}
