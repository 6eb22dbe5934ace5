#pragma once

namespace iac {

/// The continuous integrators (Boost.Odeint steppers).
enum class IntegrationScheme {
  kRungeKutta4,      ///< classic fixed-step RK4, step `fixed_step`
  kDormandPrince54,  ///< adaptive Dormand-Prince 5(4) with error control
};

/// How a Simulator integrates. Times in seconds.
struct SimulatorConfig {
  IntegrationScheme integrator = IntegrationScheme::kRungeKutta4;
  double fixed_step = 1e-3;    ///< RK4 step; the last step before an event is shortened
  double initial_step = 1e-4;  ///< first trial step of the adaptive integrator
  double abs_tol = 1e-8;       ///< adaptive: absolute error tolerance per state element
  double rel_tol = 1e-8;       ///< adaptive: relative error tolerance
  double min_step = 1e-12;     ///< adaptive: a step that must shrink below this is an error
  double max_step = 0.1;       ///< adaptive: upper bound on the step
};

}  // namespace iac
