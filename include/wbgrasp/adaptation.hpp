// wbgrasp: the adaptation module (thesis ch. 6): functional group sets and the candidate
// alignments of a template with a new object (rotations, left-right flip), dimensionally
// normalised coordinates and contact mapping, the ten penalties, quality, coefficient learning,
// and adapt_candidates / map_sequence that run them. Files: io/adaptation_json.hpp.
#pragma once

#include "wbgrasp/adaptation/adapt.hpp"
#include "wbgrasp/adaptation/arm_fit.hpp"
#include "wbgrasp/adaptation/functional_groups.hpp"
#include "wbgrasp/adaptation/group_shape.hpp"
#include "wbgrasp/adaptation/normalized_coordinates.hpp"
#include "wbgrasp/adaptation/quality.hpp"
#include "wbgrasp/adaptation/volume_ratios.hpp"
