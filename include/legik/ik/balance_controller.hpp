// The three balance/locomotion controllers of SPEC §6 on plain matrices, one shared workspace:
//
//   Method 1 (17): q̇ = J_A# ẋ_A + N_A J_P# ẋ_P
//   Method 2 (19): q̇ = J_B# ẋ_B + N_B J_swing# ẋ_swing + N_B N_A^λ J_P# ẋ_P
//   Method 3 (23): q̇ = J_B# ẋ_B + N_B J_A^{#λ} ẋ_A + N_B N_A^λ J_P# ẋ_P
//   Adaptive method 3: (23) with λ chosen each tick from σ_min of J_A (Nakamura & Hanafusa;
//     Maciejewski & Klein; SPEC §10):
//         λ² = λ_max² (1 − (σ_min/ε)²)   if σ_min < ε,     λ = 0 otherwise,
//     so far from singularities it is method 3 with λ = 0, i.e. method 1 (no tracking loss),
//     and the damping grows continuously to λ_max as J_A becomes singular.
//
// with J_A = [J_stance; J_swing; J_cogxy], ẋ_A = [0; ẋ_swing; ẋ_cogxy],
//      J_B = [J_stance; J_cogxy],          ẋ_B = [0; ẋ_cogxy],
//      J_P = [J_rpy; J_cogz],              ẋ_P = [ω_d; ż_cog].
// In four-leg stance there is no swing block (J_A = J_B). Every Jacobian has nv = n + 6
// columns ordered as v = [q̇_r; ṗ_b; ω_b] (SPEC §1). The stance constraints' target is 0 at the
// velocity level; BalanceTasks::stance_velocity gives another one.
//
// The same linear algebra solves the acceleration level (SPEC §10): with q̇ → a and every
// target ẋ → ẍ* − J̇v (the stance feet: 0 − J̇_stance v), each method reads J a = ẍ* − J̇v level
// by level. The solver does not know which level it solves; the caller's targets say it.
// (Internally J_A is stored as [J_stance; J_cogxy; J_swing] so that J_B is its top rows;
// J_A# ẋ_A and N_A do not depend on the order of the rows.)
//
// The controllers differ only in how they combine the same pieces: the factorizations of J_A,
// J_B, J_swing and J_P (PseudoInverse), their solve() and projectNullSpace(). Each is
// evaluated right to left on vectors; nothing is decomposed twice, no N is formed, nothing
// allocates after construction.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>

#include "legik/ik/pseudo_inverse.hpp"

