#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "blocks/estimation/estimator_settings.h"
#include "blocks/estimation/inverse_estimate_settings.h"
#include "framework/simulator_config.h"
#include "plant/model/coordinates.h"
#include "plant/plant_engine.h"

namespace iac {

class RobotModel;

/// Which operational-space computed-torque law closes the loop.
enum class ControlLaw {
  kPaper,     ///< eqs. (49, 51) with the measured spacecraft acceleration (sampled loop)
  kExtended,  ///< our extension: u = A^# (Xdd_c - d), no spacecraft-acceleration loop
};

/// What the extended law's estimator measures (ControlLaw::kExtended with adaptation).
enum class ExtendedForm {
  kComposed,  ///< z = [qdd_m; vd_s]; A = J_m M + J_s M_s, d = J_m b + J_s b_s + bias
  kDirect,    ///< z = Xdd, the task acceleration; xbar = [A | d] itself
};

/// Where the controller's model comes from.
enum class AdaptationKind {
  kNone,        ///< the controller's nominal model, fixed (fig2, fig3, fig7)
  kIntegrated,  ///< Integrated Adaptive Control, eqs. (12-22)
};

/// The estimator's initial estimate xbar(0).
enum class InitialEstimate {
  kNominal,   ///< from the nominal model at q(0) (the paper's Fig. 4)
  kIdentity,  ///< M = I, b = 0 (the paper's "additional runs"; direct form: A = I, d = 0)
};

/// Everything one run needs, as a scenario file says it (diagrams/scenario/scenario_reader.h reads
/// and scenario_writer.h writes the files; scenarios/ holds the shipped ones). The member
/// initializers below are the defaults, written once: a file states only what differs. SI units;
/// frames and coordinates as plant/model/coordinates.h.
struct Scenario {
  /// A rigid payload (plant/model/payload.h); a mass of 0 means "none" (so that one file serves a
  /// family of runs, e.g. payload_mass = 0 and 200 kg).
  struct PayloadSpec {
    std::string name = "payload";
    std::string frame = "tool";                                ///< the robot frame it is held on
    double mass = 0.0;                                         ///< kg
    Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< m, payload frame
    /// kg m^2 about the centre of mass, payload axes. Default: the paper's point mass, a
    /// small flat disc (I/2, I/2, I) with I = 1e-6 about z.
    Eigen::Matrix3d inertia = Eigen::Vector3d(0.5e-6, 0.5e-6, 1e-6).asDiagonal();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, hold pose in the frame
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();       ///< rad, hold pose (URDF rpy)
    std::optional<double> grasp_time;                    ///< s; none: held from the start
    std::optional<double> release_time;                  ///< s; none: never released
  };

  /// A spacecraft the arm's root link is bolted to (plant/urdf/urdf_loader.h, UrdfMount):
  /// any arm's URDF flown on a base of the scenario's.
  struct Mount {
    double mass = 500.0;  ///< kg
    /// kg m^2 about its centre of mass (at the spacecraft frame's origin); a uniform 1 m
    /// cube of 500 kg by default.
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity() * (500.0 / 6.0);
    Eigen::Vector3d size = Eigen::Vector3d::Ones();      ///< m, the box the animation draws
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, the arm's root in its frame
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();       ///< rad, the root's attitude (URDF rpy)
    BaseKind base = BaseKind::kFree;                     ///< kFree or kPlanar
    Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();  ///< planar only, in W
  };

  struct Robot {
    std::string urdf = "paper";       ///< a shipped robot or a URDF path relative to the file
    std::string end_effector;         ///< the task link; empty: the URDF's one leaf
    std::optional<double> base_mass;  ///< kg, replaces the URDF's
    std::optional<Eigen::Matrix3d> base_inertia;  ///< kg m^2 about the base's centre of mass
    std::optional<Mount> mount;                   ///< none: the URDF's own base
    /// Folders of the URDF's `package://NAME/...` meshes, by package name, relative to the
    /// scenario's folder and inside it (for the animation only).
    std::map<std::string, std::string> packages;
    Eigen::VectorXd initial_joints;    ///< rad (or m), n; empty: zeros
    Eigen::VectorXd initial_base;      ///< the base's q; empty: the URDF's pose
    Eigen::VectorXd initial_velocity;  ///< v, nv; empty: at rest
  };

  struct Task {
    TaskKind kind = TaskKind::kPlanarPosition;
    std::string frame;  ///< empty: the end effector
    Eigen::Vector3d offset_position = Eigen::Vector3d::Zero();
    Eigen::Vector3d offset_rpy = Eigen::Vector3d::Zero();
  };

