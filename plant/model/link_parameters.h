#pragma once

namespace iac {

/// Mass data of one rigid link of the planar arm (Table 1 of the paper). The link's frame
/// has its origin on the link's inboard joint and its x-axis along the link, towards the
/// next joint (or the end-effector tip) at (length, 0).
struct LinkParameters {
  double length = 2.0;      ///< m, joint to next joint (or to the tip)
  double mass = 25.0;       ///< kg
  double com_offset = 1.0;  ///< m, centre of mass from the joint, along the link
  double inertia = 8.3;     ///< kg m^2, about the centre of mass, about the plane's normal
};

}  // namespace iac
