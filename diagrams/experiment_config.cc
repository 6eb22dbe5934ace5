#include "diagrams/experiment_config.h"

#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace iac {

namespace {

double ParseNumber(const std::string& key, const std::string& text) {
  size_t used = 0;
  double value;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value)) {
    throw std::invalid_argument("--set " + key + ": expected a finite number, got '" + text + "'");
  }
  return value;
}

template <class Enum>
Enum ParseChoice(const std::string& key, const std::string& text,
                 const std::vector<std::pair<std::string, Enum>>& choices) {
  std::string names;
  for (const auto& [name, value] : choices) {
    if (name == text) return value;
    names += (names.empty() ? "" : ", ") + name;
  }
  throw std::invalid_argument("--set " + key + ": expected one of " + names + ", got '" + text +
                              "'");
}

template <class Enum>
std::string ChoiceName(Enum value, const std::vector<std::pair<std::string, Enum>>& choices) {
  for (const auto& [name, v] : choices) {
    if (v == value) return name;
  }
  return "?";
}

const std::vector<std::pair<std::string, ControlLaw>> kLaws{{"paper", ControlLaw::kPaper},
                                                            {"extended", ControlLaw::kExtended}};
const std::vector<std::pair<std::string, Adaptation>> kAdaptations{
    {"none", Adaptation::kNone}, {"integrated", Adaptation::kIntegrated}};
const std::vector<std::pair<std::string, InitialEstimate>> kInitials{
    {"nominal", InitialEstimate::kNominal}, {"identity", InitialEstimate::kIdentity}};
const std::vector<std::pair<std::string, EstimatorForm>> kForms{
    {"information", EstimatorForm::kInformation},
    {"covariance", EstimatorForm::kCovariance},
    {"sampled", EstimatorForm::kSampled}};
const std::vector<std::pair<std::string, ExtendedForm>> kExtendedForms{
    {"composed", ExtendedForm::kComposed}, {"direct", ExtendedForm::kDirect}};
const std::vector<std::pair<std::string, InverseEstimate::Symmetry>> kSymmetries{
    {"keep_skew", InverseEstimate::Symmetry::kKeepSkew},
    {"symmetrize", InverseEstimate::Symmetry::kSymmetrize}};
const std::vector<std::pair<std::string, IntegrationScheme>> kSchemes{
    {"rk4", IntegrationScheme::kRungeKutta4}, {"dopri5", IntegrationScheme::kDormandPrince54}};

/// One settable parameter: its description and how to read and write it.
struct Key {
  std::string description;
  std::function<void(ExperimentConfig&, const std::string& key, const std::string& text)> set;
  std::function<std::string(const ExperimentConfig&)> get;
};

/// The shortest text that reads back as exactly `v` (1e-06, not 9.9999999999999995e-07).
std::string Text(double v) {
  for (int digits = 6;; ++digits) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    if (digits >= 17 || std::stod(s.str()) == v) return s.str();
  }
}

Key Number(std::string description, double ExperimentConfig::*field) {
  return {std::move(description),
          [field](ExperimentConfig& c, const std::string& k, const std::string& t) {
            c.*field = ParseNumber(k, t);
          },
          [field](const ExperimentConfig& c) { return Text(c.*field); }};
}

Key Simulator(std::string description, double SimulatorConfig::*field) {
  return {std::move(description),
          [field](ExperimentConfig& c, const std::string& k, const std::string& t) {
            c.simulator.*field = ParseNumber(k, t);
          },
          [field](const ExperimentConfig& c) { return Text(c.simulator.*field); }};
}

template <class Enum>
Key Choice(std::string description, Enum ExperimentConfig::*field,
           const std::vector<std::pair<std::string, Enum>>& choices) {
  std::string names;
  for (const auto& [name, value] : choices) names += (names.empty() ? "" : "|") + name;
  return {std::move(description) + " (" + names + ")",
          [field, &choices](ExperimentConfig& c, const std::string& k, const std::string& t) {
            c.*field = ParseChoice(k, t, choices);
          },
          [field, &choices](const ExperimentConfig& c) { return ChoiceName(c.*field, choices); }};
}

