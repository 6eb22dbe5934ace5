#pragma once

#include <string>
#include <vector>

#include "diagrams/experiment_config.h"

namespace iac {

/// The paper's Section VI experiments (Figs. 2-9) and their extended-law twins:
///   fig2   no payload, controller knows the truth (the ideal PD response)
///   fig3   200 kg payload unknown to the controller, no adaptation
///   fig4   200 kg payload, Integrated Adaptive Control, xbar(0) from the nominal model
///   fig4b  as fig4 with xbar(0): M = I, b = 0
///   fig7   505 kg payload known, released at 0.5 s, no adaptation
///   fig8   the same release with Integrated Adaptive Control
///   fig4-ext, fig4b-ext, fig7-ext, fig8-ext: the same with the extended law.
/// Figs. 5, 6 and 9 are views of fig3, fig4 and fig8.
const std::vector<ExperimentConfig>& PaperExperiments();
/// The experiment called `name`; throws std::invalid_argument listing the names.
const ExperimentConfig& FindExperiment(const std::string& name);

}  // namespace iac
