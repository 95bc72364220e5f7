// Drawing one model type offscreen with the capture pipeline (unlit, single-sampled, both faces):
// the impostor views and the palette thumbnails.
#include <cstring>

#include "render/scene/GpuModels.h"

namespace oe::render {

GpuModels::CaptureTarget GpuModels::createCaptureTarget(uint32_t size) {
  CaptureTarget t;
  t.size = size;
  vk::ImageDesc cd;
  cd.extent = {size, size};
  cd.format = VK_FORMAT_R8G8B8A8_SRGB;
  cd.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  t.colour = vk::createImage(ctx_, cd);
  vk::ImageDesc dd = cd;
  dd.format = VK_FORMAT_D32_SFLOAT;
  dd.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  dd.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
  t.depth = vk::createImage(ctx_, dd);
  GpuInstance identity{glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, 0, 1), glm::uvec4(0)};
  t.instance = vk::createBuffer(ctx_, sizeof identity, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true);
  std::memcpy(t.instance.mapped, &identity, sizeof identity);
  return t;
}

void GpuModels::destroyCaptureTarget(CaptureTarget& t) {
  vk::destroyImage(ctx_, t.colour);
  vk::destroyImage(ctx_, t.depth);
  vk::destroyBuffer(ctx_, t.instance);
}

void GpuModels::drawCapture(VkCommandBuffer cmd, const CaptureTarget& t, uint32_t type,
                            const glm::mat4& viewProj, glm::vec4 clear) {
  vk::transition(cmd, t.colour.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  vk::transition(cmd, t.depth.image, VK_IMAGE_ASPECT_DEPTH_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  ca.imageView = t.colour.view;
  ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  ca.clearValue.color = {{clear.r, clear.g, clear.b, clear.a}};
  VkRenderingAttachmentInfo da = vk::clearedDepthAttachment(t.depth.view, VK_ATTACHMENT_STORE_OP_DONT_CARE);
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, {t.size, t.size}};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &ca;
  ri.pDepthAttachment = &da;
  vkCmdBeginRendering(cmd, &ri);
  vk::setViewportAndScissor(cmd, {t.size, t.size});
  VkDescriptorSet sets[2] = {frameSet_, set_};
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 2, sets, 0, nullptr);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, capture_);
  VkBuffer vbs[2] = {vertices_.buffer, t.instance.buffer};
  VkDeviceSize offs[2] = {0, 0};
  vkCmdBindVertexBuffers(cmd, 0, 2, vbs, offs);
  vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
  ModelPush push{viewProj, glm::vec4(0.0f), glm::vec4(0.0f)};
  for (const GpuPart& p : types_[type].parts) {
    push.draw = glm::vec4(p.layer, 0.0f, 0.0f, 0.0f);  // no leaf cut-off: every card
    push.shape = glm::vec4((p.cutout ? flags::kCutout : 0.0f) + flags::kUnlit, 0, 0, 0);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof push, &push);
    vkCmdDrawIndexed(cmd, p.indexCount, 1, p.firstIndex, p.vertexOffset, 0);
  }
  vkCmdEndRendering(cmd);
  vk::transition(cmd, t.colour.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
}

}  // namespace oe::render
