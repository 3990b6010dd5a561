// wbgrasp: the io module: JSON file formats (objects, robots, demonstration streams, grasp
// sequences, template databases, quality coefficients and labels; results as the stages land),
// robots from URDF with a sidecar (and the small XML reader it uses), errors as values, atomic writes.
#pragma once

#include "wbgrasp/io/adaptation_json.hpp"
#include "wbgrasp/io/atomic_write.hpp"
#include "wbgrasp/io/database_json.hpp"
#include "wbgrasp/io/json_input.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/learning_set.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/result.hpp"
#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/io/robot_urdf.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/io/stream_json.hpp"
#include "wbgrasp/io/xml.hpp"
