// A custom closed loop built from the library's blocks: copy this file to start your own.
//
// The paper's free-floating robot (Tables 1-2) carries a 100 kg payload its controller does
// not know. The loop is the extended operational-space law in its direct form: the
// Integrated Adaptive estimator (eqs. 12-22, sampled form) learns the end-effector
// acceleration map Xdd = A u + d from increments of the measured end-effector velocity,
// and the law inverts it, u = A^-1 (Xdd_c - d), with Xdd_c from the PD law of eq. (50):
//
//   line -> pd -> law -> hold -> plant -> (ee_pose, ee_velocity) -> pd
//                  ^               |
//                  +--- estimator <+ (hold.u, plant.ee_velocity)
//
// It flies 0.2 m along a straight line in 3 s, holds the end point to t = 5 s, streams
// the logged signals to a CSV file, prints the tracking error and the peak torque
// (computed from the rows as they are logged), and writes the block graph as DOT.
//
// Usage: custom_diagram [DOT_FILE [CSV_FILE]]
//        (defaults custom_diagram.dot and custom_diagram.csv; render: dot -Tsvg)

#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include "blocks/control/extended_operational_space_computed_torque.h"
#include "blocks/control/operational_pd_law.h"
#include "blocks/estimation/integrated_adaptive_estimator.h"
#include "blocks/estimation/nominal_model.h"
#include "blocks/trajectory/end_effector_trajectory.h"
#include "blocks/trajectory/trapezoidal_line.h"
#include "framework/csv_log_writer.h"
#include "framework/diagram_builder.h"
#include "framework/dot_export.h"
#include "framework/log_observer_thread.h"
#include "framework/primitives/mux.h"
#include "framework/primitives/zero_order_hold.h"
#include "framework/signal_logger.h"
#include "framework/simulator.h"
#include "plant/model/planar_setup.h"
#include "plant/simbody/simbody_plant.h"

/// Tracking error |X - X_d| (m) and peak torque (N m) over the rows of the logger below
/// (ee_x, ee_y, ee_x_des, ee_y_des, u_1, u_2), accumulated as they are logged.
class TrackingStatistics : public iac::LogObserver {
 public:
  void OnRow(double, const Eigen::Ref<const Eigen::VectorXd>& row) override {
    const double error = std::hypot(row[0] - row[2], row[1] - row[3]);
    sum_squares_ += error * error;
    max_error_ = std::max(max_error_, error);
    peak_torque_ = std::max({peak_torque_, std::abs(row[4]), std::abs(row[5])});
    ++rows_;
  }
  int rows() const { return rows_; }
  double rms_error() const { return std::sqrt(sum_squares_ / std::max(1, rows_)); }
  double max_error() const { return max_error_; }
  double peak_torque() const { return peak_torque_; }

 private:
  int rows_ = 0;
  double sum_squares_ = 0.0, max_error_ = 0.0, peak_torque_ = 0.0;
};

