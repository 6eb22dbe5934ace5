// Proves that the blocks' output, derivative and event calculations allocate nothing on
// the heap once a context exists, with the counting operator new of
// tests/allocation_counter.h (this is the one file of blocks_tests that includes it).

#include <memory>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "blocks/control/extended_operational_space_computed_torque.h"
#include "blocks/control/joint_space_computed_torque.h"
#include "blocks/control/operational_pd_law.h"
#include "blocks/control/operational_space_computed_torque.h"
#include "blocks/estimation/integrated_adaptive_estimator.h"
#include "blocks/estimation/inverse_estimate.h"
#include "blocks/estimation/nominal_model.h"
#include "blocks/trajectory/circular_arc.h"
#include "blocks/trajectory/end_effector_trajectory.h"
#include "blocks/trajectory/trapezoidal_line.h"
#include "framework/diagram_builder.h"
#include "framework/primitives/zero_order_hold.h"
#include "framework/simulator.h"
#include "plant/model/planar_setup.h"
#include "plant/model/reduced_dynamics.h"
#include "plant/model/task_kinematics.h"
#include "plant/simbody/simbody_model.h"
#include "tests/allocation_counter.h"
#include "tests/blocks/pose_test_path.h"
#include "tests/blocks/robot_test_state.h"
#include "tests/blocks/toy_plant.h"

