// wbgrasp: io's names for the library's Result and Error (base/result.hpp).
#pragma once

#include "wbgrasp/base/result.hpp"
#include "wbgrasp/base/messages.hpp"

namespace wbgrasp::io {
using wbgrasp::BadResultAccess;
using wbgrasp::Error;
using wbgrasp::Result;
}  // namespace wbgrasp::io
