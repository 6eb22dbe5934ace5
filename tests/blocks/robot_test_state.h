#pragma once

// Test helper: the paper's robot (optionally with a payload) at a generic moving state, and
// a SimbodyPlant context at that state with torques to be fixed.

#include <memory>

#include <Eigen/Core>

#include "framework/context.h"
#include "plant/model/planar_setup.h"
#include "plant/model/robot_parameters.h"
#include "plant/simbody/simbody_plant.h"

namespace iac::testing {

inline RobotParameters PaperRobot(double payload_mass) {
  RobotParameters p = RobotParameters::Paper();
  p.payload_mass = payload_mass;
  return p;
}

/// q = [theta, x, y, q_m] and v: off the initial configuration and moving, so that every
/// velocity term (the bias, V) matters.
inline Eigen::VectorXd TestQ(double elbow = 2.0 * M_PI / 3.0 - 0.2) {
  Eigen::VectorXd q(5);
  q << 0.1, 0.2, -0.3, 0.3, elbow;
  return q;
}
inline Eigen::VectorXd TestV() {
  Eigen::VectorXd v(5);
  v << 0.05, 0.1, -0.05, 0.2, -0.3;
  return v;
}

/// The true plant as an independent forward-dynamics oracle (Simbody).
struct PlantOracle {
  explicit PlantOracle(const RobotParameters& truth, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v)
      : plant("plant", PlanarSetup(truth)), context(plant.CreateDefaultContext()) {
    context->mutable_continuous_state(plant) = plant.MakeContinuousState(q, v);
  }
  /// [qdd_m; xdd_s] under torques u.
  void Accelerations(const Eigen::VectorXd& u, Eigen::VectorXd* qdd_m, Eigen::VectorXd* xdd_s) {
    context->FixInput(plant.input("u"), u);
    *qdd_m = context->Eval(plant.output("qdd_m"));
    *xdd_s = context->Eval(plant.output("xdd_s"));
  }
  SimbodyPlant plant;
  std::unique_ptr<Context> context;
};

}  // namespace iac::testing
