// wbgrasp: the robot module (thesis 3.2, 3.3.1): the robot description as a value, its body parts,
// hands and preshapes, forward and inverse kinematics, and its model of RobotKinematics. The robot
// file format is io/robot_json.hpp.
#pragma once

#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/robot/inverse_kinematics.hpp"
#include "wbgrasp/robot/robot_data.hpp"
#include "wbgrasp/robot/robot_model.hpp"
#include "wbgrasp/robot/robot_traits.hpp"