const std::map<std::string, Key>& Registry() {
  static const std::map<std::string, Key> keys{
      {"spacecraft_mass",
       Number("kg, spacecraft mass (true and model)", &ExperimentConfig::spacecraft_mass)},
      {"spacecraft_inertia", Number("kg m^2, spacecraft inertia (true and model)",
                                    &ExperimentConfig::spacecraft_inertia)},
      {"payload_mass",
       Number("kg, true payload at the end effector", &ExperimentConfig::payload_mass)},
      {"release_time", Number("s, payload release; < 0: never", &ExperimentConfig::release_time)},
      {"model_payload_mass", Number("kg, payload mass assumed by the controller's nominal model",
                                    &ExperimentConfig::model_payload_mass)},
      {"law", Choice("control law", &ExperimentConfig::law, kLaws)},
      {"adaptation", Choice("adaptation", &ExperimentConfig::adaptation, kAdaptations)},
      {"initial_estimate",
       Choice("estimator's initial estimate", &ExperimentConfig::initial_estimate, kInitials)},
      {"estimator_form", Choice("estimator form", &ExperimentConfig::estimator_form, kForms)},
      {"k0", Number("P(0) = k0 I, eq. (17)", &ExperimentConfig::k0)},
      {"reset_period",
       Number("s, covariance resets, eq. (18); 0: none", &ExperimentConfig::reset_period)},
      {"alpha", Number("eigenvalue floor of Mbar", &ExperimentConfig::alpha)},
      {"kp", Number("1/s^2, position gain, eq. (50)", &ExperimentConfig::kp)},
      {"kv", Number("1/s, velocity gain, eq. (50)", &ExperimentConfig::kv)},
      {"sample_period",
       Number("s, controller sample-and-hold period", &ExperimentConfig::sample_period)},
      {"extended_form", Choice("extended law: what its estimator measures",
                               &ExperimentConfig::extended_form, kExtendedForms)},
      {"ext_singular_threshold", Number("extended law: damping when s_min(A) < this * s_max(A)",
                                        &ExperimentConfig::ext_singular_threshold)},
      {"ext_max_damping", Number("extended law: largest damping, relative to s_max(A)",
                                 &ExperimentConfig::ext_max_damping)},
      {"inverse_symmetry", Choice("eq. 51 with IAC: skew part of Mbar",
                                  &ExperimentConfig::inverse_symmetry, kSymmetries)},
      {"t_end", Number("s, end of the run", &ExperimentConfig::t_end)},
      {"log_period", Number("s, CSV row period", &ExperimentConfig::log_period)},
      {"divergence_error", Number("m, tracking error at which a run counts as diverged",
                                  &ExperimentConfig::divergence_error)},
      {"divergence_torque", Number("N m, joint torque at which a run counts as diverged",
                                   &ExperimentConfig::divergence_torque)},
      {"integrator",
       Key{"integrator (rk4|dopri5)",
           [](ExperimentConfig& c, const std::string& k, const std::string& t) {
             c.simulator.integrator = ParseChoice(k, t, kSchemes);
           },
           [](const ExperimentConfig& c) { return ChoiceName(c.simulator.integrator, kSchemes); }}},
      {"fixed_step", Simulator("s, RK4 step", &SimulatorConfig::fixed_step)},
      {"abs_tol", Simulator("dopri5 absolute tolerance", &SimulatorConfig::abs_tol)},
      {"rel_tol", Simulator("dopri5 relative tolerance", &SimulatorConfig::rel_tol)},
      {"max_step", Simulator("s, dopri5 largest step", &SimulatorConfig::max_step)},
      {"min_step",
       Simulator("s, dopri5 smallest step before the run fails", &SimulatorConfig::min_step)},
  };
  return keys;
}

std::string ValidKeys() {
  std::string names;
  for (const auto& [name, key] : Registry()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

RobotParameters Robot(const ExperimentConfig& c, double payload) {
  RobotParameters p = RobotParameters::Paper();
  p.base_mass = c.spacecraft_mass;
  p.base_inertia = c.spacecraft_inertia;
  p.payload_mass = payload;
  return p;
}

}  // namespace

RobotParameters ExperimentConfig::TrueRobot() const { return Robot(*this, payload_mass); }

RobotParameters ExperimentConfig::NominalRobot() const { return Robot(*this, model_payload_mass); }

void ExperimentConfig::Set(const std::string& key, const std::string& value) {
  auto it = Registry().find(key);
  if (it == Registry().end()) {
    throw std::invalid_argument("--set: unknown key '" + key + "'; valid keys: " + ValidKeys());
  }
  it->second.set(*this, key, value);
}

std::string ExperimentConfig::Get(const std::string& key) const {
  auto it = Registry().find(key);
  if (it == Registry().end()) {
    throw std::invalid_argument("unknown key '" + key + "'; valid keys: " + ValidKeys());
  }
  return it->second.get(*this);
}

const std::map<std::string, std::string>& ExperimentConfig::Keys() {
  static const std::map<std::string, std::string> keys = [] {
    std::map<std::string, std::string> out;
    for (const auto& [name, key] : Registry()) out[name] = key.description;
    return out;
  }();
  return keys;
}

void ExperimentConfig::Validate() const {
  auto require = [this](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("experiment '" + name + "': " + what);
  };
  require(spacecraft_mass > 0, "spacecraft_mass must be > 0");
  require(spacecraft_inertia > 0, "spacecraft_inertia must be > 0");
  require(payload_mass >= 0, "payload_mass must be >= 0");
  require(model_payload_mass >= 0, "model_payload_mass must be >= 0");
  require(k0 > 0, "k0 must be > 0");
  require(reset_period >= 0, "reset_period must be >= 0");
  require(alpha > 0, "alpha must be > 0");
  require(kp >= 0 && kv >= 0, "kp and kv must be >= 0");
  require(sample_period > 0, "sample_period must be > 0");
  require(ext_singular_threshold > 0 && ext_max_damping > 0,
          "ext_singular_threshold and ext_max_damping must be > 0");
  require(t_end > 0, "t_end must be > 0");
  require(log_period > 0, "log_period must be > 0");
  require(divergence_error > 0 && divergence_torque > 0, "divergence bounds must be > 0");
  if (simulator.integrator == IntegrationScheme::kRungeKutta4) {
    require(simulator.fixed_step > 0 && simulator.fixed_step <= sample_period,
            "fixed_step must be in (0, sample_period]");
  }
  TrueRobot().Validate();
  NominalRobot().Validate();
}

}  // namespace iac
