// The constant model of an arm: a serial chain of revolute joints with rigid bodies.
//
// Built once from ArmParameters (parameters.hpp); every algorithm takes `const Model<N>&`.
// Frames follow the modified Denavit–Hartenberg convention of the thesis (A.1.1): frame i sits at
// joint i and rotates with it about its own z axis. A later arm is data for buildModel, not code.
#pragma once

#include <array>

#include "impnav/core/types.hpp"
#include "impnav/model/parameters.hpp"

namespace impnav {

// The structure of a chain, which decides the kinematics and dynamics kernels that fit it
// (arm_terms.hpp): the closed forms of the built-in arms for any parameters of their structure,
// else the generic recursive algorithms. Set by buildModel from the chain itself, so that what
// an arm is, is data of its Model, never its number of joints.
enum class ArmStructure {
  general,  // any serial chain of revolute joints: generic algorithms
  planar2,  // two parallel z axes in the base plane (thesis A.2.3)
  elbow3,   // a vertical base joint, then two parallel horizontal ones (thesis A.1.1)
};

template <int N>
struct Model {
  static constexpr int dof = N;

  ArmParameters<N> params;          // what the model was built from (limits, friction, kind)

  // joint i: pose of frame i in frame i-1 (frame -1 = base) at q_i = 0; joint axis = local z
  std::array<Mat3, N> joint_rotation{};  // (i-1)_R_i at q_i = 0
  std::array<Vec3, N> joint_origin{};    // origin of frame i in frame i-1 [m]

  // body i, rigidly attached to frame i (the payload is folded into the last body)
  std::array<double, N> body_mass{};     // [kg]
  std::array<Vec3, N> body_com{};        // COM in frame i [m]
  std::array<Mat3, N> body_inertia{};    // rotational inertia about the COM, frame i [kg m^2]

  Vec3 tool = Vec3::Zero();              // tool point in frame N-1 [m]
  Vec3 gravity = Vec3::Zero();           // base frame [m/s^2]

  // The structure of the chain (structureOf, arm_terms.hpp) and whether computeArmTerms uses its
  // closed-form kernels. Set by buildModel; after editing the joints or bodies of a built Model
  // by hand recompute both (closed_form = hasClosedForm(model)).
  ArmStructure structure = ArmStructure::general;
  bool closed_form = false;

  double reach = 0.0;  // sum of the link lengths [m]: the arm's reach from its shoulder, the
                       // length scale of the singularity escape (control/singularity_escape.hpp)
};

// Checks the parameters (finite, positive masses and lengths, ordered limits, ...) and builds
// the chain. Throws impnav::Error naming the offending parameter.
template <int N>
Model<N> buildModel(const ArmParameters<N>& params);

// Validation alone, for loaders that want the message before building.
template <int N>
void checkParameters(const ArmParameters<N>& params);

inline Model<2> planar2Model() { return buildModel(planar2Parameters()); }
inline Model<3> elbow3Model() { return buildModel(elbow3Parameters()); }

}  // namespace impnav