namespace legik {

enum class BalanceMethod { Method1, Method2, Method3, AdaptiveMethod3 };

const char* toString(BalanceMethod method);

// How the lowest level, the posture task J_P (attitude and COG height), enters every method.
// Each method's last term is N J_P# y with N its projector chain (N_A in (17), N_B N_A^λ in
// (19) and (23)), which keeps the posture out of the higher levels' way.
//  - Literal: y = ẋ_P, as the equations read. Then J_P q̇ = J_P q̇_upper + J_P N J_P# ẋ_P ≠ ẋ_P:
//    the upper levels' motion leaks into the attitude uncorrected (the COG shift rolls and yaws
//    the base, as the minimum-norm J_A# mixes base rotation into it) and J_P N J_P# scales
//    the feedback down. Measured on LittleDog: ±0.13 rad of yaw per cycle and a base that
//    sinks 2 cm in 8 cycles, then falls.
//  - Compensated: y solves (J_P N J_P#) y = ẋ_P − J_P q̇_upper (a 4 × 4 system, damped by
//    posture_damping), so J_P q̇ = ẋ_P whenever the null space leaves room for it. Same
//    projector, same priorities; for N = N_A it is exactly the recursive form (14) at the last
//    level, since N J_P# (J_P N J_P#)⁻¹ = N J_Pᵀ (J_P N J_Pᵀ)⁻¹ = (J_P N)#.
enum class PostureTracking { Literal, Compensated };

const char* toString(PostureTracking tracking);

// Which J_swing# method 2 (19) inverts. FloatingBase: the full floating-base foot Jacobian, the
// literal reading; its minimum-norm J_swing# ẋ_swing moves mostly the (light-to-move) base,
// which N_B then cancels, so on LittleDog only ~2 % of the commanded swing velocity reaches the
// foot (E_2 ≈ 0.97 I) and the foot barely lifts. JointColumns: J_swing with its base columns
// zeroed, i.e. the foot's velocity relative to the base, inverted over the joints alone (on a
// tree only the swing leg's joints): the swing leg moves the foot, N_B then removes what would
// disturb the stance and the COG. This reading lifts the foot and tracks it "not that well",
// as the paper's Fig. 3 shows method 2. The rest of (19) is unchanged.
enum class SwingInverse { FloatingBase, JointColumns };

const char* toString(SwingInverse reading);

struct BalanceConfig {
  BalanceMethod method = BalanceMethod::Method3;
  double lambda = 0.05;      // λ of methods 2 (N_A^λ) and 3 (J_A^{#λ}, N_A^λ); the paper: 0.05
  double epsilon = 0.05;     // adaptive method 3: σ_min(J_A) below which damping starts
  double lambda_max = 0.05;  // adaptive method 3: λ at σ_min(J_A) = 0
  double rank_tolerance = PseudoInverse::kDefaultTolerance;  // σ below it count as zero
  // Report σ_min of J_A and J_B in every result (inverse iteration on the Cholesky factors,
  // the larger part of a tick). Off: they are NaN, the undamped inversions test singularity
  // on the Cholesky pivots only, and adaptive method 3 still computes σ_min(J_A) for its λ.
  bool sigma_min_diagnostics = true;
  PostureTracking posture_tracking = PostureTracking::Compensated;
  SwingInverse method2_swing = SwingInverse::FloatingBase;  // method 2's reading of J_swing#
  double posture_damping = 0.01;  // λ of the compensated 4 × 4 solve (J_P N J_P# ≈ I: negligible)
};

// One tick's input. References, so the caller's matrices are read in place: bind contiguous
// column-major matrices/vectors (MatrixXd, fixed-size Matrix, their blocks) — an expression
// would be evaluated into a heap temporary.
struct BalanceTasks {
  Eigen::Ref<const Eigen::MatrixXd> stance;   // J_stance: 3·contacts × nv (12 or 9 on a quadruped)
  Eigen::Ref<const Eigen::MatrixXd> cogxy;    // J_cogxy: 2 × nv
  Eigen::Ref<const Eigen::MatrixXd> posture;  // J_P = [J_rpy; J_cogz]: 4 × nv
  Eigen::Ref<const Eigen::VectorXd> cogxy_velocity;    // ẋ_cogxy: 2, e.g. from law (24)
  Eigen::Ref<const Eigen::VectorXd> posture_velocity;  // ẋ_P = [ω_d; ż_cog]: 4
  // J_swing: 3 × nv; 0 rows (the default) in four-leg stance.
  Eigen::Ref<const Eigen::MatrixXd> swing = Eigen::Map<const Eigen::MatrixXd>(nullptr, 0, 0);
  Eigen::Ref<const Eigen::VectorXd> swing_velocity =  // ẋ_swing: 3 (or 0)
      Eigen::Map<const Eigen::VectorXd>(nullptr, 0);
  // The stance rows' target: empty (the default) for 0, the velocity level's "feet do not
  // move"; otherwise one entry per stance row, e.g. −J̇_stance v at the acceleration level.
  Eigen::Ref<const Eigen::VectorXd> stance_velocity = Eigen::Map<const Eigen::VectorXd>(nullptr, 0);
  // Bounds on the joints' part of the solution, n = nv − 6 entries each (lower ≤ upper), or
  // empty (the default) for none: q̇ bounds at the velocity level, a bounds at the acceleration
  // level (jointVelocityBounds / jointAccelerationBounds, joint_bounds.hpp). They rank above
  // every task (see BalanceController::solve).
  Eigen::Ref<const Eigen::VectorXd> joint_lower = Eigen::Map<const Eigen::VectorXd>(nullptr, 0);
  Eigen::Ref<const Eigen::VectorXd> joint_upper = Eigen::Map<const Eigen::VectorXd>(nullptr, 0);
};

// The solution and its diagnostics. Construct once with nv; solve() fills it in place.
struct BalanceResult {
  explicit BalanceResult(int nv)
      : qdot(Eigen::VectorXd::Zero(nv)), joint_qdot(Eigen::VectorXd::Zero(nv - 6)),
        joint_at_bound(Eigen::VectorXi::Zero(nv - 6)) {}

  Eigen::VectorXd qdot;        // nv: [q̇_r; ṗ_b; ω_b]
  Eigen::VectorXd joint_qdot;  // n = nv − 6: q̇_r, the command sent on (SPEC §6)
  // With joint bounds: −1 / +1 for a joint held at its lower / upper bound, 0 for a free one;
  // saturated_joints counts the held ones (0 without bounds).
  Eigen::VectorXi joint_at_bound;
  int saturated_joints = 0;
  SolveStatus status = SolveStatus::Ok;  // Singular: an undamped J_A/J_B/J_swing/J_P inversion
                                         // met a rank-deficient matrix (answer finite, via SVD)
  BalanceMethod method = BalanceMethod::Method3;
  double lambda = 0.0;               // λ used (0 in method 1)
  double sigma_min_A = 0.0;          // σ_min of J_A
  double sigma_min_B = 0.0;          // σ_min of J_B
  double constraint_residual = 0.0;  // ‖J_stance q̇ − target‖ (the stance task's error; target 0 by default)
  double swing_error = 0.0;          // ‖J_swing q̇ − ẋ_swing‖ (0 without swing leg)
  double cogxy_error = 0.0;          // ‖J_cogxy q̇ − ẋ_cogxy‖
  double posture_error = 0.0;        // ‖J_P q̇ − ẋ_P‖
};

// Row capacities; nv is the column count of every Jacobian.
struct BalanceCapacity {
  int nv = 18;
  int max_stance_rows = 12;
  int max_swing_rows = 3;
  int max_cogxy_rows = 2;
  int max_posture_rows = 4;
};

class BalanceController {
 public:
  explicit BalanceController(const BalanceCapacity& capacity, const BalanceConfig& config = {});

