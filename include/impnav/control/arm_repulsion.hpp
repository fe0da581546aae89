// Whole-arm repulsion: every collision shape of a chain arm is repelled from every obstacle
// (static or moving at a constant velocity) and from the arm's own non-adjacent links, by the
// thesis' law for the tool point (repulsion.hpp, thesis 4.2.2–3 and 4.3.1–2).
//
// For one pair — a link shape A and an obstacle B, or two link shapes A, B — with signed distance
// r (geometry/distance.hpp: witness points p_a, p_b, unit normal n from A toward B):
//   the distance as a function of the joints: ṙ = gᵀ q̇ + n · v_B,
//     g = −Jaᵀ n (+ Jbᵀ n for a link B),    Ja, Jb = position Jacobians of p_a, p_b (3 x n)
//   the force, per unit mass, pushing the distance up, for r < R:
//     f = Ko (max(r, 0) − R)² + Bo max(0, −ṙ)                                  [m/s^2]
//   (the field of the thesis along the separating direction, and the damper on the approach
//   speed relative to the obstacle only: moving away is never braked), and 0 for r >= R;
//   the torque, in the decoupled form the thesis uses for the tool (τ = Jᵀ Mx F) restricted to
//   the one direction the force acts along:
//     τ += g m f,   m = 1/a for a = gᵀ M⁻¹ g >= ε, a/ε² below (fade_singular, default)  [N m]
//   m is the mass the pair's distance coordinate has (its operational-space inertia [kg]), so
//   that alone this torque makes r̈ = f exactly, like Ẍ = Fo at the tool. Below ε (a point the
//   joints can barely move along n) it fades to 0 with a; fade_singular = false: 1/(a + λ²), λ²
//   = λmax² (1 − (a/ε)²) of chain_impedance.hpp. Inside (r < 0) the field saturates at Ko R².
//   The field is the gradient of the potential U(q) = Ko (R − r(q))³ / 3: τ_field = −m ∇U.
// Several pairs in range at once: their torques summed (default), or stacked into one task so
// that each pair's distance accelerates by its own f (PairCoupling, below).
// The thesis' tool-point case is one pair with A = the tool point; the thesis arms keep
// repulsion.hpp (their results are the regression suite).
//
// Self-collision: every pair of shapes on bodies that are neither the same nor adjacent (joined
// by one joint; the base is body −1) and that does not already touch at the reference postures
// (the zero posture, and the home posture if given) — pairs that always touch would only fight.
//
// Cost: a broad phase of bounding spheres (geometry/broad_phase.hpp) skips every pair certainly
// farther than R with one squared distance; the exact distance is computed for the rest.
// Everything is sized once (makeArmRepulsionModel / makeArmRepulsionData): the step allocates
// nothing and does no I/O.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "impnav/control/joint_stops.hpp"
#include "impnav/control/params.hpp"
#include "impnav/geometry/broad_phase.hpp"
#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain.hpp"

