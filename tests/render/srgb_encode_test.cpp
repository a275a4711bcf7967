// encodeSrgb (shaders/common.glsl), the sRGB encoding every multisampled frame's fragment shaders write
// into its UNORM samples, run on lavapipe by a probe compute shader (shaders/srgb_probe.comp here) over
// 65,536 linear values from 0 to 1, against the exact transfer function of IEC 61966-2-1. The shaders'
// version is a fitted combination of square roots rather than pow(), so this is what holds it to the
// curve: every value within 0.012 of one 8-bit level (the fit's own error is 0.008), and so the byte it
// rounds to is the exact curve's or, right at a rounding boundary, its neighbour (0.5% of inputs).
#include <sketchform/render/vulkan_interop.hpp>

#include "render/render_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace {
#include "srgb_probe.comp.h"
}  // namespace

namespace sf {
namespace {

double exactSrgb(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

// The probe's results for `count` inputs i / (count - 1), or a failed expectation and an empty vector.
class SrgbEncodeTest : public testing::SyncValidatedRenderTest {
protected:
    void TearDown() override {
        if (context_) destroy(vulkan::device(context()));
        testing::SyncValidatedRenderTest::TearDown();
    }
    void destroy(VkDevice device) {
        if (pipeline_) vkDestroyPipeline(device, pipeline_, nullptr);
        if (pipelineLayout_) vkDestroyPipelineLayout(device, pipelineLayout_, nullptr);
        if (pool_) vkDestroyDescriptorPool(device, pool_, nullptr);
        if (setLayout_) vkDestroyDescriptorSetLayout(device, setLayout_, nullptr);
        if (module_) vkDestroyShaderModule(device, module_, nullptr);
        if (buffer_) vkDestroyBuffer(device, buffer_, nullptr);
        if (memory_) vkFreeMemory(device, memory_, nullptr);
    }

    std::vector<float> probe(std::uint32_t count) {
        VkDevice device = vulkan::device(context());
        const VkDeviceSize bytes = VkDeviceSize{count} * sizeof(float);

        VkBufferCreateInfo bufferInfo{};
        bufferInfo.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
        bufferInfo.size = bytes;
        bufferInfo.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        if (vkCreateBuffer(device, &bufferInfo, nullptr, &buffer_) != VK_SUCCESS) return fail("buffer");
        VkMemoryRequirements needs{};
        vkGetBufferMemoryRequirements(device, buffer_, &needs);
        VkPhysicalDeviceMemoryProperties memoryTypes{};
        vkGetPhysicalDeviceMemoryProperties(vulkan::physicalDevice(context()), &memoryTypes);
        const VkMemoryPropertyFlags host =
            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        std::uint32_t type = memoryTypes.memoryTypeCount;
        for (std::uint32_t k = 0; k < memoryTypes.memoryTypeCount && type == memoryTypes.memoryTypeCount;
             ++k) {
            if ((needs.memoryTypeBits & (1u << k)) &&
                (memoryTypes.memoryTypes[k].propertyFlags & host) == host) {
                type = k;
            }
        }
        if (type == memoryTypes.memoryTypeCount) return fail("a host-visible memory type");
        VkMemoryAllocateInfo allocation{};
        allocation.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
        allocation.allocationSize = needs.size;
        allocation.memoryTypeIndex = type;
        if (vkAllocateMemory(device, &allocation, nullptr, &memory_) != VK_SUCCESS) return fail("memory");
        if (vkBindBufferMemory(device, buffer_, memory_, 0) != VK_SUCCESS) return fail("bind");

        VkShaderModuleCreateInfo moduleInfo{};
        moduleInfo.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
        moduleInfo.codeSize = sizeof sf_spv_srgb_probe_comp;
        moduleInfo.pCode = sf_spv_srgb_probe_comp;
        if (vkCreateShaderModule(device, &moduleInfo, nullptr, &module_) != VK_SUCCESS) return fail("module");

        VkDescriptorSetLayoutBinding binding{};
        binding.binding = 2;  // the probe's; 0 and 1 are common.glsl's blocks (unused by the probe)
        binding.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        binding.descriptorCount = 1;
        binding.stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
        VkDescriptorSetLayoutCreateInfo setInfo{};
        setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
        setInfo.bindingCount = 1;
        setInfo.pBindings = &binding;
        if (vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout_) != VK_SUCCESS) {
            return fail("set layout");
        }
        const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(std::uint32_t)};
        VkPipelineLayoutCreateInfo layoutInfo{};
        layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
        layoutInfo.setLayoutCount = 1;
        layoutInfo.pSetLayouts = &setLayout_;
        layoutInfo.pushConstantRangeCount = 1;
        layoutInfo.pPushConstantRanges = &range;
        if (vkCreatePipelineLayout(device, &layoutInfo, nullptr, &pipelineLayout_) != VK_SUCCESS) {
            return fail("pipeline layout");
        }
        VkComputePipelineCreateInfo pipelineInfo{};
        pipelineInfo.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
        pipelineInfo.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
        pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        pipelineInfo.stage.module = module_;
        pipelineInfo.stage.pName = "main";
        pipelineInfo.layout = pipelineLayout_;
        if (vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline_) !=
            VK_SUCCESS) {
            return fail("pipeline");
        }