  // Validates (throws InvalidArgument: λ, ε, λ_max, tolerance must be finite, ≥ 0, ε > 0).
  void setConfig(const BalanceConfig& config);
  const BalanceConfig& config() const { return config_; }
  void setMethod(BalanceMethod method) { config_.method = method; }

  // One controller tick with the configured method. No allocation. Throws InvalidArgument on
  // inconsistent sizes (columns ≠ nv, rows above capacity, velocity or bound sizes).
  //
  // Joint bounds (BalanceTasks::joint_lower/upper) are hard constraints above every task, by
  // saturation in the null space (Flacco, De Luca & Khatib 2012, "SNS", without its task
  // scaling): solve; if joints leave their bounds, hold the one furthest out at its bound — its
  // column removed from every Jacobian and its share J_j q̇_j moved to the targets — and solve
  // the whole method again for the other joints; repeat until every free joint is inside. Each
  // held joint costs one more solve. Tasks the remaining joints cannot meet are met as well as
  // the method meets a conflict: the priorities hold, the lower tasks give way first.
  void solve(const BalanceTasks& tasks, BalanceResult& result);

  // The factorizations of the last solve, for analysis (J_A here is [stance; cogxy; swing]).
  const PseudoInverse& factorizationA() const { return A_; }
  const PseudoInverse& factorizationB() const { return B_; }

  // The adaptive damping law above.
  static double adaptiveDamping(double sigma_min, double epsilon, double lambda_max);

 private:
  void load(const BalanceTasks& tasks);
  // The analyses of J_A and J_B (σ_min) and J_B's copy of J_A's top rows, after a load or a hold.
  void analyzeStack();
  // The configured method on the loaded stack; writes q̇ and the λ used.
  SolveStatus runMethod(double& lambda, Eigen::Ref<Eigen::VectorXd> qdot);
  // Holds joint j at q̇_j = value: its share moves to the targets, its column leaves J_A and J_P.
  void holdJoint(int j, double value);
  // The lowest level, shared by the three methods: q̇ += N J_P# y (see PostureTracking), with
  // N = N_A (through_B false) or N_B N_A^λ (true), A_ factorized with the method's damping.
  void addPosture(bool through_B, Eigen::Ref<Eigen::VectorXd> qdot);
  // One function per equation; each writes q̇ (nv) and returns the status.
  SolveStatus method1(Eigen::Ref<Eigen::VectorXd> qdot);                 // (17)
  SolveStatus method2(double lambda, Eigen::Ref<Eigen::VectorXd> qdot);  // (19)
  SolveStatus method3(double lambda, Eigen::Ref<Eigen::VectorXd> qdot);  // (23)
  void evaluate(BalanceResult& result);

  // The loaded desired velocities ẋ_A = [ẋ_stance; ẋ_cogxy; ẋ_swing], ẋ_B (its top), ẋ_swing, ẋ_P.
  Eigen::VectorBlock<Eigen::VectorXd> xA() { return xA_.head(A_.rows()); }
  Eigen::VectorBlock<Eigen::VectorXd> xB() { return xA_.head(B_.rows()); }
  Eigen::VectorBlock<Eigen::VectorXd> xSwing() { return xA_.segment(B_.rows(), swing_rows_); }
  Eigen::VectorBlock<Eigen::VectorXd> xP() { return xP_.head(posture_rows_); }

  BalanceCapacity capacity_;
  BalanceConfig config_;
  int stance_rows_ = 0, swing_rows_ = 0, cogxy_rows_ = 0, posture_rows_ = 0;

  // J_A = [J_stance; J_cogxy; J_swing] lives in A_ (J_B = its top rows, copied into B_).
  Eigen::VectorXd xA_;  // [ẋ_stance (0 by default); ẋ_cogxy; ẋ_swing]
  Eigen::VectorXd xP_;  // ẋ_P
  PseudoInverse A_, B_, swing_, P_;
  PseudoInverse posture_gain_;  // J_P N J_P# (compensated posture)
  Eigen::MatrixXd posture_basis_, identity_P_;  // N J_P# (nv × posture rows), I
  Eigen::VectorXd term_, term2_, rows_work_, posture_input_;
  Eigen::VectorXd held_;  // n: the held joints' values (0 for free joints)
};

}  // namespace legik
