// Preview pictures of the generated assets, drawn on the CPU (raster.hpp), so the characters
// and the set can be looked at before the Vulkan renderer exists.
#pragma once

#include <string>
#include <vector>

#include "avatar.hpp"
#include "studio.hpp"

namespace mesen::assets {

// Host and guest, front and side, and their faces neutral and with expressions and gaze.
void write_avatars_preview(const std::vector<BuiltAvatar>& avatars, const std::string& png_path);
// The set from the wide camera's side, lit from the key lights' direction.
void write_studio_preview(const StudioSet& set, const std::string& png_path);

}  // namespace mesen::assets
