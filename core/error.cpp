#include "core/error.h"

namespace mjnav::internal {

void ThrowError(const std::string& message) { throw Error(message); }

}  // namespace mjnav::internal
