#pragma once
// The graphics pipelines that draw models, billboards and impostors (by DrawKind).
#include <vulkan/vulkan.h>

#include "render/passes/ModelDraws.h"
#include "render/vk/DeletionQueue.h"
#include "render/vk/Pipelines.h"

namespace oe::render {

// A mesh part's pipeline: model vertices (binding 0) and instances (binding 1), the model shaders,
// depth-tested; the view, shadow and impostor-capture pipelines start from it.
vk::PipelineDesc modelMeshPipelineDesc(VkPipelineLayout layout);

// For the view: shaded, into a colour target of `format` with `msaa` samples (cutouts by alpha to
// coverage when multisampled).
ModelPipelines createViewModelPipelines(VkDevice device, VkPipelineLayout layout, VkFormat format,
                                        VkSampleCountFlagBits msaa, bool cheapSampling,
                                        vk::DeletionQueue& deletion);
// For the shadow map: depth only, biased, both faces; cutouts and billboards keep their alpha test.
ModelPipelines createShadowModelPipelines(VkDevice device, VkPipelineLayout layout,
                                          vk::DeletionQueue& deletion);

}  // namespace oe::render
