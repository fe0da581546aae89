// The interface between impnav_bench and its Orocos KDL translation unit (kdl_bench.cpp).
//
// Plain arrays only, no Eigen: kdl_bench.cpp is compiled apart, with -DEIGEN_MAX_ALIGN_BYTES=16
// and never with -march=native (Debian's KDL and Eigen 3.4 crash on mismatched alignment
// otherwise), so no Eigen type may cross between the two.
#pragma once

#include <array>

namespace impnav::bench {

// A serial chain of revolute joints about their local z axes (impnav's Model, model.hpp).
struct KdlChainSpec {
  const char* name = "";                  // benchmark name suffix: "elbow3", "planar2"
  int dof = 0;                            // 2 or 3
  struct Joint {
    std::array<double, 9> rotation{};     // (i-1)_R_i at q_i = 0, row-major
    std::array<double, 3> origin{};       // origin of frame i in frame i-1 [m]
    double mass = 0.0;                    // body i [kg]
    std::array<double, 3> com{};          // COM in frame i [m]
    std::array<double, 9> inertia{};      // about the COM, frame i, row-major [kg m^2]
  };
  std::array<Joint, 3> joints{};
  std::array<double, 3> tool{};           // tool point in frame N-1 [m]
  std::array<double, 3> gravity{};        // base frame [m/s^2]
  // the state to time, and impnav's values there (for the setup check)
  std::array<double, 3> q{}, qd{};
  std::array<double, 9> M{};              // row-major, dof x dof
  std::array<double, 3> coriolis{}, gravity_torque{};
  std::array<double, 9> J{};              // tool position Jacobian, row-major, dof x dof
};

// Registers BM_KDL_<name>_MCGJ (ChainDynParam: M, C q̇, G; ChainJntToJacSolver: J), and the four
// parts on their own. Each checks KDL's values against the spec's impnav values first.
void registerKdlBenchmarks(const KdlChainSpec& spec);

}  // namespace impnav::bench