        const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
        VkDescriptorPoolCreateInfo poolInfo{};
        poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
        poolInfo.maxSets = 1;
        poolInfo.poolSizeCount = 1;
        poolInfo.pPoolSizes = &poolSize;
        if (vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool_) != VK_SUCCESS) return fail("pool");
        VkDescriptorSetAllocateInfo setAllocation{};
        setAllocation.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
        setAllocation.descriptorPool = pool_;
        setAllocation.descriptorSetCount = 1;
        setAllocation.pSetLayouts = &setLayout_;
        VkDescriptorSet set = VK_NULL_HANDLE;
        if (vkAllocateDescriptorSets(device, &setAllocation, &set) != VK_SUCCESS) return fail("set");
        const VkDescriptorBufferInfo target{buffer_, 0, bytes};
        VkWriteDescriptorSet write{};
        write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        write.dstSet = set;
        write.dstBinding = binding.binding;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        write.pBufferInfo = &target;
        vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);

        Result<void> ran = vulkan::submitAndWait(context(), [&](VkCommandBuffer cmd) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_, 0, 1, &set, 0,
                                    nullptr);
            vkCmdPushConstants(cmd, pipelineLayout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof count, &count);
            vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
            // The host reads the buffer after the queue is idle.
            VkMemoryBarrier2 barrier{};
            barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
            barrier.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
            barrier.srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
            barrier.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
            barrier.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
            VkDependencyInfo dependency{};
            dependency.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
            dependency.memoryBarrierCount = 1;
            dependency.pMemoryBarriers = &barrier;
            vkCmdPipelineBarrier2(cmd, &dependency);
        });
        if (!ran) return fail(ran.error().message.c_str());

        void* mapped = nullptr;
        if (vkMapMemory(device, memory_, 0, bytes, 0, &mapped) != VK_SUCCESS) return fail("map");
        std::vector<float> values(count);
        std::memcpy(values.data(), mapped, bytes);
        vkUnmapMemory(device, memory_);
        return values;
    }

private:
    static std::vector<float> fail(const char* what) {
        ADD_FAILURE() << "the probe could not be run: " << what;
        return {};
    }

    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkShaderModule module_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
};

TEST_F(SrgbEncodeTest, TheShadersEncodingIsTheExactCurveWithinAFractionOfALevel) {
    constexpr std::uint32_t kCount = 65536;
    const std::vector<float> encoded = probe(kCount);
    ASSERT_EQ(encoded.size(), kCount);
    double worst = 0.0;
    std::uint32_t worstAt = 0, bytesOff = 0;
    for (std::uint32_t i = 0; i < kCount; ++i) {
        const double linear = double(i) / double(kCount - 1);
        const double exact = exactSrgb(linear);
        const double levels = std::abs(double(encoded[i]) - exact) * 255.0;
        if (levels > worst) worst = levels, worstAt = i;
        if (std::lround(double(encoded[i]) * 255.0) != std::lround(exact * 255.0)) ++bytesOff;
    }
    EXPECT_LT(worst, 0.012) << "at linear " << double(worstAt) / double(kCount - 1) << ": encoded "
                            << encoded[worstAt] << ", exact " << exactSrgb(double(worstAt) / (kCount - 1));
    // Off by one only where the exact value is within the error of a rounding boundary.
    EXPECT_LT(bytesOff, kCount / 100) << bytesOff << " of " << kCount << " inputs round to another byte";
    // The ends and the two segments' junction exactly as the curve has them (as bytes).
    EXPECT_EQ(std::lround(encoded.front() * 255.0f), 0);
    EXPECT_EQ(std::lround(encoded.back() * 255.0f), 255);
    // Either side of it: the last input on the linear segment and the first on the fitted curve.
    const auto junction = static_cast<std::uint32_t>(0.0031308 * (kCount - 1));
    for (const std::uint32_t k : {junction, junction + 1}) {
        const double exact = exactSrgb(double(k) / (kCount - 1));
        EXPECT_LT(std::abs(double(encoded[k]) - exact) * 255.0, 0.012) << "input " << k;
        EXPECT_EQ(std::lround(encoded[k] * 255.0f), std::lround(exact * 255.0)) << "input " << k;
    }
}

}  // namespace
}  // namespace sf
