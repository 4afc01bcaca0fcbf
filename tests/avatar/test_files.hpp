// The VRM 1.0, VRM 0.x and plain glTF test avatars the avatar tests share.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gltf_builder.hpp"

namespace mesen::avatar::test {

std::vector<std::uint8_t> vrm1_glb(const std::string& extra_vrm_members = "");
std::vector<std::uint8_t> vrm0_glb();
std::vector<std::uint8_t> plain_glb(bool eyes = true);
// The VRM 1.0 extension's JSON, so a test can damage one field.
std::string vrm1_extension(const std::string& human_bones);

}  // namespace mesen::avatar::test