int main(int argc, char** argv) {
  const std::string dot_path = argc > 1 ? argv[1] : "custom_diagram.dot";
  const std::string csv_path = argc > 2 ? argv[2] : "custom_diagram.csv";
  constexpr double kSamplePeriod = 1e-3;  // s, controller sample-and-hold
  constexpr double kEndTime = 5.0;        // s

  // The true robot carries 100 kg at the tip; the controller's model carries nothing.
  iac::RobotParameters truth = iac::RobotParameters::Paper();
  truth.payload_mass = 100.0;  // kg
  const iac::RobotParameters nominal = iac::RobotParameters::Paper();
  const int n = truth.num_joints();

  iac::DiagramBuilder builder("custom");
  auto& plant =
      builder.Add<iac::SimbodyPlant>("plant", iac::PlanarSetup(truth), iac::PlanarInitialQ(truth));

  // 0.2 m straight out from the initial end effector (1.5, sqrt 3) m, rest to rest in 3 s.
  const Eigen::Vector2d start(1.5, std::sqrt(3.0));
  const Eigen::Vector2d end = start + 0.2 * Eigen::Vector2d(std::cos(0.6), std::sin(0.6));
  auto line = std::make_shared<iac::TrapezoidalLine>(start, end, 3.0);
  auto& trajectory = builder.AddBlock(std::make_unique<iac::EndEffectorTrajectory>(
      "trajectory", std::vector<std::shared_ptr<const iac::TrajectorySegment>>{line}));

  auto& pd = builder.Add<iac::OperationalPdLaw>("pd");  // k_p = 4 / s^2, k_v = 4 / s
  builder.Connect(plant.output("ee_pose"), pd.input("X"));
  builder.Connect(plant.output("ee_velocity"), pd.input("Xd"));
  builder.Connect(trajectory.output("X_d"), pd.input("X_d"));
  builder.Connect(trajectory.output("Xd_d"), pd.input("Xd_d"));
  builder.Connect(trajectory.output("Xdd_d"), pd.input("Xdd_d"));

  // The estimator of [A | d], started from the nominal (payload-free) model at t = 0.
  const iac::NominalModel model("model", iac::PlanarSetup(nominal));
  const Eigen::VectorXd q0 = iac::PlanarInitialQ(nominal), v0 = Eigen::VectorXd::Zero(3 + n);
  iac::IntegratedAdaptiveEstimatorConfig estimator_config;
  estimator_config.num_inputs = n;
  estimator_config.num_measurements = 2;
  estimator_config.form = iac::EstimatorForm::kSampled;
  estimator_config.sample_period = kSamplePeriod;
  estimator_config.initial_estimate = TaskEstimate(model.model(), q0, v0);
  auto& estimator = builder.Add<iac::IntegratedAdaptiveEstimator>("estimator", estimator_config);

  auto& law = builder.Add<iac::ExtendedOperationalSpaceComputedTorque>("law", n, 2);
  auto& hold = builder.Add<iac::ZeroOrderHold>("hold", kSamplePeriod, Eigen::VectorXd::Zero(n));
  builder.Connect(pd.output("Xdd_c"), law.input("Xdd_c"));
  builder.Connect(estimator.output("xbar"), law.input("xbar"));
  builder.Connect(law.output("u"), hold.input("u"));
  builder.Connect(hold.output("y"), plant.input("u"));
  builder.Connect(hold.output("y"), estimator.input("u"));
  builder.Connect(plant.output("ee_velocity"), estimator.input("v"));

  // Log the actual and desired end effector every 10 ms.
  auto& signals = builder.Add<iac::Mux>("log_signals", std::vector<int>{2, 2, n});
  builder.Connect(plant.output("ee_pose"), signals.input("u0"));
  builder.Connect(trajectory.output("X_d"), signals.input("u1"));
  builder.Connect(hold.output("y"), signals.input("u2"));
  const std::vector<std::string> columns{"ee_x", "ee_y", "ee_x_des", "ee_y_des", "u_1", "u_2"};
  auto& logger = builder.Add<iac::SignalLogger>("log", columns, 0.01);
  builder.Connect(signals.output("y"), logger.input("u"));

  // The logger keeps no rows: it hands each one to its observers (declared before the
  // simulator, so they outlive its context), here through a LogObserverThread, which runs
  // them on a thread of its own so that formatting the CSV does not slow the simulation.
  // Read them only after its Finish(). The CSV appears, complete, at Commit().
  const std::unique_ptr<iac::Diagram> diagram = builder.Build();
  iac::CsvLogWriter csv(csv_path, columns);
  TrackingStatistics statistics;
  iac::LogObserverThread observers(static_cast<int>(columns.size()), {&csv, &statistics});
  iac::Simulator simulator(*diagram);
  logger.AddObserver(simulator.mutable_context(), observers);
  const iac::SimulationResult result = simulator.AdvanceTo(kEndTime);
  observers.Finish();
  if (!result.reached_end()) {
    std::cerr << "custom_diagram: stopped at t = " << result.time << " s: " << result.message
              << "\n";
    return 1;
  }
  csv.Commit();  // throws naming the file if any write failed
  std::cout << "custom_diagram: 100 kg unknown payload, " << statistics.rows()
            << " samples to t = " << result.time << " s in " << csv_path << ": rms error "
            << statistics.rms_error() << " m, max error " << statistics.max_error()
            << " m, peak torque " << statistics.peak_torque() << " N m\n";

  std::ofstream dot(dot_path);
  iac::WriteDot(*diagram, dot);
  if (!dot) {
    std::cerr << "custom_diagram: cannot write '" << dot_path << "'\n";
    return 1;
  }
  std::cout << "custom_diagram: block graph in " << dot_path << " (render: dot -Tsvg " << dot_path
            << " -o custom_diagram.svg)\n";
  return 0;
}
