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
  /// The links' `<collision>` geometry, as shapes in B: an animation draws a link's in place
  /// of a visual mesh it cannot inline (Franka's Panda: 10.5 MB of Collada visuals, 0.13 MB
  /// of STL collision meshes). Never used for dynamics or contact.
  std::vector<VisualShape> collisions;
};

}  // namespace iac
