#include "diagrams/experiment/controller_diagram.h"

#include "blocks/control/extended_operational_space_computed_torque.h"
#include "blocks/control/operational_pd_law.h"
#include "blocks/control/operational_space_computed_torque.h"
#include "blocks/estimation/integrated_adaptive_estimator.h"
#include "blocks/estimation/inverse_estimate.h"
#include "blocks/estimation/nominal_model.h"
#include "framework/diagram_builder.h"
#include "framework/primitives/mux.h"
#include "framework/primitives/zero_order_hold.h"
#include "plant/make_dynamics_model.h"

namespace iac {

bool UsesDirectForm(const Scenario& scenario) {
  return scenario.controller.law == ControlLaw::kExtended &&
         scenario.adaptation.kind == AdaptationKind::kIntegrated &&
         scenario.controller.extended_form == ExtendedForm::kDirect;
}

namespace {

/// Builds the controller diagram; one member function per box of Fig. 1.
class ControllerBuild {
 public:
  ControllerBuild(const Scenario& scenario, const RobotSetup& nominal, const Eigen::VectorXd& q0,
                  const Eigen::VectorXd& v0)
      : s_(scenario),
        nominal_(nominal),
        q0_(q0),
        v0_(v0),
        b_("controller"),
        n_(nominal.robot.num_joints()),
        nb_(nominal.robot.num_v() - n_),
        direct_(UsesDirectForm(scenario)),
        extended_(scenario.controller.law == ControlLaw::kExtended),
        adaptive_(scenario.adaptation.kind == AdaptationKind::kIntegrated) {}

  std::unique_ptr<Diagram> Build() {
    const OutputPort& Xdd_c = AddPdLaw();
    auto& hold =
        b_.Add<ZeroOrderHold>("hold", s_.controller.sample_period, Eigen::VectorXd::Zero(n_));
    const OutputPort& xbar = adaptive_ ? AddEstimator(hold.output("y")) : AddNominalModel();
    const OutputPort* u = extended_ ? &AddExtendedLaw(Xdd_c, xbar) : &AddPaperLaw(Xdd_c, xbar);
    b_.Connect(*u, hold.input("u"));
    b_.ExportOutput(hold.output("y"), "u");
    b_.ExportOutput(u->block().output("singular"), "singular");
    b_.ExportOutput(xbar, "xbar");
    return b_.Build();
  }

 private:
  const OutputPort& AddPdLaw() {
    auto& pd = b_.Add<OperationalPdLaw>("pd", s_.task.kind, s_.controller.kp, s_.controller.kv);
    for (const char* name : {"X", "Xd", "X_d", "Xd_d", "Xdd_d"}) {
      b_.ExportInput(pd.input(name), name);
    }
    return pd.output("Xdd_c");
  }

  /// The measurement's inputs, exported into `z` (one input) or through a Mux.
  void ExportMeasurement(const InputPort& z) {
    const bool sampled = s_.adaptation.form == EstimatorForm::kSampled;
    if (direct_) {
      b_.ExportInput(z, sampled ? "Xd" : "Xdd");
    } else if (!extended_) {
      b_.ExportInput(z, sampled ? "qd" : "qdd");
    } else {  // composed: joints, then the base
      auto& mux = b_.Add<Mux>(sampled ? "z_velocity" : "z", std::vector<int>{n_, nb_});
      b_.ExportInput(mux.input("u0"), sampled ? "qd" : "qdd");
      b_.ExportInput(mux.input("u1"), sampled ? "xd_s" : "xdd_s");
      b_.Connect(mux.output("y"), z);
    }
  }

  const OutputPort& AddEstimator(const OutputPort& held_u) {
    const Scenario::Adaptation& a = s_.adaptation;
    const int k = TaskDimension(s_.task.kind);
    IntegratedAdaptiveEstimatorConfig config;
    config.num_inputs = n_;
    config.num_measurements = direct_ ? k : (extended_ ? n_ + nb_ : n_);
    static_cast<EstimatorSettings&>(config) = a;
    config.sample_period = s_.controller.sample_period;
    if (a.initial_estimate == InitialEstimate::kNominal) {
      const DynamicsModel& model = Model();
      config.initial_estimate = direct_     ? TaskEstimate(model, q0_, v0_)
                                : extended_ ? JointAndBaseEstimate(model, q0_, v0_)
                                            : JointEstimate(model, q0_, v0_);
    }  // else empty: M = I, b = 0 (and M_s = 0, b_s = 0); direct: A = I, d = 0
    auto& estimator = b_.Add<IntegratedAdaptiveEstimator>("estimator", config);
    b_.Connect(held_u, estimator.input("u"));
    ExportMeasurement(estimator.input(a.form == EstimatorForm::kSampled ? "v" : "z"));
    b_.ExportOutput(estimator.output("innovation"), "innovation");
    return estimator.output("xbar");
  }

