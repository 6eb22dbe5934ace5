#include "diagrams/experiment_diagram.h"

#include <utility>

#include "blocks/extended_operational_space_computed_torque.h"
#include "blocks/integrated_adaptive_estimator.h"
#include "blocks/inverse_estimate.h"
#include "blocks/measurement_residual.h"
#include "blocks/nominal_model.h"
#include "blocks/operational_pd_law.h"
#include "blocks/operational_space_computed_torque.h"
#include "blocks/spacecraft_loop_gain.h"
#include "diagrams/paper_path.h"
#include "plant/planar_setup.h"
#include "framework/diagram_builder.h"
#include "framework/primitives/demux.h"
#include "framework/primitives/mux.h"
#include "framework/primitives/zero_order_hold.h"

namespace iac {

namespace {

std::vector<std::string> Indexed(const std::string& prefix, int n) {
  std::vector<std::string> names;
  for (int i = 1; i <= n; ++i) names.push_back(prefix + std::to_string(i));
  return names;
}

/// Columns of an estimate laid out [m_1; b_1; ...; m_rows; b_rows], each m_i of size n.
std::vector<std::string> EstimateNames(const std::string& m, const std::string& b, int n,
                                       int rows = -1) {
  std::vector<std::string> names;
  for (int i = 1; i <= (rows < 0 ? n : rows); ++i) {
    for (int j = 1; j <= n; ++j) names.push_back(m + std::to_string(i) + std::to_string(j));
    names.push_back(b + std::to_string(i));
  }
  return names;
}

/// Collects the logged signals: a Mux in front of one SignalLogger.
class LogWiring {
 public:
  void Add(const OutputPort& port, std::vector<std::string> names) {
    ports_.push_back(&port);
    sizes_.push_back(port.size());
    names_.insert(names_.end(), names.begin(), names.end());
  }
  const SignalLogger& Build(DiagramBuilder& builder, double period) {
    auto& mux = builder.Add<Mux>("log_signals", sizes_);
    for (size_t k = 0; k < ports_.size(); ++k)
      builder.Connect(*ports_[k], mux.input(static_cast<int>(k)));
    auto& logger = builder.Add<SignalLogger>("log", names_, period);
    builder.Connect(mux.output("y"), logger.input("u"));
    return logger;
  }

