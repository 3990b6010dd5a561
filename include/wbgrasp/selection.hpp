// wbgrasp: the selection module (thesis ch. 5): the eight features and their three rotations,
// feature scaling, nearest feature vectors (brute force and a k-d tree), the template database
// and the ranking of templates for a new object. File format: io/database_json.hpp.
#pragma once

#include "wbgrasp/selection/database.hpp"
#include "wbgrasp/selection/features.hpp"
#include "wbgrasp/selection/nearest_features.hpp"