  const OutputPort& AddNominalModel() {
    auto& model = b_.Add<NominalModel>("model", SharedModel());
    b_.ExportInput(model.input("q"), "q");
    b_.ExportInput(model.input("v"), "v");
    return model.output(extended_ ? "x_extended" : "x");
  }

  DampedLeastSquares Damping() const {
    return {*s_.controller.singular_threshold, *s_.controller.max_damping};
  }

  NullSpacePosture::Defaults Posture() const {
    return {s_.controller.null_kp, s_.controller.null_kv, s_.controller.q_rest};
  }

  const OutputPort& AddExtendedLaw(const OutputPort& Xdd_c, const OutputPort& xbar) {
    const int k = TaskDimension(s_.task.kind);
    auto& law =
        direct_ ? b_.Add<ExtendedOperationalSpaceComputedTorque>("law", n_, k, Damping(), Posture())
                : b_.Add<ExtendedOperationalSpaceComputedTorque>("law", SharedModel(), Damping(),
                                                                 Posture());
    b_.Connect(Xdd_c, law.input("Xdd_c"));
    b_.Connect(xbar, law.input("xbar"));
    if (!direct_) {
      b_.ExportInput(law.input("q"), "q");
      b_.ExportInput(law.input("v"), "v");
    } else if (n_ > k) {
      b_.ExportInput(law.input("q_m"), "q_m");
      b_.ExportInput(law.input("qd_m"), "qd_m");
    }
    return law.output("u");
  }

  const OutputPort& AddPaperLaw(const OutputPort& Xdd_c, const OutputPort& xbar) {
    auto& law = b_.Add<OperationalSpaceComputedTorque>("law", SharedModel(), Damping(), Posture());
    b_.Connect(Xdd_c, law.input("Xdd_c"));
    if (adaptive_) {
      auto& inverse = b_.Add<InverseEstimate>("inverse", n_, s_.adaptation.alpha,
                                              s_.adaptation.inverse_symmetry);
      b_.Connect(xbar, inverse.input("xbar"));
      b_.Connect(inverse.output("H"), law.input("H"));
      b_.Connect(inverse.output("V"), law.input("V"));
    } else {
      const Block& model = xbar.block();
      b_.Connect(model.output("H"), law.input("H"));
      b_.Connect(model.output("V"), law.input("V"));
    }
    b_.ExportInput(law.input("q"), "q");
    b_.ExportInput(law.input("v"), "v");
    b_.ExportInput(law.input("xdd_s"), "xdd_s");
    return law.output("u");
  }

  /// The controller's nominal model on the scenario's controller.model.engine, one model for
  /// every block that queries it (each context of each block with data of its own), built
  /// when first needed.
  const std::shared_ptr<const DynamicsModel>& SharedModel() {
    if (model_ == nullptr) model_ = MakeDynamicsModel(nominal_, ControllerModelEngine(s_));
    return model_;
  }
  const DynamicsModel& Model() { return *SharedModel(); }

  const Scenario& s_;
  const RobotSetup& nominal_;
  std::shared_ptr<const DynamicsModel> model_;
  const Eigen::VectorXd& q0_;
  const Eigen::VectorXd& v0_;
  DiagramBuilder b_;
  int n_, nb_;
  bool direct_, extended_, adaptive_;
};

}  // namespace

std::unique_ptr<Diagram> MakeControllerDiagram(const Scenario& scenario, const RobotSetup& nominal,
                                               const Eigen::VectorXd& q0,
                                               const Eigen::VectorXd& v0) {
  return ControllerBuild(scenario, nominal, q0, v0).Build();
}

}  // namespace iac