 private:
  std::vector<const OutputPort*> ports_;
  std::vector<int> sizes_;
  std::vector<std::string> names_;
};

}  // namespace

ExperimentDiagram::ExperimentDiagram(const ExperimentConfig& config) : config_(config) {
  config_.Validate();
  const RobotParameters truth = config_.TrueRobot();
  const RobotParameters nominal = config_.NominalRobot();
  n_ = truth.num_joints();
  const int n = n_;
  const std::optional<double> release =
      config_.release_time >= 0.0 ? std::optional<double>(config_.release_time) : std::nullopt;
  const bool adaptive = config_.adaptation == Adaptation::kIntegrated;
  const bool sampled = config_.estimator_form == EstimatorForm::kSampled;

  DiagramBuilder b(config_.name);
  auto& trajectory = b.AddBlock(PaperPath::MakeTrajectory("trajectory"));
  auto& plant =
      b.Add<FreeFloatingPlant>("plant", PlanarSetup(truth, release), PlanarInitialQ(truth));
  plant_ = &plant;
  const OutputPort& q = plant.output("q");
  const OutputPort& v = plant.output("v");

  auto& pd = b.Add<OperationalPdLaw>("pd", Eigen::Vector2d::Constant(config_.kp),
                                     Eigen::Vector2d::Constant(config_.kv));
  b.Connect(plant.output("ee_pose"), pd.input("X"));
  b.Connect(plant.output("ee_velocity"), pd.input("Xd"));
  b.Connect(trajectory.output("X_d"), pd.input("X_d"));
  b.Connect(trajectory.output("Xd_d"), pd.input("Xd_d"));
  b.Connect(trajectory.output("Xdd_d"), pd.input("Xdd_d"));

  auto& hold = b.Add<ZeroOrderHold>("hold", config_.sample_period, Eigen::VectorXd::Zero(n));
  b.Connect(hold.output("y"), plant.input("u"));

  // The estimator's initial estimate, from the nominal model at the initial state.
  const Eigen::VectorXd q0 = PlanarInitialQ(nominal), v0 = Eigen::VectorXd::Zero(3 + n);
  const RobotSetup nominal_setup = PlanarSetup(nominal);
  auto& model = b.Add<NominalModel>("model", nominal_setup);
  b.Connect(q, model.input("q"));
  b.Connect(v, model.input("v"));

  // The measurement z (and, for the sampled form, the velocities whose rate it is).
  const bool extended = config_.law == ControlLaw::kExtended;
  // A fixed model gives the same A and d either way: the law composes them from the model.
  const bool direct = extended && adaptive && config_.extended_form == ExtendedForm::kDirect;
  const bool composed = extended && !direct;
  const int m = direct ? 2 : (extended ? n + 3 : n);
  const OutputPort* z = &plant.output("qdd_m");
  const OutputPort* z_velocity = &plant.output("qd_m");
  if (direct) {
    z = &plant.output("ee_acceleration");
    z_velocity = &plant.output("ee_velocity");
  } else if (composed) {
    auto& zm = b.Add<Mux>("z", std::vector<int>{n, 3});
    b.Connect(plant.output("qdd_m"), zm.input("u0"));
    b.Connect(plant.output("xdd_s"), zm.input("u1"));
    z = &zm.output("y");
    auto& zv = b.Add<Mux>("z_velocity", std::vector<int>{n, 3});
    b.Connect(plant.output("qd_m"), zv.input("u0"));
    b.Connect(plant.output("xd_s"), zv.input("u1"));
    z_velocity = &zv.output("y");
  }

  // The controller's estimate xbar of [M | b] (and, extended, [M_s | b_s]).
  const OutputPort* xbar = nullptr;
  const OutputPort* innovation = nullptr;
  if (adaptive) {
    IntegratedAdaptiveEstimatorConfig ec;
    ec.num_inputs = n;
    ec.num_measurements = m;
    ec.form = config_.estimator_form;
    ec.k0 = config_.k0;
    ec.reset_period = config_.reset_period;
    ec.sample_period = config_.sample_period;
    if (config_.initial_estimate == InitialEstimate::kNominal) {
      ec.initial_estimate = direct     ? model.TaskEstimate(q0, v0)
                            : extended ? model.JointAndBaseEstimate(q0, v0)
                                       : model.JointEstimate(q0, v0);
    }  // else empty: M = I, b = 0 (and M_s = 0, b_s = 0); direct: A = I, d = 0
    auto& estimator = b.Add<IntegratedAdaptiveEstimator>("estimator", ec);
    b.Connect(hold.output("y"), estimator.input("u"));
    b.Connect(sampled ? *z_velocity : *z, estimator.input(sampled ? "v" : "z"));
    xbar = &estimator.output("xbar");
    innovation = &estimator.output("innovation");
  } else {
    xbar = extended ? &model.output("x_extended") : &model.output("x");
    auto& residual = b.Add<MeasurementResidual>("residual", n, m);
    b.Connect(hold.output("y"), residual.input("u"));
    b.Connect(*z, residual.input("z"));
    b.Connect(*xbar, residual.input("xbar"));
    innovation = &residual.output("residual");
  }

  const OutputPort* u = nullptr;
  const OutputPort* singular = nullptr;
  if (extended) {
    const DampedLeastSquares dls{config_.ext_singular_threshold, config_.ext_max_damping};
    auto& law = direct ? b.Add<ExtendedOperationalSpaceComputedTorque>("law", n, 2, dls)
                       : b.Add<ExtendedOperationalSpaceComputedTorque>("law", nominal_setup, dls);
    b.Connect(pd.output("Xdd_c"), law.input("Xdd_c"));
    b.Connect(*xbar, law.input("xbar"));
    if (composed) {
      b.Connect(q, law.input("q"));
      b.Connect(v, law.input("v"));
    }
    u = &law.output("u");
    singular = &law.output("singular");
  } else {
    auto& law = b.Add<OperationalSpaceComputedTorque>("law", nominal_setup);
    b.Connect(pd.output("Xdd_c"), law.input("Xdd_c"));
    if (adaptive) {
      auto& inverse = b.Add<InverseEstimate>("inverse", n, config_.alpha, config_.inverse_symmetry);
      b.Connect(*xbar, inverse.input("xbar"));
      b.Connect(inverse.output("H"), law.input("H"));
      b.Connect(inverse.output("V"), law.input("V"));
    } else {
      b.Connect(model.output("H"), law.input("H"));
      b.Connect(model.output("V"), law.input("V"));
    }
    b.Connect(q, law.input("q"));
    b.Connect(v, law.input("v"));
    b.Connect(plant.output("xdd_s"), law.input("xdd_s"));
    u = &law.output("u");
    singular = &law.output("singular");
  }
  b.Connect(*u, hold.input("u"));

  // The joint rows of the estimate and of the residual, for the log.
  const OutputPort* xbar_joint = xbar;
  const OutputPort* innovation_joint = innovation;
  if (composed) {
    auto& split = b.Add<Demux>("xbar_joint", std::vector<int>{n * (n + 1), 3 * (n + 1)});
    b.Connect(*xbar, split.input("u"));
    xbar_joint = &split.output("y0");
    auto& split_innovation = b.Add<Demux>("innovation_joint", std::vector<int>{n, 3});
    b.Connect(*innovation, split_innovation.input("u"));
    innovation_joint = &split_innovation.output("y0");
  }

  auto& loop_gain = b.Add<SpacecraftLoopGain>("loop_gain", 3, n, 2);
  b.Connect(plant.output("H"), loop_gain.input("H"));
  b.Connect(plant.output("J"), loop_gain.input("J"));

  LogWiring log;
  log.Add(plant.output("ee_pose"), {"ee_x", "ee_y"});
  log.Add(trajectory.output("X_d"), {"ee_x_des", "ee_y_des"});
  log.Add(hold.output("y"), Indexed("u_", n));
  log.Add(plant.output("qdd_m"), Indexed("qdd_", n));
  log.Add(plant.output("momentum"), {"L_z", "p_x", "p_y"});
  log.Add(plant.output("ee_velocity"), {"ee_vx", "ee_vy"});
  log.Add(trajectory.output("Xd_d"), {"ee_vx_des", "ee_vy_des"});
  log.Add(plant.output("q_m"), Indexed("q_", n));
  log.Add(plant.output("x_s"), {"theta_s", "x_s", "y_s"});
  log.Add(loop_gain.output("rho"), {"rho_G"});
  log.Add(*singular, {"singular"});
  if (direct) {
    log.Add(*xbar, EstimateNames("A_hat_", "d_hat_", n, 2));  // [A | d]: no joint rows
  } else {
    log.Add(*xbar_joint, EstimateNames("M_hat_", "b_hat_", n));
  }
  log.Add(plant.output("x_true"), EstimateNames("M_", "b_", n));
  log.Add(*innovation_joint, Indexed("innov_", innovation_joint->size()));
  logger_ = &log.Build(b, config_.log_period);

  diagram_ = b.Build();
}

}  // namespace iac
