#include "diagrams/experiment_catalog.h"

#include <stdexcept>

namespace iac {

namespace {

ExperimentConfig Make(std::string name, std::string description, double payload,
                      double model_payload, double release, Adaptation adaptation,
                      InitialEstimate initial, ControlLaw law) {
  ExperimentConfig c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.payload_mass = payload;
  c.model_payload_mass = model_payload;
  c.release_time = release;
  c.adaptation = adaptation;
  c.initial_estimate = initial;
  c.law = law;
  return c;
}

std::vector<ExperimentConfig> MakeAll() {
  using A = Adaptation;
  using I = InitialEstimate;
  std::vector<ExperimentConfig> all;
  for (ControlLaw law : {ControlLaw::kPaper, ControlLaw::kExtended}) {
    const bool ext = law == ControlLaw::kExtended;
    const std::string suffix = ext ? "-ext" : "";
    const std::string form = ext ? " (extended law)" : " (eq. 51)";
    if (!ext) {
      all.push_back(Make("fig2", "no payload, true parameters known: the ideal PD response" + form,
                         0, 0, -1, A::kNone, I::kNominal, law));
      all.push_back(Make("fig3", "200 kg payload unknown, no adaptation" + form, 200, 0, -1,
                         A::kNone, I::kNominal, law));
    }
    all.push_back(Make("fig4" + suffix, "200 kg payload unknown, IAC, xbar(0) nominal" + form, 200,
                       0, -1, A::kIntegrated, I::kNominal, law));
    all.push_back(Make("fig4b" + suffix,
                       "200 kg payload unknown, IAC, xbar(0): M = I, b = 0" + form, 200, 0, -1,
                       A::kIntegrated, I::kIdentity, law));
    all.push_back(Make("fig7" + suffix,
                       "505 kg payload known, dropped at 0.5 s, no adaptation" + form, 505, 505,
                       0.5, A::kNone, I::kNominal, law));
    all.push_back(Make("fig8" + suffix, "505 kg payload dropped unexpectedly at 0.5 s, IAC" + form,
                       505, 505, 0.5, A::kIntegrated, I::kNominal, law));
  }
  return all;
}

}  // namespace

const std::vector<ExperimentConfig>& PaperExperiments() {
  static const std::vector<ExperimentConfig> all = MakeAll();
  return all;
}

const ExperimentConfig& FindExperiment(const std::string& name) {
  std::string names;
  for (const auto& e : PaperExperiments()) {
    if (e.name == name) return e;
    names += (names.empty() ? "" : ", ") + e.name;
  }
  throw std::invalid_argument("unknown experiment '" + name + "'; experiments: " + names);
}

}  // namespace iac