namespace iac {
namespace {

// Trajectory -> PD law -> joint-space computed torque on qdd = M u + b, with the
// estimator (continuous or sampled, resets every 0.1 s) and the inverse estimate in the loop.
std::unique_ptr<Diagram> AdaptiveLoop(EstimatorForm form) {
  DiagramBuilder builder("adaptive");
  const Eigen::Vector2d p0(0, 0), p1(0.5, 0), c(0.75, 0), p2(1.0, 0);
  auto& trajectory = builder.Add<EndEffectorTrajectory>(
      "trajectory", std::vector<std::shared_ptr<const TrajectorySegment>>{
                        std::make_shared<TrapezoidalLine>(p0, p1, 0.3),
                        std::make_shared<CircularArc>(CircularArc::FromStart(p1, c, M_PI, 0.3)),
                        std::make_shared<TrapezoidalLine>(p2, p0, 0.3)});
  const Eigen::Matrix2d M = (Eigen::Matrix2d() << 2.0, 0.5, 0.5, 1.0).finished();
  auto& plant = builder.Add<testing::ToyPlant>("plant", M, Eigen::Vector2d(0.3, -0.2),
                                               Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  auto& pd = builder.Add<OperationalPdLaw>("pd");
  auto& law = builder.Add<JointSpaceComputedTorque>("law", 2);
  auto& hold = builder.Add<ZeroOrderHold>("hold", 1e-3, Eigen::VectorXd::Zero(2));
  IntegratedAdaptiveEstimatorConfig config;
  config.form = form;
  auto& est = builder.Add<IntegratedAdaptiveEstimator>("estimator", config);
  auto& inverse = builder.Add<InverseEstimate>("inverse", 2);
  builder.Connect(plant.output("q"), pd.input("X"));
  builder.Connect(plant.output("v"), pd.input("Xd"));
  builder.Connect(trajectory.output("X_d"), pd.input("X_d"));
  builder.Connect(trajectory.output("Xd_d"), pd.input("Xd_d"));
  builder.Connect(trajectory.output("Xdd_d"), pd.input("Xdd_d"));
  builder.Connect(plant.output("q"), law.input("q"));
  builder.Connect(plant.output("v"), law.input("v"));
  builder.Connect(trajectory.output("X_d"), law.input("q_d"));
  builder.Connect(trajectory.output("Xd_d"), law.input("v_d"));
  builder.Connect(pd.output("Xdd_c"), law.input("qdd_d"));
  builder.Connect(est.output("xbar"), inverse.input("xbar"));
  builder.Connect(inverse.output("H"), law.input("H"));
  builder.Connect(inverse.output("V"), law.input("V"));
  builder.Connect(law.output("u"), hold.input("u"));
  builder.Connect(hold.output("y"), plant.input("u"));
  builder.Connect(hold.output("y"), est.input("u"));
  if (form == EstimatorForm::kSampled) {
    builder.Connect(plant.output("v"), est.input("v"));
  } else {
    builder.Connect(plant.output("qdd"), est.input("z"));
  }
  return builder.Build();
}

TEST(BlocksAllocation, AdaptiveLoopStepsDoNotAllocate) {
  for (EstimatorForm form :
       {EstimatorForm::kInformation, EstimatorForm::kCovariance, EstimatorForm::kSampled}) {
    auto diagram = AdaptiveLoop(form);
    // The covariance form is stiff: right after a reset its time constant is
    // 1 / (k0 |c|^2) ~ 20 us here, so RK4 needs a small step (the information form does not).
    const bool stiff = form == EstimatorForm::kCovariance;
    SimulatorConfig config;
    config.fixed_step = stiff ? 5e-6 : 2.5e-4;
    Simulator sim(*diagram, nullptr, config);
    const SimulationResult warmup = sim.AdvanceTo(0.01);  // initialization may allocate
    ASSERT_TRUE(warmup.reached_end()) << warmup.message;
    const long before = testing::allocation_count().load();
    // Crosses resets and every segment boundary.
    ASSERT_TRUE(sim.AdvanceTo(stiff ? 0.21 : 1.0).reached_end());
    EXPECT_EQ(testing::allocation_count().load() - before, 0) << "form " << static_cast<int>(form);
  }
}

TEST(BlocksAllocation, ModelBasedBlocksDoNotAllocate) {
  const RobotParameters p = testing::PaperRobot(200.0);
  NominalModel model("model", PlanarSetup(p));
  OperationalSpaceComputedTorque os("os", PlanarSetup(p));
  ExtendedOperationalSpaceComputedTorque ext("ext", PlanarSetup(p));
  auto cm = model.CreateDefaultContext();
  auto co = os.CreateDefaultContext();
  auto ce = ext.CreateDefaultContext();
  Eigen::VectorXd q = testing::TestQ(), v = testing::TestV();
  cm->FixInput(model.input("q"), q);
  cm->FixInput(model.input("v"), v);
  co->FixInput(os.input("Xdd_c"), Eigen::Vector2d(0.1, 0.2));
  co->FixInput(os.input("H"), cm->Eval(model.output("H")));
  co->FixInput(os.input("V"), cm->Eval(model.output("V")));
  co->FixInput(os.input("q"), q);
  co->FixInput(os.input("v"), v);
  co->FixInput(os.input("xdd_s"), Eigen::Vector3d(0.01, 0.02, 0.03));
  ce->FixInput(ext.input("Xdd_c"), Eigen::Vector2d(0.1, 0.2));
  ce->FixInput(ext.input("xbar"), cm->Eval(model.output("x_extended")));
  ce->FixInput(ext.input("q"), q);
  ce->FixInput(ext.input("v"), v);
  auto evaluate_all = [&] {
    cm->Eval(model.output("H"));
    cm->Eval(model.output("x_extended"));
    co->Eval(os.output("u"));
    ce->Eval(ext.output("u"));
  };
  evaluate_all();  // the first queries may size buffers
  // plant/'s model queries are outside blocks/: count what they allocate by themselves and
  // require the blocks to add nothing on top.
  SimbodyModel bare(PlanarSetup(p));
  DynamicsModelData bare_data = bare.MakeData();
  ReducedDynamics d = ReducedDynamics::Sized(3, 2);
  TaskKinematics kin = TaskKinematics::Sized(TaskKind::kPlanarPosition, 3, 2);
  Eigen::VectorXd x(6);
  bare.CalcReducedDynamics(bare_data, q, v, &d);
  bare.CalcGeneralizedParameters(bare_data, q, v, &x);
  bare.CalcTaskKinematics(bare_data, q, v, &kin);
  long queries = 0, blocks = 0;
  for (int k = 1; k <= 20; ++k) {
    q(4) = 2.0 + 0.01 * k;
    long before = testing::allocation_count().load();
    bare.CalcReducedDynamics(bare_data, q, v, &d);
    bare.CalcGeneralizedParameters(bare_data, q, v, &x);  // NominalModel's queries
    q(4) += 1e-3;
    bare.CalcTaskKinematics(bare_data, q, v, &kin);  // OperationalSpaceComputedTorque's
    q(4) += 1e-3;
    bare.CalcTaskKinematics(bare_data, q, v, &kin);  // ExtendedOperationalSpaceComputedTorque's
    queries += testing::allocation_count().load() - before;
    q(4) -= 2e-3;
    before = testing::allocation_count().load();
    cm->FixInput(model.input("q"), q);
    co->FixInput(os.input("q"), q);
    ce->FixInput(ext.input("q"), q);
    evaluate_all();
    blocks += testing::allocation_count().load() - before;
  }
  EXPECT_EQ(blocks, queries) << "the plant/ queries alone allocate " << queries << " times";
  RecordProperty("plant_query_allocations", static_cast<int>(queries));
}

TEST(BlocksAllocation, PoseTrajectoryAndPoseLawDoNotAllocate) {
  // A 3-D line + arc + line with a 30 deg attitude change, tracked by a pose PD law whose
  // "measured" pose is the same path 0.2 s late (so every error term is nonzero).
  const testing::PoseTestPath path;
  DiagramBuilder builder("pose");
  auto& desired = builder.Add<EndEffectorTrajectory>("desired", path.Segments(), 0.5);
  auto& measured = builder.Add<EndEffectorTrajectory>("measured", path.Segments(), 0.7);
  auto& pd = builder.Add<OperationalPdLaw>("pd", TaskKind::kPose);
  builder.Connect(measured.output("X_d"), pd.input("X"));
  builder.Connect(measured.output("Xd_d"), pd.input("Xd"));
  builder.Connect(desired.output("X_d"), pd.input("X_d"));
  builder.Connect(desired.output("Xd_d"), pd.input("Xd_d"));
  builder.Connect(desired.output("Xdd_d"), pd.input("Xdd_d"));
  auto diagram = builder.Build();
  Context context(*diagram);
  context.SetTime(0.0);
  context.Eval(pd.output("Xdd_c"));  // the first evaluation may size buffers
  Eigen::VectorXd X(7), Xd(6), Xdd(6);
  double sum = 0.0;
  const long before = testing::allocation_count().load();
  for (double t = 0.0; t < 6.0; t += 0.01) {
    context.SetTime(t);
    sum += context.Eval(pd.output("Xdd_c")).norm();
    desired.Evaluate(t, X, Xd, Xdd);  // the direct call too
    sum += X.norm() + Xd.norm() + Xdd.norm();
  }
  EXPECT_EQ(testing::allocation_count().load() - before, 0);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
}  // namespace iac
