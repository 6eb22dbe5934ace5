#pragma once

// Test helper: two run summaries compared number for number.

#include <cmath>

#include <gtest/gtest.h>

#include "diagrams/run/run_summary.h"

namespace iac::testing {

/// Equal doubles, NaN equal to NaN.
inline void ExpectSame(double a, double b, const char* what) {
  if (std::isnan(a) && std::isnan(b)) return;
  EXPECT_EQ(a, b) << what;
}

/// Every field but the wall time.
inline void ExpectSameSummary(const RunSummary& a, const RunSummary& b) {
  ExpectSame(a.rms_error_m, b.rms_error_m, "rms_error_m");
  ExpectSame(a.max_error_m, b.max_error_m, "max_error_m");
  ExpectSame(a.final_error_m, b.final_error_m, "final_error_m");
  ExpectSame(a.orientation_rms_deg, b.orientation_rms_deg, "orientation_rms_deg");
  ExpectSame(a.orientation_max_deg, b.orientation_max_deg, "orientation_max_deg");
  ExpectSame(a.base_attitude_change_deg, b.base_attitude_change_deg, "base_attitude_change_deg");
  ExpectSame(a.obstacle_clearance_m, b.obstacle_clearance_m, "obstacle_clearance_m");
  ExpectSame(a.peak_torque_Nm, b.peak_torque_Nm, "peak_torque_Nm");
  ExpectSame(a.actuator_work_J, b.actuator_work_J, "actuator_work_J");
  ExpectSame(a.param_error_final, b.param_error_final, "param_error_final");
  ExpectSame(a.momentum_drift_rel, b.momentum_drift_rel, "momentum_drift_rel");
  ExpectSame(a.max_rho_G, b.max_rho_G, "max_rho_G");
  EXPECT_EQ(a.diverged, b.diverged);
  ExpectSame(a.end_time_s, b.end_time_s, "end_time_s");
  EXPECT_EQ(a.steps, b.steps);
}

}  // namespace iac::testing
