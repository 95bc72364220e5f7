#pragma once
// Which raster path the editor draws with: the one asked for, or with "auto" the faster for this
// device and driver, timed on the open scene the first time and then kept in the settings.
#include <string>

#include "editor/Settings.h"
#include "render/Renderer.h"

namespace oe::editor {

// "NAME (vendor V, device D, driver N)": the settings key of a device and driver.
std::string rasterDeviceKey(const VkPhysicalDeviceProperties& p);

// Puts the renderer on the path `asked` names. For "auto": the cached choice for this device,
// or (timing frames of `params` offscreen at `extent`) the faster path, stored in `settings`.
// Prints one "raster: ..." line saying which and why.
void selectRasterPath(render::Renderer& renderer, const vk::VulkanContext& ctx, const std::string& asked,
                      const render::FrameParams& params, VkExtent2D extent, VkFormat format,
                      Settings& settings);

}  // namespace oe::editor