  /// One piece of the desired path (blocks/trajectory/end_effector_trajectory.h), positions in the
  /// task coordinates (2 numbers for a planar task, 3 otherwise).
  struct Segment {
    enum class Kind { kLine, kArc, kHold };
    Kind kind = Kind::kLine;
    double duration = 1.0;  ///< s
    Eigen::VectorXd to;     ///< line: its end point
    /// line: its start point, if not where the path is (it must be there to 1e-9 of the
    /// path's size: the path is continuous; it lets a file state a point exactly)
    std::optional<Eigen::VectorXd> from;
    double accel = 0.25, decel = 0.25;  ///< line: trapezoid fractions of the duration
    Eigen::VectorXd center;             ///< arc: its centre (the start point is the path's)
    double sweep = 0.0;                 ///< arc: rad, counterclockwise about `normal`
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< arc in 3-D: its plane's normal
    std::optional<Eigen::Vector4d> attitude;  ///< pose task: (w, x, y, z) at the segment's end
  };

  struct Obstacle {
    Eigen::VectorXd center;  ///< task coordinates, m
    double radius = 0.0;     ///< m
  };

  struct Path {
    Eigen::VectorXd start;                                         ///< task coordinates at t = 0
    Eigen::Vector4d start_attitude = Eigen::Vector4d(1, 0, 0, 0);  ///< pose task
    std::vector<Segment> segments;
    std::vector<Obstacle> obstacles;  ///< for the summary's clearance and the figures
  };

  struct Controller {
    ControlLaw law = ControlLaw::kPaper;
    ExtendedForm extended_form = ExtendedForm::kDirect;
    /// k each; empty: OperationalPdLaw::kDefaultGain on every axis (the paper's Sec. VI)
    Eigen::VectorXd kp, kv;
    double sample_period = 1e-3;  ///< s, the sample-and-hold
    /// Damped least squares; empty: the law's defaults (DampedLeastSquares::Absolute for
    /// eq. 49, Relative for the extended law).
    std::optional<double> singular_threshold, max_damping;
    double null_kp = 0.0, null_kv = 0.0;  ///< null-space posture gains (redundant arms)
    Eigen::VectorXd q_rest;               ///< n; empty: the initial joints
    /// The payloads the controller's model believes in (its nominal model).
    std::vector<PayloadSpec> model_payloads;
    /// The engine of the controller's model (plant/make_dynamics_model.h); empty: the
    /// plant's (Scenario::plant). See ControllerModelEngine.
    std::optional<PlantEngine> model_engine;
  };

  /// The estimator's and the inverse estimate's own settings (form, k0, reset_period,
  /// reset_times, forgetting; alpha, inverse_symmetry), with the blocks' defaults.
  struct Adaptation : EstimatorSettings, InverseEstimateSettings {
    AdaptationKind kind = AdaptationKind::kNone;
    InitialEstimate initial_estimate = InitialEstimate::kNominal;
  };

  struct Logging {
    double period = 1e-3;  ///< s, CSV row period
    /// Which signal groups the CSV has (diagrams/scenario/signal_groups.h lists them and what each
    /// costs); empty: DefaultSignalGroups(), those that evaluate nothing the loop does not.
    std::vector<std::string> signals;
  };

  struct Divergence {
    double error = 2.0;   ///< m, tracking error that counts as diverged
    double torque = 1e5;  ///< N m, joint torque that counts as diverged
  };

  std::string name = "scenario";
  std::string description;
  /// The folder relative paths are resolved in (the scenario file's); not in the file.
  std::string directory = ".";
  Robot robot;
  std::vector<PayloadSpec> payloads;
  Task task;
  Path path;
  Controller controller;
  Adaptation adaptation;
  PlantEngine plant = PlantEngine::kSimbody;
  SimulatorConfig integrator;
  double duration = 10.0;  ///< s
  Logging logging;
  Divergence divergence;
  /// The robot the reader loaded (its URDF with the base overrides) and what it was loaded
  /// from, carried to the diagram and the animation so that a run loads it once; not in the
  /// file. ScenarioRobot (scenario_setup.h) uses it while `robot` and `directory` still say
  /// what it was loaded from, and loads the robot again otherwise (a scenario built or
  /// changed in code).
  struct LoadedRobot {
    Robot from;
    std::string directory;
    std::shared_ptr<const RobotModel> model;
  };
  LoadedRobot loaded_robot;
};

/// The engine the controller's model queries run on: controller.model_engine if the scenario
/// names one, else the plant's engine.
inline PlantEngine ControllerModelEngine(const Scenario& scenario) {
  return scenario.controller.model_engine.value_or(scenario.plant);
}

}  // namespace iac