namespace impnav {

// How the torques of several pairs in range at once are combined.
//   summed:  each pair decoupled for itself, τ = Σ g_i m_i f_i (the law above, pair by pair).
//     Pair j then moves pair i's distance too (r̈_i = f_i + Σ_j≠i g_iᵀ M⁻¹ g_j m_j f_j).
//   stacked: the pairs in range as one task, G = [g_1 … g_k], τ = G Λ f with Λ the k x k mass
//     of the stacked distances: Λ = m(A_s), the pair mass above (faded or damped) applied to
//     the eigenvalues of the k x k matrix A_s, (A_s)_ii = a_i = gᵢᵀ M⁻¹ gᵢ and
//     (A_s)_ij = min(s_i, s_j) gᵢᵀ M⁻¹ gⱼ, s_i = (R − max(r_i, 0)) / R the pair's depth in its
//     range: two pairs are coupled as much as the shallower of them is deep. At contact and
//     inside (every s = 1) A_s = Gᵀ M⁻¹ G and the pairs' distances accelerate by exactly their
//     f's, r̈_i = f_i (where its eigenvalues are >= ε); a pair entering at r = R (s = 0) is
//     decoupled from the others (and its field is 0 there), so the torque stays continuous as
//     pairs enter and leave, Lipschitz in the distances. One pair, or pairs with
//     gᵢᵀ M⁻¹ gⱼ = 0: the summed law exactly. A_s is positive semi-definite (min(s_i, s_j) is a
//     positive semi-definite kernel; Schur's product theorem). At most kMaxStackedPairs pairs
//     (the deepest) are stacked, the rest summed. docs/whole-arm.md has what it changes.
enum class PairCoupling { summed, stacked };
inline constexpr int kMaxStackedPairs = 16;

struct ArmRepulsionParams {
  RepulsionParams obstacles;          // Ko [1/(m s^2)], R [m], Bo [1/s] against obstacles
  RepulsionParams self;               // the same law between the arm's own links
  double singular_threshold = 1e-3;   // ε on a = gᵀ M⁻¹ g [1/kg]
  double max_damping2 = 1e-3;         // λmax² [1/kg]
  // A pair the joints can barely move along its normal (a < ε): true (default) the faded mass
  // a/ε² (fadedDirectionMass), which goes to 0 with a; false the damped mass 1/(a + λ²), which is
  // largest, ~1/λmax², as a → 0 (the law before). docs/whole-arm.md ("What fails, and why") has
  // why and what it changes.
  bool fade_singular = true;
  // Several pairs in range at once (PairCoupling): summed (default) or stacked.
  PairCoupling coupling = PairCoupling::summed;
};

// The mass [kg] of a point's coordinate along a joint-space direction g, m = 1 / (a + λ²) with
// a = gᵀ M⁻¹ g [1/kg] and the variable damping of chain_impedance.hpp, λ² = λmax² (1 − (a/ε)²)
// below ε (0 above): the repulsion's per-pair mass, and the navigation's link force's.
double dampedDirectionMass(double a, double singular_threshold, double max_damping2);

// The faded mass [kg] of a point's coordinate along g: 1/a for a >= ε, a/ε² below (continuous at
// ε, 0 at a = 0). A pair's field stores up to m Ko R³/3 of energy (the potential m U); with the
// damped mass that is largest exactly where the joints cannot move the point along the normal
// (m → 1/λmax² as a → 0, 125 J at Ko = 3000, R = 5 cm, λmax² = 1e-3), energy that then goes into
// joint motion that hardly separates the pair. The faded mass stores at most a/ε² · Ko R³/3
// there, and pushes a point that cannot move not at all.
double fadedDirectionMass(double a, double singular_threshold);

// Two of the arm's shapes (indices into Chain::shapes).
struct ShapePair {
  int a = -1;
  int b = -1;
};

// Why a pair of shapes takes no part in self-collision.
enum class SelfPairExclusion { none, same_body, adjacent_bodies, touching_at_reference };
const char* toString(SelfPairExclusion why);

// The constant part, built once for a chain and the largest number of obstacles.
struct ArmRepulsionModel {
  std::vector<geometry::LinkShape> shapes;  // every Chain::shapes entry, in its body frame
  std::vector<int> body;                    // its body (−1 = base)
  std::vector<geometry::Bound> bounds;      // its bounding sphere, body frame
  std::vector<ShapePair> self_pairs;        // the pairs that repel each other
  std::size_t max_obstacles = 0;
};

// `reference` postures (n each; the zero posture is always one): the self pairs that touch
// (distance <= near, default 0) at any of them are excluded. The scenario path passes the self
// range R as `near`: a pair already within R at a reference posture (the UR5e's base and upper
// arm are ~1 cm apart whatever the joints) would push at rest and fight the task.
ArmRepulsionModel makeArmRepulsionModel(const Chain& chain, std::size_t max_obstacles,
                                        std::span<const ChainVec> reference = {},
                                        double near = 0.0);

// Why the pair (a, b) is excluded (or none), at the reference postures.
SelfPairExclusion selfPairExclusion(const Chain& chain, int a, int b,
                                    std::span<const ChainVec> reference = {}, double near = 0.0);

// One pair within range in the last step.
struct ArmContact {
  int shape = -1;          // the link shape A
  int other = -1;          // the obstacle index, or the link shape B (self)
  bool self = false;
  double distance = 0.0;   // r [m]
  double force = 0.0;      // f [m/s^2]
  double mass = 0.0;       // m [kg]
  Vec3 point = Vec3::Zero();   // p_a, base frame [m]
  Vec3 normal = Vec3::UnitX(); // n, A toward B
};

struct ArmRepulsionData {
  std::vector<geometry::Shape> posed;          // link shapes in the base frame
  std::vector<geometry::Bound> link_bounds;    // their bounds, base frame
  std::vector<geometry::Shape> obstacles;      // obstacle shapes at time t
  std::vector<geometry::Bound> obstacle_bounds;
  std::vector<geometry::CandidatePair> candidates;
  std::vector<ArmContact> contacts;            // the first `contact_count` are valid
  std::size_t contact_count = 0;
  ChainJacobian Ja, Jb;                        // scratch (3 x n), for callers (src/bench)
  ChainVec g;                                  // scratch (n): the pair's gradient g
  ChainVec tau;                                // the repulsion torque [N m] (n)
  // Per contact c (column c, the first contact_count valid): its gradient g (n) and L⁻¹ g with
  // M = L Lᵀ (n), so that gᵢᵀ M⁻¹ gⱼ = Y.col(i) · Y.col(j).
  Eigen::MatrixXd G, Y;
  // The stacked law's scratch (PairCoupling::stacked): the contacts by depth (one per contact).
  std::vector<int> stack_order;
  // Clearances of the last step (only for a law that is enabled; else +infinity). Exact when a
  // pair was within R; else (exact = false) R itself, a lower bound (every pair is farther).
  // armClearance computes every pair exactly.
  double clearance = std::numeric_limits<double>::infinity();   // link–obstacle [m]
  int closest_shape = -1;                                       // Chain::shapes index
  int closest_obstacle = -1;
  bool clearance_exact = false;
  double self_clearance = std::numeric_limits<double>::infinity();  // over self_pairs [m]
  ShapePair closest_self_pair;
  bool self_clearance_exact = false;
  // Which posture and time the exact clearances of the last armRepulsionTorque belong to:
  // poseArm counts postures; armClearance keeps an exact answer of the same posture, time and
  // number of obstacles instead of computing it again (pass it the same obstacles).
  std::uint64_t pose_stamp = 0;
  std::uint64_t exact_stamp = std::numeric_limits<std::uint64_t>::max();
  double exact_t = std::numeric_limits<double>::quiet_NaN();
  std::size_t exact_obstacles = 0;
};

ArmRepulsionData makeArmRepulsionData(const Chain& chain, const ArmRepulsionModel& model);

// The repulsion torque data.tau for the joint rates q̇ and the obstacles at time t [s], given the
// controller's kinematics state `kin`: frames (chainKinematics) at q and the Cholesky factor of
// M (kin.llt), as chainImpedanceTorque leaves ChainImpedanceData::model. Add it to the impedance
// torque. Allocates nothing; at most model.max_obstacles obstacles (more: impnav::Error).
// With `lock` (control/joint_stops.hpp) holding joints, each pair's g has its locked entries
// zeroed and a = gᵀ M_c⁻¹ g: the pair's mass and torque are those of the arm with them held.
void armRepulsionTorque(const Chain& chain, const ArmRepulsionModel& model,
                        const ArmRepulsionParams& params, ArmRepulsionData& data,
                        const ChainData& kin, const ChainVec& qd,
                        std::span<const geometry::MovingShape> obstacles, double t,
                        const JointLock* lock = nullptr);

// Every link–obstacle and self pair exactly, at the posture of the last armRepulsionTorque (or
// poseArm): sets clearance, closest_shape/obstacle, self_clearance, closest_self_pair, exact.
// A part that armRepulsionTorque already found exactly at this posture and time (its minimum is
// within R, and every pair it skipped is farther) is kept as it is.
void armClearance(const ArmRepulsionModel& model, ArmRepulsionData& data,
                  std::span<const geometry::MovingShape> obstacles, double t);

// Poses the shapes and bounds from `kin` (the first part of armRepulsionTorque).
void poseArm(const Chain& chain, const ArmRepulsionModel& model, ArmRepulsionData& data,
             const ChainData& kin);

// The link (Chain::shapes[i].link) of the closest shape of the last step ("" if none).
const std::string& closestLink(const Chain& chain, const ArmRepulsionData& data);

}  // namespace impnav
