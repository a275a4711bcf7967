// Keeps Mesa's lavapipe driver loaded until the test process exits.
//
// Why: the Vulkan loader dlcloses the driver when the last instance is destroyed. Lavapipe (Mesa 22.3)
// keeps a few global allocations (two of 56 bytes, seen here, made on first pipeline compile) that
// are reachable only from the driver's own static data, so once it is unmapped LeakSanitizer sees
// them as leaked from "<unknown module>" and fails every test that built a pipeline in the debug
// (ASan) preset. A suppression cannot name an unmapped module, so instead the driver stays mapped
// (RTLD_NODELETE): its allocations stay reachable, and any leak of ours is still reported. If the
// library is missing, nothing happens here and Context::create reports the missing driver.
#include <dlfcn.h>

namespace {

[[maybe_unused]] const bool kLavapipeResident = [] {
    return dlopen("libvulkan_lvp.so", RTLD_NOW | RTLD_NODELETE) != nullptr;
}();

}  // namespace
