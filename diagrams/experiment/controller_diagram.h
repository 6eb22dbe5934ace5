#pragma once

#include <memory>

#include <Eigen/Core>

#include "diagrams/scenario/scenario.h"
#include "framework/diagram.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// The controller of the paper's Fig. 1 for a scenario, as one diagram "controller": the PD
/// operational law (eq. 50, "pd"), the computed-torque law ("law": eqs. 49-51, or our
/// extended law), the controller's model — Integrated Adaptive Control's estimator
/// (eqs. 12-22, "estimator") with the inverse estimate ("inverse", eqs. 8-9) for eq. (51),
/// or the fixed nominal model ("model", eq. 46) — and the sample-and-hold ("hold") that
/// makes it a sampled controller (the law is evaluated at the samples t_k from the
/// measurements at t_k; vd_s at t_k was produced by u_(k-1): eq. 51's sampled loop).
/// The nominal model, the laws' task kinematics and the estimator's xbar(0) query one
/// DynamicsModel of `nominal` on ControllerModelEngine(scenario) (controller.model.engine,
/// default the plant's; plant/make_dynamics_model.h).
///
/// Exported inputs (only those the scenario's law and adaptation need):
///   X_d, Xd_d, Xdd_d   the desired task motion (the trajectory's)
///   X, Xd              the measured task pose and velocity
///   q, v               the measured robot coordinates and velocities
///   xdd_s              the measured base acceleration (eq. 51; the composed extended form)
///   qdd                the measured joint accelerations (the estimator's z, eq. 12)
///   Xdd                the measured task acceleration (the direct extended form's z)
///   qd, xd_s           measured velocities (the sampled estimator integrates their increments)
/// Exported outputs: "u" (the held joint torques), "singular" (the law's damping flag),
/// "xbar" (the controller's model: the estimate, or the nominal model's x), and with
/// adaptation "innovation" (the estimator's, eqs. 24, 29).
std::unique_ptr<Diagram> MakeControllerDiagram(const Scenario& scenario, const RobotSetup& nominal,
                                               const Eigen::VectorXd& q0,
                                               const Eigen::VectorXd& v0);

/// Whether the scenario's extended law runs in the direct form (estimating [A | d]); the
/// composed form otherwise. A fixed model gives the same A and d either way: without
/// adaptation the law composes them from the model.
bool UsesDirectForm(const Scenario& scenario);

}  // namespace iac
