#pragma once
// The input modalities of the learned agents and their channels. No torch here.

#include <string>

namespace mjnav::agent {

/// Input channels of a modality: depth 2 (normalised depth + validity mask), rgb 3, rgbd 5.
int ChannelsOf(const std::string& modality);

}  // namespace mjnav::agent
