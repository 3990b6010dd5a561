// wbgrasp: the demonstration module (thesis ch. 4): demonstration streams, keyframes and grasp
// sequences, keyframe reduction, and recording a demonstration in a world. File formats:
// io/stream_json.hpp and io/sequence_json.hpp.
#pragma once

#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/demonstration/reduce_keyframes.hpp"
#include "wbgrasp/demonstration/stream.hpp"
