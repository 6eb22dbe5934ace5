#pragma once

#include <string>
#include <vector>

#include "plant/model/mass_properties.h"
#include "plant/model/visual_shape.h"

namespace iac {

/// One rigid body of a RobotModel: the base or an arm link, with every URDF link rigidly
/// attached to it merged in. Everything is expressed in the body frame B, which is the frame
/// of the URDF link that roots the body (for a planar base: that frame turned so that its z
/// axis is the plane normal; see RobotModel).
struct RobotBody {
  std::string name;                ///< the URDF link that roots the body
  MassProperties mass_properties;  ///< in B, of every link merged into the body
  std::vector<VisualShape> visuals;
};

}  // namespace iac
