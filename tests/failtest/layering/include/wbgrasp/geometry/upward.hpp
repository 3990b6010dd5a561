// A deliberate layering violation for the check's own test: geometry (layer 2) including io (11).
#pragma once

#include "wbgrasp/io/object_json.hpp"
