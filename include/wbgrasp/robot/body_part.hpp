// wbgrasp: the robot's vocabulary (body parts, sides, preshapes, collision shapes) lives with the
// concepts written in it (concepts/body_part.hpp); this is the robot module's name for it.
#pragma once

#include "wbgrasp/concepts/body_part.hpp"
