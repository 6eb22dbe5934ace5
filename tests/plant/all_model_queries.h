#pragma once

// Test helper: every query of a DynamicsModel at one state, flattened, for comparing two
// evaluations (two threads, two data objects) bit for bit.

#include <vector>

#include <Eigen/Core>

#include "plant/dynamics_model.h"

namespace iac::testing {

/// The reduced dynamics, the task kinematics (pose and bias), J*, x, the momentum and the
/// kinetic energy of `model` at (q, v) with `data`, one after the other.
inline Eigen::VectorXd AllModelQueries(const DynamicsModel& model, DynamicsModelData& data,
                                       const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  ReducedDynamics d;
  TaskKinematics k;
  Eigen::VectorXd x;
  Eigen::MatrixXd J_star;
  model.CalcTaskKinematics(data, q, v, &k);
  model.CalcReducedDynamics(data, q, v, &d);
  model.CalcGeneralizedParameters(data, q, v, &x);
  model.CalcGeneralizedJacobian(data, q, v, &J_star);
  const SystemMomentum h = model.CalcMomentum(data, q, v);
  std::vector<double> all;
  for (const Eigen::MatrixXd& m :
       {d.H_m, Eigen::MatrixXd(d.V_m), J_star, Eigen::MatrixXd(k.pose), Eigen::MatrixXd(k.bias),
        Eigen::MatrixXd(x), Eigen::MatrixXd(h.angular), Eigen::MatrixXd(h.linear)}) {
    all.insert(all.end(), m.data(), m.data() + m.size());
  }
  all.push_back(model.CalcKineticEnergy(data, q, v));
  return Eigen::Map<Eigen::VectorXd>(all.data(), static_cast<Eigen::Index>(all.size()));
}

}  // namespace iac::testing
