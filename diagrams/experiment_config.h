#pragma once

#include <map>
#include <string>
#include <vector>

#include "blocks/integrated_adaptive_estimator.h"
#include "blocks/inverse_estimate.h"
#include "framework/simulator_config.h"
#include "plant/robot_parameters.h"

namespace iac {

/// Which operational-space computed-torque law closes the loop.
enum class ControlLaw {
  kPaper,     ///< eqs. (49, 51) with the measured spacecraft acceleration (sampled loop)
  kExtended,  ///< our extension: u = A^-1 (Xdd_c - d), no spacecraft-acceleration loop
};

/// What the extended law's estimator measures (ControlLaw::kExtended only).
enum class ExtendedForm {
  kComposed,  ///< z = [qdd_m; xdd_s]; A = J_m M + J_s M_s, d = J_m b + J_s b_s + bias
  kDirect,    ///< z = Xdd, the end-effector acceleration; xbar = [A | d] itself
};

/// Where the controller's model comes from.
enum class Adaptation {
  kNone,        ///< the nominal model, fixed (fig2, fig3, fig7)
  kIntegrated,  ///< Integrated Adaptive Control, eqs. (12-22)
};

/// The estimator's initial estimate xbar(0).
enum class InitialEstimate {
  kNominal,   ///< from the nominal model at q(0) (the paper's Fig. 4)
  kIdentity,  ///< M = I, b = 0 (the paper's "additional runs")
};

/// Every parameter of one experiment run. Each has a `--set` key (see Keys()); units SI.
struct ExperimentConfig {
  std::string name;
  std::string description;

  // The true robot (Tables 1-2) and its payload.
  double spacecraft_mass = 500.0;    ///< kg; also the controller's model
  double spacecraft_inertia = 41.5;  ///< kg m^2; also the controller's model
  double payload_mass = 0.0;         ///< kg, the true payload at the tip
  double release_time = -1.0;        ///< s; < 0: never released

  // The controller.
  ControlLaw law = ControlLaw::kPaper;
  Adaptation adaptation = Adaptation::kNone;
  double model_payload_mass = 0.0;  ///< kg, the payload the nominal model assumes
  InitialEstimate initial_estimate = InitialEstimate::kNominal;
  EstimatorForm estimator_form = EstimatorForm::kInformation;
  double k0 = 50.0;             ///< P(0) = k0 I, eq. (17)
  double reset_period = 0.1;    ///< s, covariance resets t_r (eq. 18)
  double alpha = 1e-6;          ///< floor of the eigenvalues of Mbar
  double kp = 4.0;              ///< 1/s^2, eq. (50)
  double kv = 4.0;              ///< 1/s, eq. (50)
  double sample_period = 1e-3;  ///< s, controller sample-and-hold

  // Variants of the controller (experiments on the method, not on the robot).
  /// What the extended law's estimator measures (adaptive runs; a fixed model gives the
  /// same A and d either way).
  ExtendedForm extended_form = ExtendedForm::kDirect;
  /// The extended law's damped least squares, relative to s_max(A).
  double ext_singular_threshold = 1e-3;
  double ext_max_damping = 1e-2;
  /// Eq. 51 with IAC: InverseEstimate keeps the skew part of Mbar or symmetrizes it.
  InverseEstimate::Symmetry inverse_symmetry = InverseEstimate::Symmetry::kKeepSkew;

  // Simulation and output.
  double t_end = 10.0;             ///< s
  double log_period = 1e-3;        ///< s
  SimulatorConfig simulator;       ///< integrator; RK4 at 1e-3 s by default
  double divergence_error = 2.0;   ///< m, tracking error that counts as diverged
  double divergence_torque = 1e5;  ///< N m, torque that counts as diverged

  /// The true robot: Tables 1-2 with this spacecraft and payload.
  RobotParameters TrueRobot() const;
  /// The controller's nominal robot: Tables 1-2 with model_payload_mass.
  RobotParameters NominalRobot() const;

  /// Sets a parameter from text, e.g. Set("payload_mass", "200"). Throws
  /// std::invalid_argument naming the key and the valid keys or values.
  void Set(const std::string& key, const std::string& value);
  /// The value of a key, as text.
  std::string Get(const std::string& key) const;
  /// Every valid key with a one-line description.
  static const std::map<std::string, std::string>& Keys();
  /// Checks ranges (positive periods, sample_period >= fixed_step, ...).
  void Validate() const;
};

}  // namespace iac
