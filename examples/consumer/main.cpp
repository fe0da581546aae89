#include <cstdio>

#include <impnav/model/kinematics.hpp>

int main() {
  const auto arm = impnav::elbow3Model();
  const impnav::Vec<3> x = impnav::toolPosition(arm, impnav::Vec<3>(0.3, -0.7, 1.1));
  std::printf("elbow3 tool point: %.6f %.6f %.6f\n", x[0], x[1], x[2]);
  return 0;
}
