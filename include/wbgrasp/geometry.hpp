// wbgrasp: the geometry module (thesis 3.4, 5.6.2, 6.3-6.4): primitives, objects of primitives in
// a line, their frames and mass properties, surface and distance queries, sampling, generation.
#pragma once

#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/concepts/shape.hpp"
#include "wbgrasp/geometry/convex_distance.hpp"
#include "wbgrasp/geometry/eigen_traits.hpp"
#include "wbgrasp/geometry/interior_samples.hpp"
#include "wbgrasp/geometry/mass_properties.hpp"
#include "wbgrasp/geometry/nearest_point.hpp"
#include "wbgrasp/geometry/object_frame.hpp"
#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/geometry/placement.hpp"
#include "wbgrasp/geometry/random_objects.hpp"
#include "wbgrasp/geometry/resting_pose.hpp"
#include "wbgrasp/geometry/shapes.hpp"
#include "wbgrasp/geometry/surface_point.hpp"
