#include "agent/common/modality.h"

#include "core/error.h"

namespace mjnav::agent {

int ChannelsOf(const std::string& modality) {
  if (modality == "depth") return 2;
  if (modality == "rgb") return 3;
  if (modality == "rgbd") return 5;
  MJNAV_FAIL("--modality: '" << modality << "' (expected depth, rgb or rgbd)");
}

}  // namespace mjnav::agent
