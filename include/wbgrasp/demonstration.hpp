// wbgrasp: the demonstration module (thesis ch. 4): demonstration streams, keyframes and grasp
// sequences, keyframe reduction, recording a demonstration in a world, and the teleoperation controller. File formats:
// io/stream_json.hpp and io/sequence_json.hpp.
#pragma once

#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/demonstration/reduce_keyframes.hpp"
#include "wbgrasp/demonstration/stream.hpp"
#include "wbgrasp/demonstration/teleoperation.hpp"
