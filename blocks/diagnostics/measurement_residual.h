#pragma once

#include <string>

#include "framework/leaf_block.h"

namespace iac {

/// The residual of the measurement equation (12) for a given estimate:
///   r = z - C xbar,   row i: r_i = z_i - [u^T, 1] xbar_i   (eq. 19),
/// which is -C x_e, the paper's driving function g of eqs. (24, 29). For a fixed
/// (non-adaptive) model it shows how wrong that model's prediction of z is (Fig. 5).
///
/// Inputs: "u" (n), "z" (m), "xbar" ((n+1) x m: column i is x_i = [m_i; b_i]).
/// Output: "residual" (m), direct feedthrough from all inputs.
class MeasurementResidual : public LeafBlock {
 public:
  MeasurementResidual(std::string name, int num_inputs, int num_measurements);
};

}  // namespace iac
