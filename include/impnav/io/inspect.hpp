// One state of an arm's plant, as `impnav inspect` reports it and the Python module returns it:
// the tool point x, its Jacobian J and J̇ q̇, the mass matrix M, the bias C q̇ + G and the forward
// dynamics q̈; for chain arms also the tool frame's rotation R and angular Jacobian Jr
// (docs/scenario-format.md, "impnav inspect").
//
// The arm is a built-in one (elbow3, planar2), a bundled chain arm (panda, ur5e) or a URDF / MJCF
// file (model/chain_loader.hpp). Every problem throws impnav::Error with the message the CLI
// prints (its options named as --q, --gravity, ...).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Dense>

#include "impnav/model/chain.hpp"
#include "impnav/model/model.hpp"

namespace impnav {

struct InspectArmOptions {
  std::string robot;                           // elbow3 | planar2 | panda | ur5e | a file
  std::string tool;                            // arms from files: the tool link ("" = the end link)
  std::optional<std::vector<double>> gravity;  // [m/s^2]: 3 values, 2 (in the plane) for planar2
  double payload = 0.0;                        // point mass at the tool point [kg]
  double viscous = 0.0;                        // viscous friction of every joint [N m s/rad]
  double coulomb = 0.0;                        // Coulomb friction of every joint [N m]
};

// The keys of the JSON object, with the shapes (n joints, d = 2 for planar2, else 3).
struct InspectResult {
  Eigen::VectorXd x;        // d      tool point [m]
  Eigen::MatrixXd J;        // d x n  tool-point Jacobian [m/rad]
  Eigen::VectorXd Jdot_qd;  // d      J̇ q̇ [m/s^2]
  Eigen::MatrixXd M;        // n x n  mass matrix [kg m^2]
  Eigen::VectorXd bias;     // n      C(q, q̇) q̇ + G(q) [N m]
  Eigen::VectorXd qdd;      // n      M⁻¹ (τ − bias − friction) [rad/s^2]
  bool has_frame = false;   // chain arms: R and Jr are set
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // tool frame rotation (base frame)
  Eigen::MatrixXd Jr;       // 3 x n  tool angular Jacobian [1]
};

// An arm loaded for inspection (constant) with its workspace (changing; not for concurrent use).
class InspectArm {
 public:
  // Throws impnav::Error naming the option (--robot, --tool, --gravity, --payload, ...).
  static InspectArm load(const InspectArmOptions& options);

  int dof() const;
  int dim() const;          // coordinates of the tool point: 2 (planar2) or 3
  bool isChain() const;
  const std::string& robot() const { return robot_; }

  // q, qd, tau: dof() values each; a wrong count throws "--q: expected 3 comma-separated numbers,
  // got 2" (the option name is `q`, `qd` or `tau`); a result that is not finite throws too.
  InspectResult inspect(std::span<const double> q, std::span<const double> qd,
                        std::span<const double> tau) const;

  // The size check above, for callers that build q, qd, tau themselves.
  void checkCount(std::size_t count, const char* option) const;

 private:
  struct ChainArm {
    Chain chain;
    mutable ChainData data;
  };
  std::string robot_;
  std::variant<Model<2>, Model<3>, ChainArm> arm_;
  explicit InspectArm(std::string robot, std::variant<Model<2>, Model<3>, ChainArm> arm)
      : robot_(std::move(robot)), arm_(std::move(arm)) {}
};

}  // namespace impnav
